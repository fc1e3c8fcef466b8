#include "backends/symmetric_eigen.h"

#include <lapacke.h>

namespace cmerl {

bool SymmetricEigen(Eigen::MatrixXd* A, Eigen::VectorXd* w) {
  const int n = static_cast<int>(A->rows());
  w->resize(n);
  if (n == 0) return true;
  return LAPACKE_dsyevd(LAPACK_COL_MAJOR, 'V', 'L', n, A->data(), n, w->data()) == 0;
}

}  // namespace cmerl
