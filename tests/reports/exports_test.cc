// all_runs.csv and scores.json (reports/exports.h) from a small results tree: every finished
// seed's rows once, a shared run under the experiment that computed it, and rliable's seeds ×
// tasks matrices with null for an unfinished seed.
#include "reports/exports.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "data/atomic_file.h"
#include "reports/csv_table.h"
#include "reports/results_schema.h"

namespace cmerl {
namespace {

namespace fs = std::filesystem;

// A finished seed with `returns` per iteration (every other column 0).
void WriteSeed(const fs::path& dir, const std::string& experiment, const std::string& mdp,
               const std::vector<double>& returns, bool finished = true) {
  fs::create_directories(dir);
  std::ofstream results(dir / "results.csv"), timings(dir / "timings.csv");
  results << CsvRow::Header(ResultsColumns()) << "\n";
  timings << CsvRow::Header(TimingsColumns()) << "\n";
  for (size_t i = 0; i < returns.size(); ++i) {
    CsvRow r, t;
    for (const auto& c : ResultsColumns()) r.Set(c, "0");
    for (const auto& c : TimingsColumns()) t.Set(c, "0.5");
    r.Set("experiment", experiment).Set("algorithm", "ks").Set("mdp", mdp);
    r.Set("iteration", std::to_string(i + 1)).Set("return", std::to_string(returns[i]));
    t.Set("experiment", experiment).Set("algorithm", "ks").Set("mdp", mdp);
    t.Set("iteration", std::to_string(i + 1));
    results << r.Join(ResultsColumns()) << "\n";
    timings << t.Join(TimingsColumns()) << "\n";
  }
  if (finished) std::ofstream(dir / "manifest.json") << "{}";
}

TEST(Exports, EveryRunOnceAndTheComparisonsScoresAsSeedsByTasks) {
  const fs::path root = fs::temp_directory_path() / "cmerl_exports_test";
  fs::remove_all(root);
  const fs::path results = root / "results", reports = root / "reports";
  fs::create_directories(reports);
  // fig3_x computes ks (2 seeds); fig7_mc and fig7_cp are comparisons, fig7_mc sharing it.
  fs::create_directories(results / "fig3_x");
  std::ofstream(results / "fig3_x" / "experiment.json")
      << R"({"id": "fig3_x", "mdp": "mountain_car", "runs": [{"name": "ks", "seeds": 2}]})";
  WriteSeed(results / "fig3_x" / "ks" / "seed_1", "fig3_x", "mountain_car", {10, 30});
  WriteSeed(results / "fig3_x" / "ks" / "seed_2", "fig3_x", "mountain_car", {12, 32});
  fs::create_directories(results / "fig7_mc");
  std::ofstream(results / "fig7_mc" / "experiment.json")
      << R"({"id": "fig7_mc", "mdp": "mountain_car", "comparison": true, "reference_return": 40,
            "runs": [{"name": "ks", "seeds": 2, "results": "fig3_x/ks"}]})";
  fs::create_directories(results / "fig7_cp");
  std::ofstream(results / "fig7_cp" / "experiment.json")
      << R"({"id": "fig7_cp", "mdp": "cart_pole", "comparison": true, "reference_return": 50,
            "runs": [{"name": "ks", "seeds": 2}]})";
  WriteSeed(results / "fig7_cp" / "ks" / "seed_1", "fig7_cp", "cart_pole", {20, 45});
  WriteSeed(results / "fig7_cp" / "ks" / "seed_2", "fig7_cp", "cart_pole", {21}, false);

  std::string error;
  ASSERT_TRUE(WriteExports({(results / "fig3_x").string(), (results / "fig7_cp").string(),
                            (results / "fig7_mc").string()},
                           reports.string(), &error))
      << error;

  CsvTable all;
  ASSERT_TRUE(CsvTable::Read((reports / "all_runs.csv").string(), &all, &error)) << error;
  // fig3_x/ks: 2 seeds × 2 iterations, listed once though fig7_mc shares it; fig7_cp/ks: its
  // finished seed only.
  ASSERT_EQ(all.rows(), 6);
  EXPECT_EQ(all.Text("experiment", 0), "fig3_x");
  EXPECT_EQ(all.Text("run", 0), "ks");
  EXPECT_EQ(all.Text("seed", 0), "0");
  EXPECT_EQ(all.Number("return", 3), 32);
  EXPECT_EQ(all.Text("experiment", 4), "fig7_cp");
  EXPECT_EQ(all.Text("mdp", 5), "cart_pole");
  EXPECT_EQ(all.Number("return", 5), 45);
  EXPECT_EQ(all.Number("model_seconds", 5), 0.5);
  EXPECT_TRUE(all.Has("planning_seconds") && all.Has("mass_median"));

  const auto scores = nlohmann::json::parse(ReadFileText((reports / "scores.json").string()));
  EXPECT_EQ(scores["tasks"], nlohmann::json({"cart_pole", "mountain_car"}));
  EXPECT_EQ(scores["reference_returns"]["mountain_car"], 40);
  // Seeds × tasks (cart_pole, mountain_car): seed 2 of cart-pole has not finished.
  EXPECT_EQ(scores["scores"]["ks"], nlohmann::json::parse("[[45, 30], [null, 32]]"));
  fs::remove_all(root);
}

}  // namespace
}  // namespace cmerl
