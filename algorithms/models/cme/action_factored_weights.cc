#include "algorithms/models/cme/action_factored_weights.h"

#include <algorithm>
#include <numeric>

namespace cmerl {

bool ActionFactoredWeights::Prepare(const Mdp& mdp, const KernelSystem& system,
                                    const GaussianKernel& kernel, const RowMatrix& train_states,
                                    const std::vector<int>& actions) {
  Clear();
  const int A = mdp.NumActions();
  const Eigen::Index n = train_states.rows(), ds = train_states.cols();
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int i, int j) { return actions[i] < actions[j]; });
  if (!system.InverseColumns(order, &inverse_by_action_)) return false;
  n_ = n;
  states_by_action_ = train_states(order, Eigen::all);
  begin_.assign(A + 1, 0);
  for (int i : order) ++begin_[actions[i] + 1];
  std::partial_sum(begin_.begin(), begin_.end(), begin_.begin());
  for (int c = 0; c < A; ++c)
    if (begin_[c + 1] > begin_[c]) present_.push_back(c);
  state_kernel_ = {kernel.scaling.head(ds), kernel.bandwidth};
  RowMatrix values(A, kernel.scaling.size() - ds);
  for (int a = 0; a < A; ++a) values.row(a) = mdp.ActionValue(a).transpose();
  RowMatrix k;
  GramMatrix({kernel.scaling.tail(values.cols()), kernel.bandwidth}, values, values, &k);
  action_kernel_ = k;
  ready_ = true;
  return true;
}

void ActionFactoredWeights::Clear() {
  ready_ = false;
  n_ = 0;  // inverse_by_action_ keeps its storage: the next fit's is a little larger
  states_by_action_.resize(0, 0);
  begin_.clear();
  present_.clear();
}

Eigen::Map<Eigen::MatrixXd> ActionFactoredWeights::Solve(const RowMatrix& states) const {
  const Eigen::Index n = n_, q = states.rows();
  const Eigen::Index A = action_kernel_.rows(), P = static_cast<Eigen::Index>(present_.size());
  if (y_.size() < static_cast<size_t>(n * q * P)) y_.resize(n * q * P);
  if (alpha_.size() < static_cast<size_t>(n * q * A)) alpha_.resize(n * q * A);
  RowMatrix ks;  // k_S(training states by action, query states): n × q
  GramMatrix(state_kernel_, states_by_action_, states, &ks);
  Eigen::Map<Eigen::MatrixXd> y(y_.data(), n, q * P);
  for (Eigen::Index p = 0; p < P; ++p) {
    const Eigen::Index b = begin_[present_[p]], m = begin_[present_[p] + 1] - b;
    y.middleCols(p * q, q).noalias() =
        inverse_by_action_.block(0, b, n, m) * ks.middleRows(b, m);
  }
  // α(·, a) = Σ_c k_A(c, a) Y_c over the actions c in the data: each Y_c is n·q contiguous
  // doubles, a column of (nq × P).
  Eigen::Map<const Eigen::MatrixXd> y_flat(y_.data(), n * q, P);
  Eigen::Map<Eigen::MatrixXd> alpha_flat(alpha_.data(), n * q, A);
  alpha_flat.noalias() = y_flat * action_kernel_(present_, Eigen::all);
  return Eigen::Map<Eigen::MatrixXd>(alpha_.data(), n, q * A);
}

}  // namespace cmerl
