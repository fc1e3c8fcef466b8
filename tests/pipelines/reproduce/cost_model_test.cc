// The cost model of `reproduce --plan`: stages that are exact power laws in n must be
// recovered and summed over a run's iterations; what never ran here is unknown, not guessed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "pipelines/reproduce/cost_model.h"

namespace cmerl {
namespace {

namespace fs = std::filesystem;

// A finished run: model 1e-6 n², planning 1e-3 n, rest 0.5 s per iteration, each × `scale`;
// its manifest records `threads` OpenMP threads (0: says nothing).
void WriteRun(const fs::path& dir, int iterations, double scale = 1.0, int threads = 0) {
  fs::create_directories(dir);
  std::ofstream t(dir / "timings.csv");
  t << "experiment,algorithm,mdp,seed,iteration,samples,model_seconds,planning_seconds,"
       "iteration_seconds\n";
  for (int k = 1; k <= iterations; ++k) {
    const double n = 200.0 * k, model = scale * 1e-6 * n * n, plan = scale * 1e-3 * n;
    t << "e,cme_schur_l1proj,cart_pole,1," << k << "," << n << "," << model << "," << plan << ","
      << model + plan + scale * 0.5 << "\n";
  }
  std::ofstream m(dir / "manifest.json");
  if (threads > 0) m << "{\"build\": {\"openmp_threads\": " << threads << "}}";
  else m << "{}";
}

TEST(CostModel, RecoversPowerLawsAndSumsThemOverARunsIterations) {
  const fs::path root = fs::temp_directory_path() / "cmerl_cost_model_test";
  fs::remove_all(root);
  WriteRun(root / "quick" / "e" / "a" / "seed_1", 10);
  WriteRun(root / "quick" / "e" / "a" / "seed_2", 6);
  fs::create_directories(root / "quick" / "e" / "killed" / "seed_1");  // no manifest: skipped
  std::ofstream(root / "quick" / "e" / "killed" / "seed_1" / "timings.csv") << "garbage\n";
  CostModel model;
  std::string error;
  ASSERT_TRUE(FitCostModel({root.string()}, "", &model, &error)) << error;
  ASSERT_EQ(model.stages.size(), 1u);
  const auto& st = model.stages.at("cme_schur_l1proj cart_pole");
  EXPECT_NEAR(st[0].b, 2.0, 1e-9);
  EXPECT_NEAR(st[1].b, 1.0, 1e-9);
  EXPECT_NEAR(st[2].b, 0.0, 1e-9);
  double seconds = 0.0, expected = 0.0;
  std::array<double, 3> stages, expected_stages{};
  ASSERT_TRUE(
      PredictRunSeconds(model, "cme_schur_l1proj", "cart_pole", 35, 200, &seconds, &stages));
  for (int k = 1; k <= 35; ++k) {
    expected_stages[0] += 1e-6 * 4e4 * k * k;
    expected_stages[1] += 0.2 * k;
    expected_stages[2] += 0.5;
  }
  for (int stage = 0; stage < 3; ++stage)
    EXPECT_NEAR(stages[stage], expected_stages[stage], 1e-6 * expected_stages[stage]);
  expected = expected_stages[0] + expected_stages[1] + expected_stages[2];
  EXPECT_NEAR(seconds, expected, 1e-6 * expected);
  EXPECT_FALSE(PredictRunSeconds(model, "ks", "cart_pole", 35, 200, &seconds));

  const std::string plan = PlanReport(
      {root.string(), (root / "no_store_here").string()},
      {{"e", "a seed 1", "cme_schur_l1proj", "cart_pole", 35, 200, false},
       {"e", "a seed 2", "cme_schur_l1proj", "cart_pole", 35, 200, true},
       {"f", "ks seed 1", "ks", "cart_pole", 35, 200, false}},
      2, &error);
  EXPECT_NE(plan.find("over 1 pending runs"), std::string::npos) << plan;
  // The pending run's stages in core-hours: model Σ 0.04k² = 596 s (0.2), planning 126 s and
  // rest 17.5 s (0.0 each), total 0.2, all of the plan's.
  char row[160];
  std::snprintf(row, sizeof row, "%-36s %7d %10s %10s %10s %10s %5s%%",
                "cme_schur_l1proj cart_pole", 1, "0.2", "0.0", "0.0", "0.2", "100.0");
  EXPECT_NE(plan.find(row), std::string::npos) << plan;
  EXPECT_NE(plan.find("ks on cart_pole ×1"), std::string::npos) << plan;
  // Fitted without the 10-iteration run, the 6-iteration one alone predicts it exactly.
  EXPECT_NE(plan.find("(1.00×)"), std::string::npos) << plan;
  fs::remove_all(root);
}

// Where a pair has one-thread runs, runs on other thread counts are left out of its fit: a
// two-thread run 10× slower (as beside other jobs) moves nothing. Without one-thread runs
// every run counts.
TEST(CostModel, FitsOneThreadRunsWhereThereAreAny) {
  const fs::path root = fs::temp_directory_path() / "cmerl_cost_model_threads_test";
  fs::remove_all(root);
  WriteRun(root / "e" / "a" / "seed_1", 10, 1.0, 1);
  WriteRun(root / "e" / "a" / "seed_2", 10, 10.0, 2);
  CostModel model;
  std::string error;
  ASSERT_TRUE(FitCostModel({root.string()}, "", &model, &error)) << error;
  EXPECT_EQ(model.runs.at("cme_schur_l1proj cart_pole").size(), 1u);
  double seconds = 0.0;
  ASSERT_TRUE(PredictRunSeconds(model, "cme_schur_l1proj", "cart_pole", 1, 400, &seconds));
  EXPECT_NEAR(seconds, 1e-6 * 400 * 400 + 1e-3 * 400 + 0.5, 1e-9);
  std::ofstream(root / "e" / "a" / "seed_1" / "manifest.json") << "{}";  // none says one thread
  ASSERT_TRUE(FitCostModel({root.string()}, "", &model, &error)) << error;
  EXPECT_EQ(model.runs.at("cme_schur_l1proj cart_pole").size(), 2u);
  fs::remove_all(root);
}

}  // namespace
}  // namespace cmerl
