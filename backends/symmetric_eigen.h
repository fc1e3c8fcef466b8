#pragma once
// The symmetric eigendecomposition A = V diag(w) Vᵀ, by LAPACK's divide and conquer (dsyevd).
// It serves every "one eigendecomposition, every ridge" cross-validation (CME §3.1, PCME Alg 25,
// the pursuit's ridge CV). Eigenvalues ascend, as Eigen's SelfAdjointEigenSolver orders them;
// dsyevd is several times faster than it at the sizes used (BM_SymmetricEigen, `make bench`).
#include <Eigen/Dense>

namespace cmerl {

// Reads A's lower triangle and overwrites A with V; false if LAPACK reports a failure.
bool SymmetricEigen(Eigen::MatrixXd* A, Eigen::VectorXd* w);

}  // namespace cmerl
