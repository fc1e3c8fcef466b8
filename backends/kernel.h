#pragma once
// Scaled Gaussian kernels, thesis §3.1.3:
//   k(x, x') = exp(-(x - x')ᵀ M (x - x') / (2σ²)),  M = diag(scaling).
// Points are the rows of row-major matrices so that one point is contiguous in memory.
#include <Eigen/Dense>
#include <string>

namespace cmerl {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct GaussianKernel {
  Eigen::VectorXd scaling;  // the diagonal of M, one entry per coordinate
  double bandwidth = 1.0;   // σ

  // True when the scaling is finite and non-negative and σ > 0; otherwise says why.
  bool IsValid(std::string* error) const;
  double operator()(const Eigen::Ref<const Eigen::VectorXd>& x,
                    const Eigen::Ref<const Eigen::VectorXd>& y) const;
};

// D(i, j) = (x_i - y_j)ᵀ M (x_i - y_j), the scaled squared distances between the rows of X and
// Y, clamped at zero (the expansion |x|² + |y|² - 2xᵀy can go slightly negative).
void ScaledSquaredDistances(const RowMatrix& X, const RowMatrix& Y,
                            const Eigen::VectorXd& scaling, RowMatrix* D);

// G(i, j) = k(x_i, y_j).
void GramMatrix(const GaussianKernel& kernel, const RowMatrix& X, const RowMatrix& Y,
                RowMatrix* G);

// exp(x), flushed to 0 where it would be subnormal (x < −708): kernel values that small carry
// no information, and subnormal operands slow dense products down by an order of magnitude.
double KernelExp(double exponent);

// Log-spaced grid of `count` values from lo to hi inclusive (2^linspace(log2 lo, log2 hi)).
Eigen::VectorXd LogSpaced(double lo, double hi, int count);

}  // namespace cmerl
