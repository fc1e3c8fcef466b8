#pragma once
// The Gram matrix k(X, Y) as a column-major Eigen::MatrixXd, the layout the solvers and products
// take (GramMatrix in kernel.h builds it row-major, tile by tile).
#include <Eigen/Dense>

#include "backends/kernel.h"

namespace cmerl {

inline Eigen::MatrixXd ColumnMajorGram(const GaussianKernel& k, const RowMatrix& X,
                                       const RowMatrix& Y) {
  RowMatrix g;
  GramMatrix(k, X, Y, &g);
  return g;
}

}  // namespace cmerl
