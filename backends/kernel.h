#pragma once
// Scaled Gaussian kernels, thesis §3.1.3:
//   k(x, x') = exp(-(x - x')ᵀ M (x - x') / (2σ²)),  M = diag(scaling).
// Points are the rows of row-major matrices so that one point is contiguous in memory.
#include <Eigen/Dense>
#include <string>

namespace cmerl {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowMatrixF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct GaussianKernel {
  Eigen::VectorXd scaling;  // the diagonal of M, one entry per coordinate
  double bandwidth = 1.0;   // σ

  // True when the scaling is finite and non-negative and σ > 0; otherwise says why.
  bool IsValid(std::string* error) const;
  double operator()(const Eigen::Ref<const Eigen::VectorXd>& x,
                    const Eigen::Ref<const Eigen::VectorXd>& y) const;
};

// The Gram builders work in 256 × 256 tiles (OpenMP over row tiles), computing each distance by
// direct differences Σ_k M_k (x_ik − y_jk)², vectorised along j: no cancellation, so no clamp.
// When X and Y are the same object only the lower triangle is computed and then mirrored.
// Above kDirectDistanceMaxDim coordinates one GEMM (|x|² + |y|² − 2xᵀy, clamped at 0) is
// cheaper and is used instead.
// *G (or *D) is resized only when its shape changes, so a caller can reuse its buffer.

constexpr Eigen::Index kDirectDistanceMaxDim = 16;

// D(i, j) = (x_i - y_j)ᵀ M (x_i - y_j).
void ScaledSquaredDistances(const RowMatrix& X, const RowMatrix& Y,
                            const Eigen::VectorXd& scaling, RowMatrix* D);

// G(i, j) = k(x_i, y_j).
void GramMatrix(const GaussianKernel& kernel, const RowMatrix& X, const RowMatrix& Y,
                RowMatrix* G);

// The same in single precision (coordinates rounded to float, then the same tiles): half the
// memory and twice the SIMD width. Accuracy, for coordinates scaled by √M of modest size: each
// scaled difference carries relative error ≤ 2ε_f and the sum of d squares ≤ (d + 2)ε_f, so
// |ΔG| ≤ G·t·(d + 3)ε_f + ε_f ≤ ((d + 3)/e + 1)ε_f (t = −ln G, max t e^−t = 1/e) plus the float
// rounding of the inputs, which tests/backends/kernel_test.cc bounds at 1e-6 absolute for d ≤ 4.
void GramMatrixFloat(const GaussianKernel& kernel, const RowMatrix& X, const RowMatrix& Y,
                     RowMatrixF* G);

// exp(x), flushed to 0 where it would be subnormal (x < −708): kernel values that small carry
// no information, and subnormal operands slow dense products down by an order of magnitude.
double KernelExp(double exponent);

// Log-spaced grid of `count` values from lo to hi inclusive (2^linspace(log2 lo, log2 hi)).
Eigen::VectorXd LogSpaced(double lo, double hi, int count);

}  // namespace cmerl
