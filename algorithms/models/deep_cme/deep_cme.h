#pragma once
// The deep compressed CMEs of thesis ch. 6 (Alg 22, 23) as transition models: weights over a
// compression set C of successor states from a neural network,
//   α(s, a) = σ(W ψ_θ(s, a) + b),   ψ_θ a ReLU MLP (backends/neural_network.h), W: |C| × dim ψ,
// with σ a softmax (DCCME-Softmax) or TopNMax (top_n_max.h), so α is a distribution: the
// pseudo-MDP contraction holds by construction, not post hoc. Each fit trains θ, W and b by Adam
// on M minibatches of the RKHS loss (eq. 6.2)
//   ½ ‖Σⱼ αⱼ φ(cⱼ) − φ(s′)‖² = ½ (αᵀ L_CC α − 2 αᵀ L_Cs′ + L(s′, s′)),
// averaged over the minibatch; W's rows are C's members, so W grows and shrinks with C.
// How C is kept:
//   dccme, dccme_topn  the δ-lossy rule of chapter 5 (Alg 26, compression_set.h); new rows of
//                      W start N(0, w_init_std²), biases 0;
//   accme              every new successor joins C (Alg 22 line 7), and Alg 23's four phases
//                      prune it: minibatches (0, M/3] initial, (M/3, 2M/3] shrinkage, in which
//                      each minibatch shrinks every row TopNMax did not activate by the modified
//                      truncated group shrinkage (eq. 6.6), w ← [1 − η λ₂₁ / ‖w‖₂]₊ w with
//                      η = 1 (§6.2), then at 2M/3 the pruning of rows zero for the last
//                      `prune_window` minibatches with their members of C, then consolidation.
//                      Active rows' updates carry the L2 penalty λ₂ (Table 6.2).
//   accme_r            ACCME that also learns the reward, r̂(s, a) = βᵀψ_θ(s, a) + β₀ (eq. 6.7;
//                      the bias β₀ is this project's), by Adam on ½(r̂ − r)² per minibatch, whose
//                      gradient also flows into θ; planning and acting use r̂ (Alg 22 line 10).
// Inputs to the network are the state and the action's value, each mapped to [−1, 1] by the
// MDP's state box and the range of its action values (the thesis does not say; a network needs
// inputs of one scale).
#include <memory>

#include "algorithms/common/box_scaling.h"
#include "algorithms/common/kernel_config.h"
#include "algorithms/models/ccme/compression_set.h"
#include "algorithms/models/model_factory.h"
#include "algorithms/models/transition_model.h"
#include "backends/lasso.h"
#include "backends/neural_network.h"

