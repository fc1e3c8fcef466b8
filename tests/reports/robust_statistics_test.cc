#include "reports/robust_statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace cmerl {
namespace {

TEST(InterquartileMean, WorkedExamples) {
  EXPECT_DOUBLE_EQ(InterquartileMean({8, 1, 7, 2, 6, 3, 5, 4}), 4.5);  // mean of 3, 4, 5, 6
  EXPECT_DOUBLE_EQ(InterquartileMean({1, 2, 3, 4, 100}), 3.0);         // ⌊5/4⌋ = 1 cut each end
  EXPECT_DOUBLE_EQ(InterquartileMean({5}), 5.0);
  EXPECT_DOUBLE_EQ(InterquartileMean({2, 9}), 5.5);                    // ⌊2/4⌋ = 0: the mean
  EXPECT_TRUE(std::isnan(InterquartileMean({})));
}

TEST(Percentile, LinearInterpolationAsNumpy) {
  // numpy.percentile([1, 2, 3, 4], [0, 25, 50, 90, 100]) = 1, 1.75, 2.5, 3.7, 4.
  const std::vector<double> x = {4, 1, 3, 2};
  EXPECT_DOUBLE_EQ(Percentile(x, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(Percentile(x, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(Percentile(x, 0.5), 2.5);
  EXPECT_NEAR(Percentile(x, 0.9), 3.7, 1e-12);
  EXPECT_DOUBLE_EQ(Percentile(x, 1.0), 4.0);
}

// One task, runs {0, 1}: the bootstrap IQM (= mean of two) is 0, 0.5, 1 with probabilities
// 1/4, 1/2, 1/4, so the 95% percentile interval is [0, 1].
TEST(IqmWithStratifiedBootstrap, TwoRunsWorkedByHand) {
  Rng rng(7);
  const IqmInterval r = IqmWithStratifiedBootstrap({{0.0, 1.0}}, rng, 4000);
  EXPECT_DOUBLE_EQ(r.iqm, 0.5);
  EXPECT_DOUBLE_EQ(r.lower, 0.0);
  EXPECT_DOUBLE_EQ(r.upper, 1.0);
}

// Two tasks {0, 1} and {10, 20}, two runs each. Pooled, the IQM of four scores is the mean of
// the middle two, and a stratified resample always keeps two from each task, so it is
// (max of the first task's pair + min of the second's) / 2: 5 w.p. 3/16, 5.5 w.p. 9/16,
// 10 w.p. 1/16, 10.5 w.p. 3/16 → interval [5, 10.5]. A pooled (unstratified) bootstrap would
// draw all four from {0, 1} w.p. 1/16 and put the lower end below 1.
TEST(IqmWithStratifiedBootstrap, StratifiesByTaskWorkedByHand) {
  Rng rng(11);
  const IqmInterval r = IqmWithStratifiedBootstrap({{0.0, 1.0}, {10.0, 20.0}}, rng, 8000);
  EXPECT_DOUBLE_EQ(r.iqm, 5.5);
  EXPECT_DOUBLE_EQ(r.lower, 5.0);
  EXPECT_DOUBLE_EQ(r.upper, 10.5);
}

// Against the exact bootstrap distribution, enumerated: one task of four runs has 4⁴ = 256
// equally likely resamples. The quantiles of that distribution, where they fall inside a
// probability mass (not on a jump), are what a long Monte-Carlo bootstrap reports.
TEST(IqmWithStratifiedBootstrap, MatchesEnumeratedBootstrapDistribution) {
  const std::vector<double> x = {1.0, 2.0, 4.0, 8.0};
  std::map<double, int> counts;
  for (int i = 0; i < 256; ++i)
    counts[InterquartileMean({x[i & 3], x[(i >> 2) & 3], x[(i >> 4) & 3], x[(i >> 6) & 3]})]++;
  auto quantile = [&](double p) {  // smallest value whose CDF exceeds p
    int cumulative = 0;
    for (const auto& [value, c] : counts) {
      cumulative += c;
      if (cumulative > p * 256) return value;
    }
    return counts.rbegin()->first;
  };
  // The enumerated CDF must not sit on 2.5% or 97.5% for the test to be exact.
  for (double p : {0.025, 0.975}) {
    int cumulative = 0;
    for (const auto& kv : counts) {
      cumulative += kv.second;
      ASSERT_GT(std::abs(cumulative / 256.0 - p), 0.005);
    }
  }
  Rng rng(3);
  const IqmInterval r = IqmWithStratifiedBootstrap({x}, rng, 20000);
  EXPECT_DOUBLE_EQ(r.iqm, 3.0);  // mean of 2 and 4
  EXPECT_DOUBLE_EQ(r.lower, quantile(0.025));
  EXPECT_DOUBLE_EQ(r.upper, quantile(0.975));
}

TEST(IqmWithStratifiedBootstrap, SameSeedSameInterval) {
  Rng a(5), b(5);
  const std::vector<std::vector<double>> s = {{1, 5, 2, 8, 3}, {40, 42, 41}};
  const IqmInterval x = IqmWithStratifiedBootstrap(s, a, 500);
  const IqmInterval y = IqmWithStratifiedBootstrap(s, b, 500);
  EXPECT_EQ(x.lower, y.lower);
  EXPECT_EQ(x.upper, y.upper);
  EXPECT_LE(x.lower, x.iqm);
  EXPECT_GE(x.upper, x.iqm);
}

}  // namespace
}  // namespace cmerl
