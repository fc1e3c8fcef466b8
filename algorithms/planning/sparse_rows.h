#pragma once
// A model's raw weights α (one column per query, n × q) turned into the planner's CSR rows (one
// row per query) in one pass per column: row i holds rule_for(α.col(i)) applied to each entry
// of column i, without its zeros and subnormals. Subnormal weights slow the planner's products
// and dense LU by an order of magnitude. The rule is built from the column (the L1 contraction's
// threshold, say), so α is read and never written: no n × q copy to contract in place, no
// triplets to sort. Columns are split among OpenMP threads in contiguous ranges, each kept in
// order, so the matrix does not depend on the number of threads.
#include <omp.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "algorithms/planning/weight_matrix.h"
#include "backends/base/team_threshold.h"

namespace cmerl {

// RuleFor: a callable taking a column (Eigen::Ref<const Eigen::VectorXd>) and returning a
// callable double → double for its entries.
template <typename RuleFor>
SparseRowMatrix SparseRowsOfColumns(const Eigen::Ref<const Eigen::MatrixXd>& alpha,
                                    const RuleFor& rule_for) {
  const Eigen::Index n = alpha.rows(), q = alpha.cols();
  const int teams = WorthATeam(q) ? omp_get_max_threads() : 1;
  std::vector<std::vector<int>> index(teams);
  std::vector<std::vector<double>> value(teams);
  SparseRowMatrix out(q, n);
  int* outer = out.outerIndexPtr();  // compressed, all zero: row i's count goes to outer[i + 1]
#pragma omp parallel num_threads(teams) if (teams > 1)
  {
    const int t = omp_get_thread_num(), used = omp_get_num_threads();
    std::vector<int>& idx = index[t];
    std::vector<double>& val = value[t];
    for (Eigen::Index i = q * t / used; i < q * (t + 1) / used; ++i) {
      const auto column = alpha.col(i);
      const auto rule = rule_for(Eigen::Ref<const Eigen::VectorXd>(column));
      const size_t before = idx.size();
      for (Eigen::Index j = 0; j < n; ++j) {
        const double v = rule(column[j]);
        if (std::abs(v) < std::numeric_limits<double>::min()) continue;  // zero or subnormal
        idx.push_back(static_cast<int>(j));
        val.push_back(v);
      }
      outer[i + 1] = static_cast<int>(idx.size() - before);
    }
  }
  for (Eigen::Index i = 0; i < q; ++i) outer[i + 1] += outer[i];
  out.resizeNonZeros(outer[q]);
  int* inner = out.innerIndexPtr();
  double* values = out.valuePtr();
  for (int t = 0; t < teams; ++t) {  // the ranges in thread order are the rows in order
    inner = std::copy(index[t].begin(), index[t].end(), inner);
    values = std::copy(value[t].begin(), value[t].end(), values);
  }
  return out;
}

}  // namespace cmerl
