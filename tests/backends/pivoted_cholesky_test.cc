#include "backends/pivoted_cholesky.h"

#include <gtest/gtest.h>

#include "backends/base/random.h"
#include "backends/kernel.h"

namespace cmerl {
namespace {

// A rank-5 product is recovered with rank 5, to rounding.
TEST(PivotedCholesky, FindsTheRankOfALowRankProduct) {
  Rng rng(3);
  Eigen::MatrixXd F(40, 5);
  for (Eigen::Index i = 0; i < F.size(); ++i) F.data()[i] = Uniform(rng, -1.0, 1.0);
  const Eigen::MatrixXd A = F * F.transpose();
  Eigen::MatrixXd W;
  ASSERT_TRUE(PivotedCholesky(A, 1e-10, &W));
  EXPECT_EQ(W.cols(), 5);
  EXPECT_LT((W * W.transpose() - A).cwiseAbs().maxCoeff(), 1e-12);
}

// A Gaussian Gram of smooth 2-d points: the residual's entries stay within the tolerance
// (the semi-definite residual's bound), and a tighter tolerance keeps more columns.
TEST(PivotedCholesky, ResidualOfAGaussianGramIsWithinTheTolerance) {
  Rng rng(4);
  RowMatrix X(300, 2);
  for (Eigen::Index i = 0; i < X.size(); ++i) X.data()[i] = Uniform(rng, -1.0, 1.0);
  RowMatrix g;
  GramMatrix({Eigen::Vector2d(1, 1), 0.5}, X, X, &g);
  const Eigen::MatrixXd L = g;
  Eigen::Index previous = 0;
  for (double tol : {1e-6, 1e-10, 1e-14}) {
    Eigen::MatrixXd W;
    ASSERT_TRUE(PivotedCholesky(L, tol, &W));
    EXPECT_LE((L - W * W.transpose()).cwiseAbs().maxCoeff(), tol * (1 + 1e-6)) << tol;
    EXPECT_GT(W.cols(), previous) << tol;
    EXPECT_LT(W.cols(), 300) << tol;
    previous = W.cols();
  }
}

}  // namespace
}  // namespace cmerl
