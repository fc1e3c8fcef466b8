#include "backends/thin_product.h"

#include <algorithm>
#include <cmath>
#include <vector>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define CMERL_THIN_PRODUCT_X86 1
#endif

namespace cmerl {
namespace {

using Index = Eigen::Index;

// Rows [first, n) of Y = [cols[0] … cols[m − 1]] X, by the documented chain, one entry at a time.
void ChainRows(const double* const* cols, Index first, Index n, const double* x, Index ldx, Index m,
               Index q, double* y, Index ldy) {
  for (Index k = 0; k < q; ++k)
    for (Index j = 0; j < m; ++j) {
      const double xjk = x[j * ldx + k];
      const double* bj = cols[j];
      double* yk = y + k * ldy;
      for (Index i = first; i < n; ++i) yk[i] = std::fma(bj[i], xjk, yk[i]);
    }
}

#ifdef CMERL_THIN_PRODUCT_X86
// Both vector kernels walk Y the same way. B's columns in groups of 16: for each block of rows,
// the group's 16 column segments are used for every tile of Y before the next rows, so B is read
// from memory once. Those 16 strided streams are more than the hardware prefetcher follows;
// prefetching each 64 doubles ahead took q = 20 at n = 2800 from 9.9 to 7.4 ms (BLAS: 13.2 ms)
// in a scratch run of the AVX2 loop. Y in panels of at most 64 columns, so that the tiles a group
// of B meets stay in cache (n × 64 doubles: 1.4 MB at n = 2800); each panel reads B once more.
constexpr Index kGroup = 16, kAhead = 64, kPanel = 64;

// A tile of Y: 8 rows (two registers) by kCols ≤ 6 columns, 12 accumulators, 2 registers of B
// and a broadcast of X: 15 of AVX2's 16. It adds `count` columns of B (cols[j] + i: rows i to
// i + 7 of the j-th) to what the tile holds, each by one fused multiply-add in order.
template <int kCols>
[[gnu::target("avx2,fma")]] void Tile(const double* const* cols, Index i, const double* x,
                                      Index ldx, int count, double* y, Index ldy) {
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

// Rows [0, 8⌊n/8⌋) by 8-row AVX2 tiles; returns the rows done.
[[gnu::target("avx2,fma")]] Index ProductAvx2(const double* const* cols, Index n, Index m, Index q,
                                              const double* x, Index ldx, double* y, Index ldy) {
  constexpr Index kRows = 8, kCols = 6;
  const Index tiled_rows = n / kRows * kRows;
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
  return tiled_rows;
}

// The AVX-512 tile: 8·kRegs rows (kRegs registers of 8) by kCols ≤ 12 columns, up to 24
// accumulators of AVX-512's 32, by the same chains as the AVX2 tile. On the CPUs whose FMA units
// are 512 bits wide it does up to twice the AVX2 tile's flops per cycle.
template <int kRegs, int kCols>
[[gnu::target("avx512f")]] void Tile512(const double* const* cols, Index i, const double* x,
                                        Index ldx, int count, double* y, Index ldy) {
  __m512d acc[kCols][kRegs];
#pragma GCC unroll 12
  for (int k = 0; k < kCols; ++k)
#pragma GCC unroll 2
    for (int r = 0; r < kRegs; ++r) acc[k][r] = _mm512_loadu_pd(y + k * ldy + 8 * r);
  for (int j = 0; j < count; ++j) {
    const double* b = cols[j] + i;
    __m512d bv[kRegs];
#pragma GCC unroll 2
    for (int r = 0; r < kRegs; ++r) bv[r] = _mm512_loadu_pd(b + 8 * r);
#pragma GCC unroll 12
    for (int k = 0; k < kCols; ++k) {
      const __m512d xk = _mm512_set1_pd(x[j * ldx + k]);
#pragma GCC unroll 2
      for (int r = 0; r < kRegs; ++r) acc[k][r] = _mm512_fmadd_pd(bv[r], xk, acc[k][r]);
    }
  }
#pragma GCC unroll 12
  for (int k = 0; k < kCols; ++k)
#pragma GCC unroll 2
    for (int r = 0; r < kRegs; ++r) _mm512_storeu_pd(y + k * ldy + 8 * r, acc[k][r]);
}

template <int kRegs, int... kCols>
constexpr TileFn kTiles512Of[] = {nullptr, Tile512<kRegs, kCols>...};
template <int kRegs>
constexpr const TileFn* kTiles512 = kTiles512Of<kRegs, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12>;

// Rows [0, 8⌊n/8⌋) by 16-row AVX-512 tiles and, where 8 rows are left, one 8-row tile; returns
// the rows done. A panel's columns go in tiles of 12, its last 13 to 24 split into two halves, so
// that no tile of a panel wider than 12 has fewer than 7 columns (14 chains against the FMA's
// latency).
[[gnu::target("avx512f")]] Index ProductAvx512(const double* const* cols, Index n, Index m, Index q,
                                               const double* x, Index ldx, double* y, Index ldy) {
  constexpr Index kCols = 12;
  const Index rows16 = n / 16 * 16, tiled_rows = n / 8 * 8;
  for (Index k0 = 0; k0 < q; k0 += kPanel) {
    const Index k_end = std::min(q, k0 + kPanel);
    for (Index j0 = 0; j0 < m; j0 += kGroup) {
      const int count = static_cast<int>(std::min(kGroup, m - j0));
      const double* const* bj = cols + j0;
      const double* xj = x + j0 * ldx;
      for (Index i = 0; i < tiled_rows; i += 16) {
        const bool full = i < rows16;
        for (int j = 0; j < count; ++j) {
          _mm_prefetch(reinterpret_cast<const char*>(bj[j] + i + kAhead), _MM_HINT_T0);
          _mm_prefetch(reinterpret_cast<const char*>(bj[j] + i + kAhead + 8), _MM_HINT_T0);
        }
        const TileFn* tiles = full ? kTiles512<2> : kTiles512<1>;
        for (Index k = k0, w; k < k_end; k += w) {
          const Index left = k_end - k;
          w = left > kCols && left <= 2 * kCols ? (left + 1) / 2 : std::min(kCols, left);
          tiles[w](bj, i, xj + k, ldx, count, y + k * ldy + i, ldy);
        }
      }
    }
  }
  return tiled_rows;
}
#endif

// Y = [cols[0] … cols[m − 1]] X for n-row columns of B wherever they lie.
void ProductOfColumns(const double* const* cols, Index n, const Eigen::Ref<const RowMatrix>& X,
                      Eigen::Ref<Eigen::MatrixXd> Y, ThinProductKernel kernel) {
  const Index m = X.rows(), q = X.cols();
  const Index ldx = X.outerStride(), ldy = Y.outerStride();
  const double* x = X.data();
  double* y = Y.data();
  Y.setZero();  // every chain starts from +0
  Index tiled_rows = 0;
#ifdef CMERL_THIN_PRODUCT_X86
  if (kernel == ThinProductKernel::kAvx512)
    tiled_rows = ProductAvx512(cols, n, m, q, x, ldx, y, ldy);
  else if (kernel == ThinProductKernel::kAvx2)
    tiled_rows = ProductAvx2(cols, n, m, q, x, ldx, y, ldy);
#endif
  ChainRows(cols, tiled_rows, n, x, ldx, m, q, y, ldy);  // the rest (all rows when portable)
}

// B's column pointers, a table per thread kept across calls (the rollouts ask every step).
std::vector<const double*>& ColumnTable(Index m) {
  thread_local std::vector<const double*> table;
  table.resize(m);
  return table;
}

}  // namespace

std::vector<ThinProductKernel> ThinProductKernelsHere() {
  std::vector<ThinProductKernel> kernels = {ThinProductKernel::kPortable};
#ifdef CMERL_THIN_PRODUCT_X86
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
    kernels.push_back(ThinProductKernel::kAvx2);
  if (__builtin_cpu_supports("avx512f")) kernels.push_back(ThinProductKernel::kAvx512);
#endif
  return kernels;
}

ThinProductKernel FastestThinProductKernel() {
  static const ThinProductKernel fastest = ThinProductKernelsHere().back();
  return fastest;
}

void ThinProduct(const Eigen::Ref<const Eigen::MatrixXd>& B, const Eigen::Ref<const RowMatrix>& X,
                 Eigen::Ref<Eigen::MatrixXd> Y, ThinProductKernel kernel) {
  std::vector<const double*>& cols = ColumnTable(B.cols());
  for (Index j = 0; j < B.cols(); ++j) cols[j] = B.data() + j * B.outerStride();
  ProductOfColumns(cols.data(), B.rows(), X, Y, kernel);
}

void ThinProduct(const Eigen::Ref<const Eigen::MatrixXd>& B, const int* columns,
                 const Eigen::Ref<const RowMatrix>& X, Eigen::Ref<Eigen::MatrixXd> Y,
                 ThinProductKernel kernel) {
  std::vector<const double*>& cols = ColumnTable(X.rows());
  for (Index j = 0; j < X.rows(); ++j) cols[j] = B.data() + columns[j] * B.outerStride();
  ProductOfColumns(cols.data(), B.rows(), X, Y, kernel);
}

}  // namespace cmerl
