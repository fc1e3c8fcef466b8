#pragma once
// Kernel smoothing (KS, Nadaraya–Watson; thesis §2.6.2, eq. 2.59) and KBRL (Ormoneit & Sen 2002).
//
// KS:   αⱼ(s, a) = K((s, a), (sⱼ, aⱼ)) / Σₗ K((s, a), (sₗ, aₗ)) over all n training pairs,
//       K the scaled Gaussian on [s, a] with M_SA and bandwidth σ_SA; support S' = {s'ⱼ}.
// KBRL: the action kernel becomes a delta (σ_a → 0): the sum runs over the pairs with aⱼ = a,
//       the state kernel being the state block of M_SA with the same σ_SA.
// Either way α(s, a) is a probability distribution (mass 1, ‖α‖₁ = 1), so no contraction step.
// The weights are computed relative to the nearest training point (a log-sum-exp shift), so a
// state far from all data still gets a distribution instead of 0/0; kernel values below 1e-16
// of a row's largest are dropped and the weights stored sparse (CSR). A KBRL action with no
// training pair gets an all-zero row (the planner then sees only the immediate reward).
//
// σ_SA is chosen by the thesis's 5-fold cross-validation (§3.1.3) over a log-spaced grid,
// scoring the embedding's RKHS loss on held-out successors under the state kernel L (M_S, σ_S):
//   ‖φ(s'ᵢ) − Σⱼ αⱼ(sᵢ, aᵢ) φ(s'ⱼ)‖² = L(s'ᵢ, s'ᵢ) − 2 αᵀ L_{S's'ᵢ} + αᵀ L_{S'S'} α.
#include "algorithms/common/cross_validation.h"
#include "algorithms/common/kernel_config.h"
#include "algorithms/models/model_factory.h"
#include "algorithms/models/transition_model.h"
#include "backends/base/params.h"
#include "data/mdps/mdp.h"

namespace cmerl {

struct KernelSmoothingOptions {
  bool delta_action_kernel = false;  // true: KBRL
  KernelConfig kernel;               // M_SA, and (M_S, σ_S) for the CV loss
  double bandwidth = 0.0;            // σ_SA; > 0 fixes it and skips cross-validation
  CrossValidationOptions cv;         // its λ grid unused
  bool IsValid(int state_dim, int action_dim, std::string* error) const;
};

class KernelSmoothingModel final : public TransitionModel {
 public:
  KernelSmoothingModel(const Mdp& mdp, const KernelSmoothingOptions& options);
  std::string Name() const override { return options_.delta_action_kernel ? "kbrl" : "ks"; }
  bool Fit(const Dataset& data, Rng& rng, FitSummary* summary, std::string* error) override;
  const RowMatrix& Support() const override { return support_; }
  double bandwidth() const { return bandwidth_; }
  // Every action's weights from one state-block distance matrix (the same bits as asking per
  // action): the planner's n × n × |A| kernel entries, 81 actions on the quadrocopter.
  std::vector<WeightMatrix> WeightsAllActions(const RowMatrix& states, int num_actions,
                                              RowNorms* raw) const override;
  // The mean held-out RKHS loss of each bandwidth over the folds given by fold_of (exposed for
  // tests against a brute-force loop).
  Eigen::VectorXd CrossValidationLosses(const Dataset& data, const Eigen::VectorXd& bandwidths,
                                        const std::vector<int>& fold_of) const;

 private:
  WeightMatrix ComputeWeights(const RowMatrix& states, int a, RowNorms* raw) const override;
  // Kernel-metric squared distances between query and training state-actions; for KBRL only the
  // state block counts and pairs with different actions are at distance +inf.
  void Distances(const RowMatrix& queries, const std::vector<int>& query_actions,
                 const RowMatrix& train, const std::vector<int>& train_actions,
                 RowMatrix* D) const;
  // Turns squared distances into Nadaraya–Watson weights, row by row, in place.
  static void NormaliseRows(double sigma, RowMatrix* D);
  static constexpr double kRelativeCutoff = 1e-16;

  const Mdp& mdp_;
  KernelSmoothingOptions options_;
  double bandwidth_ = 0.0;
  RowMatrix train_;    // n × (d + action dims): the training state-actions
  RowMatrix support_;  // n × d: the successors
  std::vector<int> actions_;
};

// The model: section's parameters of KS and KBRL.
ParamSpecs KernelSmoothingParamSpecs();
// Builds KS (delta = false) or KBRL options from validated kernel: and model: sections.
bool MakeKernelSmoothingOptions(const Mdp& mdp, bool delta, const Params& kernel,
                                const Params& model, KernelSmoothingOptions* out,
                                std::string* error);

// The registry's factory: KS (delta = false) or KBRL; they solve no system, so any backend: is
// an error.
template <bool kDelta>
std::unique_ptr<TransitionModel> MakeKernelSmoothingModel(const ModelInputs& in,
                                                          std::string* error) {
  if (!in.backend.empty() || !in.backend_options.values().empty()) {
    *error = in.name + " solves no linear system: remove 'backend: " + in.backend + "'";
    return nullptr;
  }
  KernelSmoothingOptions o;
  if (!MakeKernelSmoothingOptions(in.mdp, kDelta, in.kernel, in.model, &o, error)) return nullptr;
  return std::make_unique<KernelSmoothingModel>(in.mdp, o);
}

}  // namespace cmerl
