#pragma once
// Covariance tapering (Furrer, Genton & Nychka 2006): the Gaussian kernel multiplied by a
// compactly supported Wendland function,
//   k_T(x, y) = k(x, y) · W(d / R),   d = √((x−y)ᵀM(x−y)),  R = radius · σ,
//   W(r) = (1 − r)₊^(ℓ+1) ((ℓ+1) r + 1),  ℓ = ⌊dim/2⌋ + 2   (Wendland's ψ_{dim,1}),
// positive definite on R^dim, so k_T is positive definite too (Schur product theorem) and its
// Gram matrix is sparse: entries vanish beyond scaled distance R.
#include <Eigen/SparseCore>

#include "backends/kernel.h"

namespace cmerl {

using SparseColMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

// W(r) for points of dimension `dim`; 0 for r ≥ 1.
double WendlandTaper(double r, int dim);

// k_T(x_i, y_j) as a sparse |X| × |Y| matrix. With lower_only (X and Y the same points) only the
// entries i ≥ j are stored, the diagonal included.
SparseColMatrix TaperedGram(const GaussianKernel& kernel, double radius, const RowMatrix& X,
                            const RowMatrix& Y, bool lower_only);

// The same, dense and full, by the plain double loop: the tests' independent reference.
Eigen::MatrixXd TaperedGramDense(const GaussianKernel& kernel, double radius, const RowMatrix& X,
                                 const RowMatrix& Y);

}  // namespace cmerl
