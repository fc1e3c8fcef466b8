#pragma once
// The CME's raw weights α(s, a) = A⁻¹ k(X, (s, a)) of every action at once, from the product
// structure of its kernel. With M_SA diagonal, k((sᵢ, bᵢ), (s, a)) = k_S(sᵢ, s) k_A(bᵢ, a), and
// the training actions bᵢ take the MDP's |A| values, so with I_c = {i : bᵢ = c}
//   α(·, a) = Σ_c k_A(c, a) Y_c,   Y_c = (A⁻¹)[:, I_c] K_S[I_c, ·]:
// all |A| of the Y_c cost 2n²q flop together (Σ_c |I_c| = n), where solving each action's
// kernel columns costs 2n²q per action; the mix is one product of (nq × P)(P × |A|) over the P
// actions present in the data.
// On the quadrocopter's 81 and 169 actions that is the planner's and the rollouts' weights
// about |A| times cheaper. It needs A⁻¹ itself (the schur backend keeps it), whose columns I_c
// the thin product reads where they lie (thin_product.h), in the order of the training points.
#include <vector>

#include "backends/kernel_system.h"
#include "data/mdps/mdp.h"

namespace cmerl {

class ActionFactoredWeights {
 public:
  // For the system's current A (n training points X = [states, action values of `actions`]);
  // false, and nothing held, when the backend keeps no explicit inverse. The system must outlive
  // this and not change before the next Prepare or Clear: Solve reads its A⁻¹.
  bool Prepare(const Mdp& mdp, const KernelSystem& system, const GaussianKernel& kernel,
               const RowMatrix& train_states, const std::vector<int>& actions);
  void Clear();
  bool ready() const { return ready_; }
  // Raw α of every query state under every action: n × (|A|·q), action a's q columns at
  // a·q (the training points in their original order). A view of buffers kept across calls
  // (a chunk of the support's weights is about a gigabyte, whose first touch would cost as
  // much as its products): valid until the next Solve.
  Eigen::Map<Eigen::MatrixXd> Solve(const RowMatrix& states) const;

  // Eᵀ k(X, (s, a)) of every query state under every action, for E with one row per training
  // point in their original order (rows past E's end count as zero: E of the system before an
  // append) and m columns: m × (|A|·q), action a's q columns at a·q. With the product kernel it
  // is Σ_c k_A(c, a) E[I_c, :]ᵀ K_S[I_c, ·], 2nmq flop for all actions where each action's own
  // product costs 2nmq (the block update's Bᵀα = Eᵀk(X, Q), growing_weights.h). A view of a
  // buffer kept across calls, valid until the next call.
  Eigen::Map<Eigen::MatrixXd> TransposedProducts(const Eigen::MatrixXd& E,
                                                 const RowMatrix& states) const;

 private:
  bool ready_ = false;
  GaussianKernel state_kernel_;
  const KernelSystem* system_ = nullptr;  // whose A⁻¹ Solve reads
  Eigen::Index n_ = 0;
  std::vector<int> order_;             // training point of each grouped position
  RowMatrix states_by_action_;         // the training states in the same order
  std::vector<Eigen::Index> begin_;    // action c's columns: [begin_[c], begin_[c + 1])
  std::vector<int> present_;           // the actions c with training points
  Eigen::MatrixXd action_kernel_;      // k_A(c, a), |A| × |A|
  mutable std::vector<double> y_, alpha_, z_, products_;
};

}  // namespace cmerl
