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

void WeightMatrix::RowDots(Eigen::Index begin, Eigen::Index end, const Eigen::VectorXd& v,
                           double* out) const {
  if (!is_sparse_) {
    for (Eigen::Index i = begin; i < end; ++i) out[i - begin] = dense_.row(i).dot(v);
    return;
  }
  const int* outer = sparse_.outerIndexPtr();  // compressed: the constructors make it so
  const int* index = sparse_.innerIndexPtr();
  const double* w = sparse_.valuePtr();
  const double* x = v.data();
  // Written as RowDot's `s += w * x` from s = 0, so that the compiler contracts it alike.
  const auto finish = [&](int k, int stop, double s) {
    for (; k < stop; ++k) s += w[k] * x[index[k]];
    return s;
  };
  Eigen::Index i = begin;
  for (; i + 4 <= end; i += 4) {
    const int b0 = outer[i], b1 = outer[i + 1], b2 = outer[i + 2], b3 = outer[i + 3];
    const int common = std::min({b1 - b0, b2 - b1, b3 - b2, outer[i + 4] - b3});
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    for (int k = 0; k < common; ++k) {
      s0 += w[b0 + k] * x[index[b0 + k]];
      s1 += w[b1 + k] * x[index[b1 + k]];
      s2 += w[b2 + k] * x[index[b2 + k]];
      s3 += w[b3 + k] * x[index[b3 + k]];
    }
    out[i - begin] = finish(b0 + common, b1, s0);
    out[i + 1 - begin] = finish(b1 + common, b2, s1);
    out[i + 2 - begin] = finish(b2 + common, b3, s2);
    out[i + 3 - begin] = finish(b3 + common, outer[i + 4], s3);
  }
  for (; i < end; ++i) out[i - begin] = finish(outer[i], outer[i + 1], 0.0);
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

WeightMatrix StackRows(std::vector<WeightMatrix> parts) {
  if (parts.size() == 1) return std::move(parts[0]);
  Eigen::Index rows = 0, nonzeros = 0;
  for (const auto& p : parts) rows += p.rows(), nonzeros += p.NonZeros();
  const Eigen::Index cols = parts.empty() ? 0 : parts[0].cols();
  if (parts.empty() || !parts[0].is_sparse()) {
    RowMatrix dense(rows, cols);
    Eigen::Index at = 0;
    for (const auto& p : parts) dense.middleRows(at, p.rows()) = p.dense(), at += p.rows();
    return WeightMatrix(std::move(dense));
  }
  SparseRowMatrix sparse(rows, cols);
  sparse.resizeNonZeros(nonzeros);
  int* outer = sparse.outerIndexPtr();
  Eigen::Index row = 0, at = 0;
  for (const auto& p : parts) {
    const SparseRowMatrix& s = p.sparse();
    for (Eigen::Index i = 0; i < s.rows(); ++i) outer[row + i] = static_cast<int>(at + s.outerIndexPtr()[i]);
    std::copy_n(s.innerIndexPtr(), s.nonZeros(), sparse.innerIndexPtr() + at);
    std::copy_n(s.valuePtr(), s.nonZeros(), sparse.valuePtr() + at);
    row += s.rows(), at += s.nonZeros();
  }
  outer[rows] = static_cast<int>(at);
  return WeightMatrix(std::move(sparse));
}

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
