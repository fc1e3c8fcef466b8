#include "backends/pivoted_cholesky.h"

#include <lapacke.h>

#include <vector>

namespace cmerl {

bool PivotedCholesky(Eigen::MatrixXd A, double tolerance, Eigen::MatrixXd* W) {
  const int n = static_cast<int>(A.rows());
  W->resize(n, 0);
  if (n == 0) return true;
  std::vector<lapack_int> piv(n);
  lapack_int rank = 0;
  // info > 0 only says the rank is below n, which is the point here.
  if (LAPACKE_dpstrf(LAPACK_COL_MAJOR, 'L', n, A.data(), n, piv.data(), &rank, tolerance) < 0)
    return false;
  // Pᵀ A P = L Lᵀ with L's first `rank` columns: row k of L belongs to the point piv[k] − 1.
  W->setZero(n, rank);
  for (int j = 0; j < rank; ++j)
    for (int k = j; k < n; ++k) (*W)(piv[k] - 1, j) = A(k, j);
  return true;
}

}  // namespace cmerl
