#pragma once
// TopNMax (thesis §6.1.2, fig. 6.3; Shazeer et al. 2017): softmax over the N largest logits,
// zero elsewhere, so a deep CME's weights α are a distribution (the pseudo-MDP contraction holds
// by construction) with N non-zeros. N ≥ the logits' length is the dense softmax of DCCME.
// The backward pass is as sparse as the forward: only the kept logits receive gradient.
#include <vector>

#include <Eigen/Core>

namespace cmerl {

struct TopNMaxResult {
  std::vector<int> index;       // kept logits, largest first (ties: the lower index first)
  Eigen::VectorXd probability;  // softmax over them, summing to 1
};

// `logits` must be finite and non-empty.
TopNMaxResult TopNMax(const Eigen::Ref<const Eigen::VectorXd>& logits, int n);

// dL/d(kept logits) from dL/dα on the kept entries (same order): the softmax Jacobian
// diag(p) − p pᵀ applied to it.
Eigen::VectorXd TopNMaxBackward(const TopNMaxResult& forward,
                                const Eigen::Ref<const Eigen::VectorXd>& alpha_gradient);

}  // namespace cmerl
