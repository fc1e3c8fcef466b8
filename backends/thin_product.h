#pragma once
// Y = B X for a tall B (n × m, column-major) and a thin X (m × q with q up to a few tens): the
// CME's α = A⁻¹ k(X, Q) at the rollouts' 1–22 query states and the planner's chunks of 64
// (action_factored_weights.cc). A general GEMM packs B into panels before it multiplies; with
// thin X each element of B is used only 2q times, so packing it (a read and a write of all of B)
// costs as much as the product: OpenBLAS spent 26 % of `make bench-peer`'s samples in
// `dgemm_itcopy`. This product reads B where it lies, once, 8 or 16 rows by 16 columns at a time,
// with B's columns prefetched ahead (thin_product.cc; measured in `BM_ThinProduct`). The portable
// build (x86-64-v3) still takes AVX-512 where the CPU has it, chosen at run time: OpenBLAS's
// kernel on these AMD EPYC machines is its AVX2 one (`dgemm_kernel_HASWELL`).
//
// Every Yᵢₖ is one chain of fused multiply-adds over j = 0, 1, …, m − 1 in order, so its bits
// depend only on row i of B and column k of X: not on q, the other columns, the blocking, the
// alignment or the instruction set: every kernel below gives the same bits.
#include <Eigen/Core>
#include <vector>

#include "backends/kernel.h"

namespace cmerl {

// The product's kernels: one entry at a time (any CPU), 8-row AVX2 tiles, 16-row AVX-512 tiles.
enum class ThinProductKernel { kPortable, kAvx2, kAvx512 };

// The kernels this CPU runs, from the portable one up; the fastest is the last (chosen once).
// A kernel passed to ThinProduct must be one of these: another would be an illegal instruction.
std::vector<ThinProductKernel> ThinProductKernelsHere();
ThinProductKernel FastestThinProductKernel();

// Y = B X. Y must be B.rows() × X.cols() and must not overlap B or X.
void ThinProduct(const Eigen::Ref<const Eigen::MatrixXd>& B, const Eigen::Ref<const RowMatrix>& X,
                 Eigen::Ref<Eigen::MatrixXd> Y,
                 ThinProductKernel kernel = FastestThinProductKernel());

// Y = B[:, columns] X: the X.rows() columns of B that `columns` lists, in that order, read where
// they lie (no gathered copy of them), with the bits of ThinProduct on the gathered matrix.
void ThinProduct(const Eigen::Ref<const Eigen::MatrixXd>& B, const int* columns,
                 const Eigen::Ref<const RowMatrix>& X, Eigen::Ref<Eigen::MatrixXd> Y,
                 ThinProductKernel kernel = FastestThinProductKernel());

}  // namespace cmerl
