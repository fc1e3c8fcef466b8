#include "algorithms/planning/weight_matrix.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace cmerl {

double WeightMatrix::RowSum(Eigen::Index row) const {
  if (!is_sparse_) return dense_.row(row).sum();
  double s = 0.0;
  for (SparseRowMatrix::InnerIterator it(sparse_, row); it; ++it) s += it.value();
  return s;
}

double WeightMatrix::RowL1(Eigen::Index row) const {
  if (!is_sparse_) return dense_.row(row).lpNorm<1>();
  double s = 0.0;
  for (SparseRowMatrix::InnerIterator it(sparse_, row); it; ++it) s += std::abs(it.value());
  return s;
}

namespace {
// The q-quantile by the nearest-rank rule on a copy.
double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}
}  // namespace

WeightStats ComputeWeightStats(const std::vector<WeightMatrix>& matrices) {
  std::vector<double> mass, l1;
  for (const auto& w : matrices) {
    for (Eigen::Index i = 0; i < w.rows(); ++i) {
      mass.push_back(w.RowSum(i));
      l1.push_back(w.RowL1(i));
    }
  }
  return ComputeWeightStats(std::move(mass), std::move(l1));
}

WeightStats ComputeWeightStats(std::vector<double> mass, std::vector<double> l1) {
  return {Quantile(mass, 0.5), Quantile(mass, 0.1), Quantile(l1, 0.5), Quantile(l1, 0.1)};
}

}  // namespace cmerl
