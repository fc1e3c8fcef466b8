#include "backends/kernel.h"

#include <gtest/gtest.h>

#include "backends/base/random.h"
#include "backends/tapered_kernel.h"

namespace cmerl {
namespace {

RowMatrix RandomPoints(int n, int d, double half_width, std::uint64_t seed) {
  Rng rng(seed);
  RowMatrix x(n, d);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = Uniform(rng, -half_width, half_width);
  return x;
}

double Naive(const GaussianKernel& k, const RowMatrix& X, const RowMatrix& Y, int i, int j) {
  double d = 0.0;
  for (Eigen::Index c = 0; c < X.cols(); ++c) d += k.scaling[c] * std::pow(X(i, c) - Y(j, c), 2);
  return std::exp(-d / (2 * k.bandwidth * k.bandwidth));
}

// Sizes that are not multiples of the 256 tile, symmetric and rectangular, few and many
// coordinates (the GEMM path above 16).
TEST(GramMatrix, MatchesTheFormulaEntryByEntry) {
  for (int d : {3, 20}) {
    const GaussianKernel k{Eigen::VectorXd::LinSpaced(d, 0.5, 2.0), 0.7};
    const RowMatrix X = RandomPoints(300, d, 1.0, 1), Y = RandomPoints(517, d, 1.0, 2);
    RowMatrix gxx, gxy;
    GramMatrix(k, X, X, &gxx);
    GramMatrix(k, X, Y, &gxy);
    double worst = 0.0;
    for (int i = 0; i < 300; ++i) {
      for (int j = 0; j < 300; ++j) worst = std::max(worst, std::abs(gxx(i, j) - Naive(k, X, X, i, j)));
      for (int j = 0; j < 517; ++j) worst = std::max(worst, std::abs(gxy(i, j) - Naive(k, X, Y, i, j)));
    }
    EXPECT_LT(worst, 1e-13) << "d = " << d;
    if (d <= 16) {
      EXPECT_EQ((gxx - gxx.transpose()).cwiseAbs().maxCoeff(), 0.0);  // mirrored
    }
  }
}

TEST(GramMatrix, FlushesSubnormalsAndReusesTheBuffer) {
  const GaussianKernel k{Eigen::Vector2d(1, 1), 0.01};
  RowMatrix X(2, 2);
  X << 0, 0, 1, 0;  // exponent −5000: would underflow to a subnormal or zero
  RowMatrix g(2, 2);
  const double* before = g.data();
  GramMatrix(k, X, X, &g);
  EXPECT_EQ(g.data(), before);
  EXPECT_EQ(g(0, 1), 0.0);
  EXPECT_EQ(g(0, 0), 1.0);
}

// The float path's bound (kernel.h): |ΔG| ≤ ((d + 3)/e + 1) ε_f ≈ 3.5e-7 for d = 3, plus the
// rounding of the inputs to float (relative ε_f on coordinates of size ≤ 2: another few ε_f):
// asserted at 1e-6 absolute.
TEST(GramMatrixFloat, WithinItsBound) {
  const GaussianKernel k{Eigen::Vector3d(1, 0.25, 1e-4), 0.3};
  RowMatrix X = RandomPoints(400, 3, 2.0, 3);
  X.col(2) *= 25.0;  // an action-like coordinate of size 50 with scaling 1e-4
  RowMatrixF gf;
  RowMatrix gd;
  GramMatrixFloat(k, X, X, &gf);
  GramMatrix(k, X, X, &gd);
  const double worst = (gf.cast<double>() - gd).cwiseAbs().maxCoeff();
  EXPECT_LT(worst, 1e-6);
  std::printf("float Gram: max |ΔG| = %.3g\n", worst);
}

// Wendland's ψ_{dim,1}, W(r) = (1 − r)₊^(ℓ+1) ((ℓ+1) r + 1), ℓ = ⌊dim/2⌋ + 2, at values worked
// by hand: dim 3 (ℓ = 3): (1 − r)⁴(4r + 1); dim 1 (ℓ = 2): (1 − r)³(3r + 1).
TEST(WendlandTaper, ClosedFormValues) {
  EXPECT_DOUBLE_EQ(WendlandTaper(0.0, 3), 1.0);
  EXPECT_DOUBLE_EQ(WendlandTaper(0.25, 3), 0.6328125);  // 0.75⁴ · 2
  EXPECT_DOUBLE_EQ(WendlandTaper(0.5, 3), 0.1875);      // 0.5⁴ · 3
  EXPECT_DOUBLE_EQ(WendlandTaper(0.5, 2), 0.1875);      // ℓ = 3 as for dim 3
  EXPECT_DOUBLE_EQ(WendlandTaper(0.5, 1), 0.3125);      // 0.5³ · 2.5
  EXPECT_DOUBLE_EQ(WendlandTaper(1.0, 3), 0.0);
  EXPECT_DOUBLE_EQ(WendlandTaper(1.7, 3), 0.0);
}

// One tapered entry by hand: x = (0, 0, 0), y = (0.3, 0.4, 0) with M = I, σ = 0.5, radius 2:
// d = 0.5, k = e^(−0.25/0.5) = e^(−0.5), r = d / (2 · 0.5) = 0.5, W = 0.1875.
TEST(TaperedGram, OneEntryByHand) {
  const GaussianKernel k{Eigen::Vector3d(1, 1, 1), 0.5};
  RowMatrix X(1, 3), Y(2, 3);
  X << 0, 0, 0;
  Y << 0.3, 0.4, 0, 1.2, 0, 0;  // the second at d = 1.2 > R = 1: outside the support
  const double expected = std::exp(-0.5) * 0.1875;
  const SparseColMatrix t = TaperedGram(k, 2.0, X, Y, false);
  EXPECT_NEAR(t.coeff(0, 0), expected, 1e-15);
  EXPECT_EQ(t.coeff(0, 1), 0.0);
  EXPECT_NEAR(TaperedGramDense(k, 2.0, X, Y)(0, 0), expected, 1e-15);
}

TEST(TaperedGram, SparseEqualsDenseAndIsPositiveDefinite) {
  const GaussianKernel k{Eigen::Vector3d(1, 1, 1), 0.3};
  const RowMatrix X = RandomPoints(250, 3, 1.5, 4);
  const Eigen::MatrixXd dense = TaperedGramDense(k, 3.0, X, X);
  const SparseColMatrix lower = TaperedGram(k, 3.0, X, X, true);
  const Eigen::MatrixXd from_sparse = Eigen::MatrixXd(lower).selfadjointView<Eigen::Lower>();
  EXPECT_LT((from_sparse - dense).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT(lower.nonZeros(), 0.5 * 250 * 251 / 2);  // really sparse
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(dense).eigenvalues().minCoeff(), -1e-12);
  const SparseColMatrix full = TaperedGram(k, 3.0, X, X.topRows(40), false);
  EXPECT_LT((Eigen::MatrixXd(full) - dense.leftCols(40)).cwiseAbs().maxCoeff(), 1e-15);
}

}  // namespace
}  // namespace cmerl
