#pragma once
// A positive semi-definite matrix as a low-rank factor, A ≈ W Wᵀ (W: n × r), by LAPACK's
// pivoted Cholesky (dpstrf), which stops when the largest diagonal entry of the residual
// A − W Wᵀ falls to `tolerance`. The residual is positive semi-definite, so every entry of it is
// at most `tolerance` in absolute value. The CME's cross-validation uses it for the next-state
// Gram L, whose numerical rank on mountain car is a few percent of n (cme.cc).
#include <Eigen/Dense>

namespace cmerl {

// Reads A's lower triangle. False if LAPACK reports an illegal argument; a rank below n is not
// an error. For A not semi-definite dpstrf stops at the first pivot ≤ tolerance, and the bound
// above need not hold.
bool PivotedCholesky(Eigen::MatrixXd A, double tolerance, Eigen::MatrixXd* W);

}  // namespace cmerl
