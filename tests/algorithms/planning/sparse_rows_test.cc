#include "algorithms/planning/sparse_rows.h"

#include <gtest/gtest.h>
#include <omp.h>

#include "backends/base/random.h"
#include "backends/l1_projection.h"

namespace cmerl {
namespace {

// The CSR the contraction built before it read α in place: each column contracted in a copy,
// subnormals flushed, then the nonzeros gathered as triplets and sorted by Eigen.
SparseRowMatrix TripletReference(Eigen::MatrixXd alpha) {
  std::vector<Eigen::Triplet<double>> triplets;
  for (Eigen::Index i = 0; i < alpha.cols(); ++i) {
    ProjectOrNormaliseL1(alpha.col(i));
    for (Eigen::Index j = 0; j < alpha.rows(); ++j) {
      const double v = alpha(j, i);
      if (v != 0.0 && !(std::abs(v) < std::numeric_limits<double>::min()))
        triplets.emplace_back(static_cast<int>(i), static_cast<int>(j), v);
    }
  }
  SparseRowMatrix sparse(alpha.cols(), alpha.rows());
  sparse.setFromTriplets(triplets.begin(), triplets.end());
  return sparse;
}

// Columns outside the unit L1 ball (projected), inside it (normalised), all zero, and with
// entries that the normalisation makes subnormal: 150 of them, enough for a team of threads.
Eigen::MatrixXd MixedColumns(Eigen::Index n, Eigen::Index q, Rng& rng) {
  Eigen::MatrixXd alpha(n, q);
  for (Eigen::Index i = 0; i < q; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      alpha(j, i) = Uniform(rng, -1.0, 1.0) * (i % 3 == 0 ? 1e-3 / n : 1.0);
  alpha.col(5).setZero();
  alpha.col(9) *= 0.0;
  alpha(2, 9) = 1e-2;
  alpha(3, 9) = 1e-300;  // ≈ 1e-298 after the division by 0.01: normal, kept
  alpha(4, 9) = 1e-310;  // subnormal before and after: dropped
  return alpha;
}

void ExpectSameCsr(const SparseRowMatrix& a, const SparseRowMatrix& b) {
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.cols(), b.cols());
  ASSERT_EQ(a.nonZeros(), b.nonZeros());
  ASSERT_TRUE(a.isCompressed());
  for (Eigen::Index i = 0; i <= a.rows(); ++i)
    ASSERT_EQ(a.outerIndexPtr()[i], b.outerIndexPtr()[i]);
  for (Eigen::Index k = 0; k < a.nonZeros(); ++k) {
    ASSERT_EQ(a.innerIndexPtr()[k], b.innerIndexPtr()[k]) << k;
    ASSERT_EQ(a.valuePtr()[k], b.valuePtr()[k]) << k;
  }
}

TEST(SparseRowsOfColumns, EqualsTheTripletBuildBitForBitOnOneAndTwoThreads) {
  Rng rng(3);
  const Eigen::MatrixXd alpha = MixedColumns(97, 150, rng);
  const SparseRowMatrix reference = TripletReference(alpha);
  EXPECT_EQ(reference.outerIndexPtr()[6] - reference.outerIndexPtr()[5], 0);   // the zero column
  EXPECT_EQ(reference.outerIndexPtr()[10] - reference.outerIndexPtr()[9], 2);  // 1e-310 dropped
  const int threads = omp_get_max_threads();
  for (int t : {1, 2}) {
    omp_set_num_threads(t);
    const SparseRowMatrix rows = SparseRowsOfColumns(
        alpha, [](const Eigen::Ref<const Eigen::VectorXd>& c) { return L1Contraction(c); });
    SCOPED_TRACE(t);
    ExpectSameCsr(rows, reference);
  }
  omp_set_num_threads(threads);
}

TEST(SparseRowsOfColumns, AStridedBlockIsReadWhereItLies) {
  Rng rng(4);
  const Eigen::MatrixXd big = MixedColumns(120, 80, rng);
  const auto block = big.block(7, 3, 100, 70);  // outer stride 120
  const SparseRowMatrix rows = SparseRowsOfColumns(
      block, [](const Eigen::Ref<const Eigen::VectorXd>& c) { return L1Contraction(c); });
  ExpectSameCsr(rows, TripletReference(block));
}

}  // namespace
}  // namespace cmerl
