#include "backends/tapered_kernel.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace cmerl {

double WendlandTaper(double r, int dim) {
  if (r >= 1.0) return 0.0;
  const int l = dim / 2 + 2;
  return std::pow(1.0 - r, l + 1) * ((l + 1) * r + 1.0);
}

SparseColMatrix TaperedGram(const GaussianKernel& kernel, double radius, const RowMatrix& X,
                            const RowMatrix& Y, bool lower_only) {
  const int dim = static_cast<int>(X.cols());
  const double cutoff = radius * kernel.bandwidth;  // R, in scaled distance
  const double c = -1.0 / (2.0 * kernel.bandwidth * kernel.bandwidth);
  const Eigen::VectorXd root = kernel.scaling.cwiseSqrt();
  const RowMatrix Xs = X * root.asDiagonal(), Ys = Y * root.asDiagonal();
  // Sort X by its first scaled coordinate: a column's neighbours lie in one window of that order.
  std::vector<int> order(Xs.rows());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return Xs(a, 0) < Xs(b, 0); });
  std::vector<double> first(order.size());
  for (size_t t = 0; t < order.size(); ++t) first[t] = Xs(order[t], 0);

  const Eigen::Index m = Ys.rows();
  std::vector<std::vector<std::pair<int, double>>> columns(m);
#pragma omp parallel for schedule(dynamic, 64)
  for (Eigen::Index j = 0; j < m; ++j) {
    const auto y = Ys.row(j);
    auto lo = std::lower_bound(first.begin(), first.end(), y[0] - cutoff) - first.begin();
    auto hi = std::upper_bound(first.begin(), first.end(), y[0] + cutoff) - first.begin();
    auto& col = columns[j];
    for (auto t = lo; t < hi; ++t) {
      const int i = order[t];
      if (lower_only && i < j) continue;
      const double d2 = (Xs.row(i) - y).squaredNorm();
      if (d2 >= cutoff * cutoff) continue;
      col.emplace_back(i, KernelExp(c * d2) * WendlandTaper(std::sqrt(d2) / cutoff, dim));
    }
    std::sort(col.begin(), col.end());
  }
  SparseColMatrix out(Xs.rows(), m);
  Eigen::VectorXi counts(m);
  for (Eigen::Index j = 0; j < m; ++j) counts[j] = static_cast<int>(columns[j].size());
  out.reserve(counts);
  for (Eigen::Index j = 0; j < m; ++j)
    for (const auto& [i, v] : columns[j]) out.insert(i, j) = v;
  out.makeCompressed();
  return out;
}

Eigen::MatrixXd TaperedGramDense(const GaussianKernel& kernel, double radius, const RowMatrix& X,
                                 const RowMatrix& Y) {
  Eigen::MatrixXd out(X.rows(), Y.rows());
  const double cutoff = radius * kernel.bandwidth;
  for (Eigen::Index i = 0; i < X.rows(); ++i)
    for (Eigen::Index j = 0; j < Y.rows(); ++j) {
      const double d2 = ((X.row(i) - Y.row(j)).array().square() * kernel.scaling.transpose().array()).sum();
      out(i, j) = kernel(X.row(i).transpose(), Y.row(j).transpose()) *
                  WendlandTaper(std::sqrt(d2) / cutoff, static_cast<int>(X.cols()));
    }
  return out;
}

}  // namespace cmerl
