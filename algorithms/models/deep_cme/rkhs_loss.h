#pragma once
// The deep CMEs' loss through their last layer (thesis eq. 6.2, 6.3): for a minibatch of
// features ψ_b (rows of `psi`) and successors s′_b,
//   ℓ = (1/B) Σ_b ½ ‖Σⱼ α_bj φ(cⱼ) − φ(s′_b)‖² = (1/B) Σ_b ½ (α_bᵀ L_CC α_b − 2 α_bᵀ L_Cs′_b + 1),
//   α_b = TopNMax(W ψ_b + bias, N),
// with its gradient in W (bias the last column) and in ψ, which backpropagates into the network.
// Only rows of W that some sample's TopNMax kept receive gradient (fig. 6.3's sparse backward).
#include <vector>

#include "backends/kernel.h"

namespace cmerl {

struct RkhsLossGradient {
  double loss = 0.0;
  std::vector<int> active;  // rows of W that any sample activated, ascending
  RowMatrix W;              // dℓ/dW on those rows: |active| × (dim ψ + 1)
  RowMatrix psi;            // dℓ/dψ: B × dim ψ
};

// `W` is |C| × (dim ψ + 1); `L_CC` the state Gram over C (L(c, c) = 1); `L_cs` B × |C| with
// rows L(s′_b, ·) over C; `kept` the N of TopNMax (≥ |C| for the softmax).
RkhsLossGradient ComputeRkhsLoss(const RowMatrix& psi, const RowMatrix& W,
                                 const Eigen::MatrixXd& L_CC, const RowMatrix& L_cs, int kept);

}  // namespace cmerl
