#include "backends/thin_product.h"

#include <algorithm>
#include <cmath>
#include <vector>

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#define CMERL_THIN_PRODUCT_AVX2 1
#endif

namespace cmerl {
namespace {

using Index = Eigen::Index;

#ifdef CMERL_THIN_PRODUCT_AVX2
// A tile of Y: 8 rows (two registers) by kCols ≤ 6 columns, 12 accumulators, 2 registers of B
// and a broadcast of X: 15 of AVX2's 16. It adds `count` columns of B (cols[j] + i: rows i to
// i + 7 of the j-th) to what the tile holds, each by one fused multiply-add in order.
template <int kCols>
inline void Tile(const double* const* cols, Index i, const double* x, Index ldx, int count,
                 double* y, Index ldy) {
  __m256d lo[kCols], hi[kCols];
#pragma GCC unroll 8
  for (int k = 0; k < kCols; ++k) {
    lo[k] = _mm256_loadu_pd(y + k * ldy);
    hi[k] = _mm256_loadu_pd(y + k * ldy + 4);
  }
  for (int j = 0; j < count; ++j) {
    const double* b = cols[j] + i;
    const __m256d b_lo = _mm256_loadu_pd(b), b_hi = _mm256_loadu_pd(b + 4);
#pragma GCC unroll 8
    for (int k = 0; k < kCols; ++k) {
      const __m256d xk = _mm256_broadcast_sd(x + j * ldx + k);
      lo[k] = _mm256_fmadd_pd(b_lo, xk, lo[k]);
      hi[k] = _mm256_fmadd_pd(b_hi, xk, hi[k]);
    }
  }
#pragma GCC unroll 8
  for (int k = 0; k < kCols; ++k) {
    _mm256_storeu_pd(y + k * ldy, lo[k]);
    _mm256_storeu_pd(y + k * ldy + 4, hi[k]);
  }
}

using TileFn = void (*)(const double* const*, Index, const double*, Index, int, double*, Index);
constexpr TileFn kTiles[] = {nullptr, Tile<1>, Tile<2>, Tile<3>, Tile<4>, Tile<5>, Tile<6>};
#endif

// Y = [cols[0] … cols[m − 1]] X for n-row columns of B wherever they lie.
void ProductOfColumns(const double* const* cols, Index n, const Eigen::Ref<const RowMatrix>& X,
                      Eigen::Ref<Eigen::MatrixXd> Y) {
  const Index m = X.rows(), q = X.cols();
  const Index ldx = X.outerStride(), ldy = Y.outerStride();
  const double* x = X.data();
  double* y = Y.data();
  Y.setZero();  // every chain starts from +0
  Index tiled_rows = 0;
#ifdef CMERL_THIN_PRODUCT_AVX2
  // B's columns in groups of 16: for each 8 rows, the group's 16 cache lines are used for every
  // tile of Y before the next 8 rows, so B is read from memory once. Those 16 strided streams are
  // more than the hardware prefetcher follows; prefetching each 64 doubles ahead took q = 20 at
  // n = 2800 from 9.9 to 7.4 ms (BLAS: 13.2 ms) in a scratch run of this loop.
  // Y in panels of at most 64 columns, so that the tiles a group of B meets stay in cache
  // (n × 64 doubles: 1.4 MB at n = 2800); each panel reads B once more.
  constexpr Index kGroup = 16, kRows = 8, kCols = 6, kAhead = 64, kPanel = 64;
  tiled_rows = n / kRows * kRows;
  for (Index k0 = 0; k0 < q; k0 += kPanel) {
    const Index k_end = std::min(q, k0 + kPanel);
    for (Index j0 = 0; j0 < m; j0 += kGroup) {
      const int count = static_cast<int>(std::min(kGroup, m - j0));
      const double* const* bj = cols + j0;
      const double* xj = x + j0 * ldx;
      for (Index i = 0; i < tiled_rows; i += kRows) {
        for (int j = 0; j < count; ++j)
          _mm_prefetch(reinterpret_cast<const char*>(bj[j] + i + kAhead), _MM_HINT_T0);
        for (Index k = k0, w; k < k_end; k += w) {
          const Index left = k_end - k;
          w = left == 7 || left == 8 ? 4 : std::min(kCols, left);  // 6+2 as 4+4: 8 chains each
          kTiles[w](bj, i, xj + k, ldx, count, y + k * ldy + i, ldy);
        }
      }
    }
  }
#endif
  // The remaining rows (all of them without AVX2), by the same chain.
  for (Index k = 0; k < q; ++k)
    for (Index j = 0; j < m; ++j) {
      const double xjk = x[j * ldx + k];
      const double* bj = cols[j];
      double* yk = y + k * ldy;
      for (Index i = tiled_rows; i < n; ++i) yk[i] = std::fma(bj[i], xjk, yk[i]);
    }
}

// B's column pointers, a table per thread kept across calls (the rollouts ask every step).
std::vector<const double*>& ColumnTable(Index m) {
  thread_local std::vector<const double*> table;
  table.resize(m);
  return table;
}

}  // namespace

void ThinProduct(const Eigen::Ref<const Eigen::MatrixXd>& B, const Eigen::Ref<const RowMatrix>& X,
                 Eigen::Ref<Eigen::MatrixXd> Y) {
  std::vector<const double*>& cols = ColumnTable(B.cols());
  for (Index j = 0; j < B.cols(); ++j) cols[j] = B.data() + j * B.outerStride();
  ProductOfColumns(cols.data(), B.rows(), X, Y);
}

void ThinProduct(const Eigen::Ref<const Eigen::MatrixXd>& B, const int* columns,
                 const Eigen::Ref<const RowMatrix>& X, Eigen::Ref<Eigen::MatrixXd> Y) {
  std::vector<const double*>& cols = ColumnTable(X.rows());
  for (Index j = 0; j < X.rows(); ++j) cols[j] = B.data() + columns[j] * B.outerStride();
  ProductOfColumns(cols.data(), B.rows(), X, Y);
}

}  // namespace cmerl
