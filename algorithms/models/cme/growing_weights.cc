#include "algorithms/models/cme/growing_weights.h"

#include <algorithm>

#include "backends/base/capacity.h"
#include "backends/column_major_gram.h"

namespace cmerl {

void GrowingWeights::Clear() {
  rows_ = cols_ = 0;
  updated_columns_ = 0;
  pending_.valid = false;
}

bool GrowingWeights::Append(KernelSystem* system, const GaussianKernel& kernel, const RowMatrix& X,
                            const RowMatrix& X_new, double ridge, std::string* error) {
  pending_.valid = false;
  if (rows_ == 0 || rows_ != X.rows() || system->size() != X.rows())
    return system->AppendKernel(X_new, error);
  Pending& p = pending_;
  // E = A⁻¹B with the system's own solve, before it grew.
  if (!system->AppendKernelSolving(X_new, &p.E, error)) return false;
  p.kernel = kernel;
  p.X_new = X_new;
  p.B = ColumnMajorGram(kernel, X, X_new);
  Eigen::MatrixXd S = ColumnMajorGram(kernel, X_new, X_new);
  S.diagonal().array() += ridge;
  S.noalias() -= p.B.transpose() * p.E;
  p.schur.compute(S);
  if (p.schur.info() != Eigen::Success) {
    *error = "CME-Schur: the Schur complement of the grown kernel system is not positive definite";
    return false;
  }
  p.from_rows = rows_;
  p.valid = true;
  return true;
}

void GrowingWeights::Reserve(Eigen::Index rows, Eigen::Index cols, int actions) {
  if (static_cast<double>(rows) * cols * (actions + 1) > static_cast<double>(max_doubles_)) return;
  alpha_.resize(actions);
  for (Eigen::MatrixXd& alpha : alpha_) ReserveTopLeft(&alpha, rows, cols);
  ReserveTopLeft(&scratch_, rows, cols);
}

Eigen::Block<Eigen::MatrixXd> GrowingWeights::Scratch() {
  ReserveTopLeft(&scratch_, rows_, cols_);
  return scratch_.topLeftCorner(rows_, cols_);
}

bool GrowingWeights::Refresh(const KernelSystem& system, const std::vector<RowMatrix>& queries,
                             const ActionFactoredWeights* factored, const RowMatrix* states) {
  const Eigen::Index n = system.size(), q = queries.front().rows();
  const auto actions = static_cast<Eigen::Index>(queries.size());
  if (static_cast<double>(n) * q * (actions + 1) > static_cast<double>(max_doubles_)) {
    Clear();
    return false;
  }
  const Pending& p = pending_;
  const bool update = p.valid && p.from_rows == rows_ && n == rows_ + p.X_new.rows() &&
                      q >= cols_ && static_cast<Eigen::Index>(alpha_.size()) == actions;
  const Eigen::Index old_rows = update ? rows_ : 0, old_cols = update ? cols_ : 0;
  alpha_.resize(actions);
  const bool all_actions = factored && factored->ready() && states;
  // Bᵀα = Eᵀk(X, Q) of every action at once from the product kernel, or per action.
  const double* e_products = nullptr;
  if (all_actions && old_cols > 0)
    e_products = factored->TransposedProducts(p.E, states->topRows(old_cols)).data();
  for (Eigen::Index a = 0; a < actions; ++a) {
    Eigen::MatrixXd& alpha = alpha_[a];
    ReserveTopLeft(&alpha, n, q);
    if (old_cols == 0) continue;
    const RowMatrix old_queries = queries[a].topRows(old_cols);
    auto top = alpha.topLeftCorner(old_rows, old_cols);
    // β = S⁻¹(k(X_new, Q) − Bᵀα), then α ← α − Eβ.
    Eigen::MatrixXd beta = ColumnMajorGram(p.kernel, p.X_new, old_queries);
    const Eigen::Index m = beta.rows();
    if (e_products)
      beta -= Eigen::Map<const Eigen::MatrixXd>(e_products + a * m * old_cols, m, old_cols);
    else
      beta.noalias() -= p.B.transpose() * top;
    p.schur.solveInPlace(beta);
    top.noalias() -= p.E * beta;
    alpha.block(old_rows, 0, n - old_rows, old_cols) = beta;
  }
  // The new queries' columns.
  if (all_actions) {
    // Every action's at once, in chunks of states whose columns under all actions (and the
    // factored path's products, as many again) stay about one action's cache matrix.
    const Eigen::Index chunk = std::max<Eigen::Index>(64, q / actions);
    for (Eigen::Index first = old_cols; first < q; first += chunk) {
      const Eigen::Index count = std::min(chunk, q - first);
      const auto all = factored->Solve(states->middleRows(first, count));  // action a at a·count
      for (Eigen::Index a = 0; a < actions; ++a)
        alpha_[a].block(0, first, n, count) = all.middleCols(a * count, count);
    }
  } else if (q > old_cols) {
    Eigen::MatrixXd solved;
    for (Eigen::Index a = 0; a < actions; ++a) {
      system.SolveKernel(queries[a].bottomRows(q - old_cols), &solved);
      alpha_[a].block(0, old_cols, n, q - old_cols) = solved;
    }
  }
  rows_ = n;
  cols_ = q;
  updated_columns_ = old_cols;
  pending_.valid = false;
  return true;
}

}  // namespace cmerl
