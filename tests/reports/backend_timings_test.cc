#include "reports/backend_timings.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace cmerl {
namespace {

namespace fs = std::filesystem;

// One seed of a run: two iterations, every stage `seconds` per iteration.
void WriteSeed(const fs::path& dir, const std::string& backend, double seconds, double ret) {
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
  std::ofstream(dir / "manifest.json") << R"({"backend": ")" << backend << "\"}\n";
}

TEST(BackendTimingTable, StagesReturnsAndSpeedUpOverEigen) {
  const fs::path root = fs::temp_directory_path() / "cmerl_backend_timings_test";
  fs::remove_all(root);
  WriteSeed(root / "eigen" / "seed_1", "eigen", 3.0, 10.0);
  WriteSeed(root / "lapack" / "seed_1", "lapack", 1.0, 12.0);
  const nlohmann::json exp = nlohmann::json::parse(
      R"({"runs": [{"name": "eigen", "label": "E", "seeds": 1},
                   {"name": "lapack", "label": "L", "seeds": 1}]})");
  const std::string html = BackendTimingTable(root.string(), exp);
  EXPECT_NE(html.find("<td>lapack</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>12.00</td>"), std::string::npos);  // final return
  EXPECT_NE(html.find("<td>11.50</td>"), std::string::npos);  // mean over iterations
  EXPECT_NE(html.find("<td>6.0</td>"), std::string::npos);    // eigen: 2 iterations × 3 s
  EXPECT_NE(html.find("3.00×"), std::string::npos);           // 6 s / 2 s
  // One backend only: no table.
  const nlohmann::json one = nlohmann::json::parse(R"({"runs": [{"name": "eigen", "seeds": 1}]})");
  EXPECT_EQ(BackendTimingTable(root.string(), one), "");
  fs::remove_all(root);
}

}  // namespace
}  // namespace cmerl
