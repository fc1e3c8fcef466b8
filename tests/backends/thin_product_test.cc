#include "backends/thin_product.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "backends/base/random.h"

namespace cmerl {
namespace {

// The documented order, written out: Yᵢₖ = fma(B_{i,m−1}, X_{m−1,k}, … fma(B_{i0}, X_{0k}, +0)).
Eigen::MatrixXd FmaChain(const Eigen::Ref<const Eigen::MatrixXd>& B,
                         const Eigen::Ref<const RowMatrix>& X) {
  Eigen::MatrixXd Y(B.rows(), X.cols());
  for (Eigen::Index i = 0; i < B.rows(); ++i)
    for (Eigen::Index k = 0; k < X.cols(); ++k) {
      double acc = 0.0;
      for (Eigen::Index j = 0; j < B.cols(); ++j) acc = std::fma(B(i, j), X(j, k), acc);
      Y(i, k) = acc;
    }
  return Y;
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

const char* Name(ThinProductKernel kernel) {
  switch (kernel) {
    case ThinProductKernel::kPortable:
      return "portable";
    case ThinProductKernel::kAvx2:
      return "AVX2";
    case ThinProductKernel::kAvx512:
      return "AVX-512";
  }
  return "?";
}

// Views into larger matrices, so B's, X's and Y's strides exceed their shapes; sizes on both
// sides of the 8- and 16-row tiles, the 16-column groups of B, the 6- and 12-column tiles and
// 64-column panels of Y (a panel's last 7 or 8 columns, tiled 4 + 3 and 4 + 4 by AVX2; its last
// 13 to 24, halved by AVX-512), and m = 0; on every kernel this CPU runs.
TEST(ThinProduct, GivesTheBitsOfOneFmaChainPerEntryAtEveryShapeAndStride) {
  Rng rng(5);
  const int rows[] = {1, 7, 8, 9, 16, 17, 24, 37, 300};
  const int depths[] = {0, 1, 15, 16, 17, 250};
  const int widths[] = {1, 2, 5, 6, 7, 8, 12, 13, 14, 20, 24, 25, 64, 70};
  for (ThinProductKernel kernel : ThinProductKernelsHere())
    for (int n : rows)
      for (int m : depths)
        for (int q : widths) {
          Eigen::MatrixXd big_b(n + 3, m + 2);
          RowMatrix big_x(m + 1, q + 4);
          for (double& v : big_b.reshaped()) v = StandardNormal(rng);
          for (double& v : big_x.reshaped()) v = StandardNormal(rng);
          const auto B = big_b.block(2, 1, n, m);
          const auto X = big_x.block(1, 3, m, q);
          Eigen::MatrixXd big_y = Eigen::MatrixXd::Constant(n + 5, q + 1, 7.0);
          ThinProduct(B, X, big_y.block(1, 1, n, q), kernel);
          const Eigen::MatrixXd ref = FmaChain(B, X);
          int differing = 0;
          for (int i = 0; i < n; ++i)
            for (int k = 0; k < q; ++k) differing += !SameBits(big_y(1 + i, 1 + k), ref(i, k));
          EXPECT_EQ(differing, 0) << Name(kernel) << " n " << n << " m " << m << " q " << q;
          // Nothing outside Y was written.
          EXPECT_EQ((big_y.row(0).array() != 7.0).count(), 0);
          EXPECT_EQ((big_y.col(0).array() != 7.0).count(), 0);
          EXPECT_EQ((big_y.bottomRows(4).array() != 7.0).count(), 0);
        }
}

// Against Eigen's (BLAS's) product, an independent summation: each is within about m·u·Σ|Bᵢⱼ||Xⱼₖ|
// of the exact product (u = ε/2), so they differ by at most m·ε·Σ|Bᵢⱼ||Xⱼₖ|; at the loop's sizes.
TEST(ThinProduct, AgreesWithTheGeneralProductWithinTheRoundingBound) {
  Rng rng(6);
  for (int n : {1000, 2803})
    for (int q : {1, 3, 22}) {
      const int m = n / 3 + 1;
      Eigen::MatrixXd B(n, m);
      RowMatrix X(m, q);
      for (double& v : B.reshaped()) v = StandardNormal(rng);
      for (double& v : X.reshaped()) v = StandardNormal(rng);
      Eigen::MatrixXd Y(n, q);
      ThinProduct(B, X, Y);
      const Eigen::MatrixXd general = B * X;
      const Eigen::MatrixXd bound =
          m * std::numeric_limits<double>::epsilon() * (B.cwiseAbs() * X.cwiseAbs());
      EXPECT_EQ(((Y - general).cwiseAbs().array() > bound.array()).count(), 0)
          << "n " << n << " q " << q;
    }
}

// The columns read where they lie, in a listed order with repeats and gaps (CME-Schur's A⁻¹
// grouped by action): the bits of the documented chain over the gathered matrix.
TEST(ThinProduct, ListedColumnsGiveTheChainOfTheGatheredMatrix) {
  Rng rng(8);
  for (ThinProductKernel kernel : ThinProductKernelsHere())
    for (int n : {7, 37, 300})
      for (int m : {1, 16, 41})
        for (int q : {1, 8, 20}) {
          Eigen::MatrixXd big_b(n + 2, 50);
          for (double& v : big_b.reshaped()) v = StandardNormal(rng);
          const auto B = big_b.block(1, 0, n, 50);  // outer stride n + 2
          std::vector<int> columns(m);
          for (int& c : columns) c = UniformInt(rng, 0, 49);
          RowMatrix X(m, q);
          for (double& v : X.reshaped()) v = StandardNormal(rng);
          Eigen::MatrixXd Y(n, q);
          ThinProduct(B, columns.data(), X, Y, kernel);
          const Eigen::MatrixXd ref = FmaChain(B(Eigen::all, columns), X);
          int differing = 0;
          for (int i = 0; i < n; ++i)
            for (int k = 0; k < q; ++k) differing += !SameBits(Y(i, k), ref(i, k));
          EXPECT_EQ(differing, 0) << Name(kernel) << " n " << n << " m " << m << " q " << q;
        }
}

}  // namespace
}  // namespace cmerl
