#include "reports/stage_seconds.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace cmerl {
namespace {

namespace fs = std::filesystem;

// One seed of a run: two iterations, every stage `seconds` per iteration.
void WriteSeed(const fs::path& dir, const std::string& algorithm, const std::string& backend,
               double seconds, double ret) {
  fs::create_directories(dir);
  std::ofstream r(dir / "results.csv"), t(dir / "timings.csv");
  r << "iteration,samples,return\n1,200," << ret - 1 << "\n2,400," << ret << "\n";
  t << "iteration,cv_seconds,model_seconds,weights_seconds,solve_seconds,planning_seconds,"
       "collect_seconds,evaluate_seconds,iteration_seconds\n";
  for (int k = 1; k <= 2; ++k) {
    t << k;
    for (int s = 0; s < 8; ++s) t << ',' << seconds;
    t << '\n';
  }
  std::ofstream(dir / "manifest.json")
      << R"({"algorithm": ")" << algorithm << R"(", "backend": ")" << backend << "\"}\n";
}

const nlohmann::json kTwoRuns = nlohmann::json::parse(
    R"({"runs": [{"name": "a", "label": "A", "seeds": 1}, {"name": "b", "label": "B", "seeds": 1}]})");

TEST(StageSecondsTable, SpeedUpOverEigenWhenRunsDifferByBackendAlone) {
  const fs::path root = fs::temp_directory_path() / "cmerl_stage_seconds_backend";
  fs::remove_all(root);
  WriteSeed(root / "a" / "seed_1", "cme_schur", "eigen", 3.0, 10.0);
  WriteSeed(root / "b" / "seed_1", "cme_schur", "lapack", 1.0, 12.0);
  const std::string html = StageSecondsTable(root.string(), kTwoRuns);
  EXPECT_NE(html.find("by backend"), std::string::npos);
  EXPECT_NE(html.find("<td>lapack</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>12.00</td>"), std::string::npos);  // final return
  EXPECT_NE(html.find("<td>11.50</td>"), std::string::npos);  // mean over iterations
  EXPECT_NE(html.find("<td>6.0</td>"), std::string::npos);    // eigen: 2 iterations × 3 s
  EXPECT_NE(html.find("3.00×"), std::string::npos);           // 6 s / 2 s
  fs::remove_all(root);
}

// fig3_1's case: KS and FLAM-ADMM name different backends, but a ratio of their seconds is a
// ratio of algorithms: seconds per stage, no speed-up column.
TEST(StageSecondsTable, NoSpeedUpAcrossAlgorithms) {
  const fs::path root = fs::temp_directory_path() / "cmerl_stage_seconds_algorithms";
  fs::remove_all(root);
  WriteSeed(root / "a" / "seed_1", "ks", "none", 1.0, 10.0);
  WriteSeed(root / "b" / "seed_1", "flam_admm", "eigen", 16.0, 12.0);
  const std::string html = StageSecondsTable(root.string(), kTwoRuns);
  EXPECT_NE(html.find("<td>32.0</td>"), std::string::npos) << html;  // 2 iterations × 16 s
  EXPECT_EQ(html.find("speed-up"), std::string::npos) << html;
  EXPECT_EQ(html.find("×"), std::string::npos) << html;
  EXPECT_EQ(html.find("by backend"), std::string::npos) << html;
  // No seed at all: no table.
  EXPECT_EQ(StageSecondsTable((root / "nothing").string(), kTwoRuns), "");
  fs::remove_all(root);
}

// Model + planning seconds ∝ n² from n = 1000 on (and anything below it, which is left out):
// the growth column reads 2.00.
TEST(StageSecondsTable, GrowthInNIsTheLogLogSlope) {
  const fs::path root = fs::temp_directory_path() / "cmerl_stage_seconds_growth";
  fs::remove_all(root);
  const fs::path dir = root / "a" / "seed_1";
  fs::create_directories(dir);
  std::ofstream r(dir / "results.csv"), t(dir / "timings.csv");
  r << "iteration,samples,return\n";
  t << "iteration,samples,cv_seconds,model_seconds,weights_seconds,solve_seconds,"
       "planning_seconds,collect_seconds,evaluate_seconds,iteration_seconds\n";
  for (int k = 1; k <= 20; ++k) {
    const double n = 200.0 * k, sec = k < 5 ? 7.0 : 1e-6 * n * n;
    r << k << ',' << n << ",1\n";
    t << k << ',' << n << ",0," << sec / 2 << ",0,0," << sec / 2 << ",0,0," << sec << '\n';
  }
  r.close(), t.close();
  std::ofstream(dir / "manifest.json") << R"({"algorithm": "cme", "backend": "lapack"})";
  const nlohmann::json one = nlohmann::json::parse(R"({"runs": [{"name": "a", "seeds": 1}]})");
  const std::string html = StageSecondsTable(root.string(), one);
  EXPECT_NE(html.find("log-log slope"), std::string::npos) << html;
  EXPECT_NE(html.find("<td>2.00</td>"), std::string::npos) << html;
  fs::remove_all(root);
}

}  // namespace
}  // namespace cmerl
