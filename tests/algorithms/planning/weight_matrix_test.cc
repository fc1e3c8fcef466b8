#include "algorithms/planning/weight_matrix.h"

#include <gtest/gtest.h>

#include <cstring>

#include "backends/base/random.h"

namespace cmerl {
namespace {

// Rows of 0 to 60 entries, so that the four rows summed side by side differ in length (and
// some are empty), with values of mixed sign and size: rounding differs with the order.
RowMatrix RaggedRows(int rows, int cols, Rng& rng) {
  RowMatrix m = RowMatrix::Zero(rows, cols);
  for (int i = 0; i < rows; ++i) {
    const int count = static_cast<int>(Uniform(rng, 0.0, 61.0));
    for (int k = 0; k < count; ++k)
      m(i, static_cast<int>(Uniform(rng, 0.0, cols))) = Uniform(rng, -1.0, 1.0) * std::exp(Uniform(rng, -20.0, 5.0));
  }
  return m;
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// RowDots is RowDot four rows at a time: it must give RowDot's bits, whatever the block's start
// and length (including blocks not a multiple of four), sparse and dense.
TEST(WeightMatrix, RowDotsGiveRowDotsBitsInAnyBlock) {
  Rng rng(7);
  const RowMatrix dense = RaggedRows(203, 150, rng);
  Eigen::VectorXd v(150);
  for (int j = 0; j < 150; ++j) v[j] = Uniform(rng, -3.0, 3.0);
  for (const WeightMatrix& w : {WeightMatrix(SparseRowMatrix(dense.sparseView())), WeightMatrix(dense)}) {
    for (const auto& [begin, end] : std::vector<std::pair<int, int>>{{0, 203}, {1, 6}, {5, 200}, {3, 4}, {9, 9}}) {
      std::vector<double> out(end - begin, 1.0);
      w.RowDots(begin, end, v, out.data());
      for (int i = begin; i < end; ++i) {
        ASSERT_TRUE(SameBits(out[i - begin], w.RowDot(i, v)))
            << (w.is_sparse() ? "sparse" : "dense") << " block [" << begin << ", " << end << ") row " << i
            << ": " << out[i - begin] << " against " << w.RowDot(i, v);
        // and the sum itself, against a long-double reference (not order-dependent)
        long double ref = 0.0L;
        for (int j = 0; j < 150; ++j) ref += static_cast<long double>(dense(i, j)) * v[j];
        ASSERT_NEAR(out[i - begin], static_cast<double>(ref), 1e-12 * (1.0 + std::abs(static_cast<double>(ref))));
      }
    }
  }
}

}  // namespace
}  // namespace cmerl
