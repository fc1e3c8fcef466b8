#include "algorithms/models/cme/action_factored_weights.h"

#include <algorithm>
#include <cassert>
#include <numeric>

#include "backends/thin_product.h"
#include "data/dataset.h"

namespace cmerl {

bool ActionFactoredWeights::Prepare(const Mdp& mdp, const KernelSystem& system,
                                    const GaussianKernel& kernel, const RowMatrix& train_states,
                                    const std::vector<int>& actions) {
  Clear();
  const int A = mdp.NumActions();
  const Eigen::Index n = train_states.rows(), ds = train_states.cols();
  std::vector<int>& order = order_;
  order.resize(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int i, int j) { return actions[i] < actions[j]; });
  if (system.Inverse().rows() != n) return false;  // no explicit inverse
  system_ = &system;
  n_ = n;
  states_by_action_ = train_states(order, Eigen::all);
  begin_.assign(A + 1, 0);
  for (int i : order) ++begin_[actions[i] + 1];
  std::partial_sum(begin_.begin(), begin_.end(), begin_.begin());
  for (int c = 0; c < A; ++c)
    if (begin_[c + 1] > begin_[c]) present_.push_back(c);
  state_kernel_ = {kernel.scaling.head(ds), kernel.bandwidth};
  const RowMatrix values = ActionValueRows(mdp);
  RowMatrix k;
  GramMatrix({kernel.scaling.tail(values.cols()), kernel.bandwidth}, values, values, &k);
  action_kernel_ = k;
  ready_ = true;
  return true;
}

void ActionFactoredWeights::Clear() {
  ready_ = false;
  system_ = nullptr;
  n_ = 0;
  states_by_action_.resize(0, 0);
  order_.clear();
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
  const KernelSystem::InverseView inverse = system_->Inverse();
  assert(inverse.rows() == n && "the system changed after Prepare");
  Eigen::Map<Eigen::MatrixXd> y(y_.data(), n, q * P);
  // Thin: 1–22 states in the rollouts, chunks of 64 or the 200 new rows' states in planning,
  // where a GEMM would spend about as long packing A⁻¹ as multiplying it (thin_product.h).
  for (Eigen::Index p = 0; p < P; ++p) {
    const Eigen::Index b = begin_[present_[p]], m = begin_[present_[p] + 1] - b;
    ThinProduct(inverse, order_.data() + b, ks.middleRows(b, m), y.middleCols(p * q, q));
  }
  // α(·, a) = Σ_c k_A(c, a) Y_c over the actions c in the data: each Y_c is n·q contiguous
  // doubles, a column of (nq × P).
  Eigen::Map<const Eigen::MatrixXd> y_flat(y_.data(), n * q, P);
  Eigen::Map<Eigen::MatrixXd> alpha_flat(alpha_.data(), n * q, A);
  alpha_flat.noalias() = y_flat * action_kernel_(present_, Eigen::all);
  return Eigen::Map<Eigen::MatrixXd>(alpha_.data(), n, q * A);
}

Eigen::Map<Eigen::MatrixXd> ActionFactoredWeights::TransposedProducts(
    const Eigen::MatrixXd& E, const RowMatrix& states) const {
  const Eigen::Index n = n_, m = E.cols(), q = states.rows();
  const Eigen::Index A = action_kernel_.rows(), P = static_cast<Eigen::Index>(present_.size());
  Eigen::MatrixXd e(n, m);  // E's rows grouped by action, zero past its end
  for (Eigen::Index k = 0; k < n; ++k)
    if (order_[k] < E.rows()) e.row(k) = E.row(order_[k]);
    else e.row(k).setZero();
  if (z_.size() < static_cast<size_t>(m * q * P)) z_.resize(m * q * P);
  if (products_.size() < static_cast<size_t>(m * q * A)) products_.resize(m * q * A);
  Eigen::Map<Eigen::MatrixXd> z(z_.data(), m, q * P);  // Z_c = E[I_c, :]ᵀ K_S[I_c, ·] at c·q
  // K_S in chunks of query states: a few tens of MB at a time, not n × q at once.
  constexpr Eigen::Index kChunk = 512;
  RowMatrix ks;
  for (Eigen::Index first = 0; first < q; first += kChunk) {
    const Eigen::Index count = std::min(kChunk, q - first);
    GramMatrix(state_kernel_, states_by_action_, states.middleRows(first, count), &ks);
    for (Eigen::Index p = 0; p < P; ++p) {
      const Eigen::Index b = begin_[present_[p]], size = begin_[present_[p] + 1] - b;
      z.middleCols(p * q + first, count).noalias() =
          e.middleRows(b, size).transpose() * ks.middleRows(b, size);
    }
  }
  Eigen::Map<const Eigen::MatrixXd> z_flat(z_.data(), m * q, P);
  Eigen::Map<Eigen::MatrixXd> out_flat(products_.data(), m * q, A);
  out_flat.noalias() = z_flat * action_kernel_(present_, Eigen::all);
  return Eigen::Map<Eigen::MatrixXd>(products_.data(), m, q * A);
}

}  // namespace cmerl
