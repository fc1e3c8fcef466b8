#include "reports/statistics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cmerl {
namespace {

// Two-sided 95% critical values t_{0.975, ν} from standard printed tables.
TEST(StudentT, QuantilesMatchPrintedTables) {
  const std::vector<std::pair<double, double>> table = {
      {1, 12.706}, {2, 4.303}, {3, 3.182}, {4, 2.776}, {9, 2.262}, {19, 2.093}, {30, 2.042}};
  for (const auto& [dof, t] : table) EXPECT_NEAR(StudentTQuantile(0.975, dof), t, 5e-4) << dof;
  EXPECT_NEAR(StudentTQuantile(0.95, 10), 1.812, 5e-4);
  EXPECT_NEAR(StudentTQuantile(0.5, 7), 0.0, 1e-10);
}

TEST(StudentT, CdfClosedFormForOneAndTwoDegreesOfFreedom) {
  for (double t : {-3.0, -0.5, 0.0, 0.7, 4.0}) {
    EXPECT_NEAR(StudentTCdf(t, 1), 0.5 + std::atan(t) / M_PI, 1e-12);          // Cauchy
    EXPECT_NEAR(StudentTCdf(t, 2), 0.5 + t / (2 * std::sqrt(2 + t * t)), 1e-12);
  }
}

TEST(MeanWithTInterval, WorkedExample) {
  // x = {1, 2, 3, 4, 5}: mean 3, s = √2.5, se = √0.5, t_{0.975,4} = 2.7764451.
  const MeanInterval m = MeanWithTInterval({1, 2, 3, 4, 5});
  EXPECT_EQ(m.n, 5);
  EXPECT_DOUBLE_EQ(m.mean, 3.0);
  EXPECT_NEAR(m.upper - m.mean, 2.7764451 * std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(m.mean - m.lower, 2.7764451 * std::sqrt(0.5), 1e-6);
  const MeanInterval one = MeanWithTInterval({7.0});
  EXPECT_EQ(one.lower, 7.0);
  EXPECT_EQ(one.upper, 7.0);
}

}  // namespace
}  // namespace cmerl
