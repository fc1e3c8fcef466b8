// Table 7.1 measured: the exponent is a log-log least-squares slope, so a cost that is an
// exact power of the size must come out as that power, in the table too.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "reports/complexity_table.h"

namespace cmerl {
namespace {

namespace fs = std::filesystem;

TEST(LogLogSlope, RecoversAnExactPowerAndNeedsThreeDistinctSizes) {
  std::vector<double> x = {200, 400, 800, 1600}, y;
  for (double v : x) y.push_back(3e-7 * v * v);
  EXPECT_NEAR(LogLogSlope(x, y), 2.0, 1e-12);
  EXPECT_TRUE(std::isnan(LogLogSlope({200, 200, 400}, {1, 1, 4})));
  EXPECT_TRUE(std::isnan(LogLogSlope({200, 400}, {1, 4})));
}

TEST(ComplexityTable, ACubicModelAndALinearPlannerShowTheirExponents) {
  const fs::path dir = fs::temp_directory_path() / "cmerl_complexity_table_test" / "fig7_x";
  fs::remove_all(dir.parent_path());
  fs::create_directories(dir / "cme" / "seed_1");
  std::ofstream(dir / "experiment.json")
      << R"({"id": "fig7_x", "complexity_table": true, "runs": [{"name": "cme", "label": "CME-Schur-L1", "seeds": 1}]})";
  std::ofstream r(dir / "cme" / "seed_1" / "results.csv"), t(dir / "cme" / "seed_1" / "timings.csv");
  r << "algorithm,samples,support_size\n";
  t << "model_seconds,weights_seconds,plan_evaluation_seconds,plan_improvement_seconds\n";
  for (int k = 1; k <= 6; ++k) {
    const double n = 200.0 * k;
    r << "cme_schur_l1proj," << n << "," << n << "\n";
    // Iterations 1 and 2 are left out of the fit: make them off the power law.
    const double model = k < 3 ? 5.0 : 1e-9 * n * n * n;
    t << model << "," << 1e-6 * n * n << "," << 1e-4 * n << "," << 2e-4 * n << "\n";
  }
  r.close();
  t.close();
  std::ofstream(dir / "cme" / "seed_1" / "manifest.json") << "{}";
  const std::string html = ComplexityTable({dir.string()});
  EXPECT_NE(html.find("<td>3.00 in n;"), std::string::npos) << html;
  EXPECT_NE(html.find("<td>2.00 in n;"), std::string::npos) << html;
  EXPECT_NE(html.find("<td>1.00 in n;"), std::string::npos) << html;
  EXPECT_NE(html.find("n 600 → 1200"), std::string::npos) << html;
  fs::remove_all(dir.parent_path());
}

}  // namespace
}  // namespace cmerl