namespace cmerl {

enum class DeepCmeVariant { kSoftmax, kTopNMax, kActive, kActiveReward };

struct DeepCmeOptions {
  DeepCmeVariant variant = DeepCmeVariant::kSoftmax;
  KernelConfig kernel;            // (M_S, σ_S): the state kernel L of the loss and of C
  NeuralNetworkOptions network;   // ψ_θ; `inputs` is set from the MDP
  double w_init_std = 0.01;       // new rows of W: N(0, 1e-4) (Table 6.1)
  int minibatches = 3000;         // M per fit (Table 6.1)
  int minibatch_size = 20;        // |D̃| (Table 6.1)
  int top_n = 40;                 // N of TopNMax (mountain car, §6.2)
  double delta = 0.1;             // δ_lossy (Table 5.1), dccme and dccme_topn
  double l2 = 1e-4;               // λ₂ on active rows of W, accme (Table 6.2)
  double group_shrinkage = 0.1;   // λ₂₁ of eq. 6.6, accme (Table 6.2)
  int prune_window = 330;         // minibatches a row must stay zero to be pruned (Alg 23)
  LassoOptions lasso;             // the δ-lossy rule's lasso
  bool IsValid(std::string* error) const;
};

// What one fit's training did, for tests and figure 6.10.
struct DeepCmeTraining {
  double first_loss = 0.0, last_loss = 0.0;  // mean RKHS loss over the first and last tenth of M
  double reward_loss = 0.0;                  // accme_r: mean ½(r̂ − r)² over the last tenth
  int added = 0, pruned = 0;                 // members of C joined and removed
  Eigen::VectorXd norms_after_initial;       // ‖w_j‖₂ per row at M/3 and at 2M/3 (accme)
  Eigen::VectorXd norms_after_shrinkage;
};

class DeepCmeModel final : public TransitionModel {
 public:
  DeepCmeModel(const Mdp& mdp, std::string name, const DeepCmeOptions& options);
  std::string Name() const override { return name_; }
  bool Fit(const Dataset& data, Rng& rng, FitSummary* summary, std::string* error) override;
  const RowMatrix& Support() const override { return support_; }
  std::string Backend() const override { return "libtorch"; }
  Eigen::VectorXd Rewards(const Mdp& mdp, const RowMatrix& states, int a) const override;
  // Every action's weights from one pass of ψ_θ per chunk of actions, rather than one per
  // action: acting on the holding pattern (169 actions) asked the network 169 times per step.
  std::vector<WeightMatrix> WeightsAllActions(const RowMatrix& states, int num_actions,
                                              RowNorms* raw) const override;
  Eigen::MatrixXd RewardsAllActions(const Mdp& mdp, const RowMatrix& states,
                                    int num_actions) const override;

  // Logits W ψ_θ(s, a) + b for each row of `states` (rows × |C|).
  RowMatrix Logits(const RowMatrix& states, int a) const;
  const DeepCmeTraining& training() const { return training_; }
  const RowMatrix& last_layer() const { return W_; }  // |C| × (dim ψ + 1), bias last

 private:
  WeightMatrix ComputeWeights(const RowMatrix& states, int a, RowNorms* raw) const override;
  RowMatrix Inputs(const RowMatrix& state_actions) const;  // scaled to [−1, 1]
  RowMatrix LogitsOfInputs(const RowMatrix& inputs) const;  // W ψ_θ + b of scaled inputs
  // The state-action rows of `states` for actions first … last − 1, action-major.
  RowMatrix ActionBlock(const RowMatrix& states, int first, int last) const;
  int ActionsPerChunk(Eigen::Index rows) const;  // actions per pass of ψ_θ (about 4096 rows)
  WeightMatrix WeightsFromLogits(const RowMatrix& logits) const;  // σ of each row
  void GrowSupport(const RowMatrix& added, Rng& rng);
  void Train(const Dataset& data, Rng& rng);
  void Prune(const std::vector<int>& keep);
  int KeptLogits() const;
  bool Pruned() const;        // accme, accme_r
  bool LearnsReward() const { return options_.variant == DeepCmeVariant::kActiveReward; }

  const Mdp& mdp_;
  std::string name_;
  DeepCmeOptions options_;
  BoxScaling inputs_;                           // state and action value to [−1, 1]
  CompressionSet compression_;                  // dccme, dccme_topn
  RowMatrix support_;                           // C
  Eigen::MatrixXd L_CC_;
  std::unique_ptr<NeuralNetwork> network_;
  RowMatrix W_;
  std::unique_ptr<RowSparseAdam> adam_;
  RowMatrix beta_;                            // accme_r: 1 × (dim ψ + 1), bias last
  std::unique_ptr<RowSparseAdam> beta_adam_;
  std::vector<int> last_nonzero_;  // per row of W: the last minibatch its weights were non-zero
  int n_seen_ = 0;
  DeepCmeTraining training_;
};

ParamSpecs DeepCmeParamSpecs();
std::unique_ptr<TransitionModel> MakeDeepCme(DeepCmeVariant variant, const ModelInputs& in,
                                             std::string* error);
template <DeepCmeVariant kVariant>
std::unique_ptr<TransitionModel> MakeDeepCmeModel(const ModelInputs& in, std::string* error) {
  return MakeDeepCme(kVariant, in, error);
}

}  // namespace cmerl
