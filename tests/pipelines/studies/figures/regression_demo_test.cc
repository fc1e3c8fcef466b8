// The supervised demonstration (figures 4.1, 4.2) on a small instance: the thesis's claims that
// the error falls as the basis grows and that backfitting lowers it, the prefix property the
// demo relies on (plain matching pursuit to d elements is the first d elements of a longer
// pursuit, with the same weights), and bad options as one line.
#include "pipelines/studies/figures/regression_demo.h"

#include <gtest/gtest.h>

#include <numeric>

#include "algorithms/common/matching_pursuit.h"

namespace cmerl {
namespace {

double Mean(const std::vector<double>& x) {
  return std::accumulate(x.begin(), x.end(), 0.0) / x.size();
}

TEST(RegressionDemo, ErrorFallsWithTheBasisAndBackfittingLowersIt) {
  RegressionDemoOptions o;
  o.runs = 3;
  o.train = 300;
  o.test = 300;
  o.sizes = {5, 40};
  for (const auto& target : ThesisRegressionTargets()) {
    if (target.name != "sin_cos_t" && target.name != "sines") continue;
    RegressionErrors e;
    std::string error;
    ASSERT_TRUE(RunRegressionDemo(target, o, &e, &error)) << error;
    EXPECT_GT(e.bandwidth, 0.0);
    EXPECT_LT(Mean(e.plain[1]), Mean(e.plain[0])) << target.name;
    EXPECT_LT(Mean(e.backfit[1]), Mean(e.backfit[0])) << target.name;
    EXPECT_LE(Mean(e.backfit[1]), Mean(e.plain[1])) << target.name;
    EXPECT_LT(Mean(e.full), Mean(e.plain[0])) << target.name;
    EXPECT_EQ(e.centres.size(), 40u);
  }
}

TEST(RegressionDemo, PlainPursuitPrefixesAreShorterPursuits) {
  Eigen::MatrixXd G = Eigen::MatrixXd::Random(80, 60), Y = Eigen::MatrixXd::Random(80, 3);
  MatchingPursuitOptions longer, shorter;
  longer.max_basis = 30;
  shorter.max_basis = 12;
  const MatchingPursuitFit a = VectorMatchingPursuit(G, Y, longer);
  const MatchingPursuitFit b = VectorMatchingPursuit(G, Y, shorter);
  ASSERT_EQ(b.basis.size(), 12u);
  for (int i = 0; i < 12; ++i) EXPECT_EQ(a.basis[i], b.basis[i]);
  EXPECT_LT((a.weights.topRows(12) - b.weights).norm(), 1e-12);
}

TEST(RegressionDemo, BadOptionsAreOneLine) {
  RegressionDemoOptions o;
  o.sizes = {0};
  RegressionErrors e;
  std::string error;
  EXPECT_FALSE(RunRegressionDemo(ThesisRegressionTargets()[0], o, &e, &error));
  EXPECT_NE(error.find("basis sizes"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos);
}

}  // namespace
}  // namespace cmerl
