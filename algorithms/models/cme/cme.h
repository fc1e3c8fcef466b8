#pragma once
// The conditional mean embedding as a transition model (Grünewälder et al. 2012; thesis §2.6.1,
// §3.1.2, eq. 2.49–2.58) and its chapter-3 variants.
//
//   α(s, a) = (K + κI)⁻¹ k(s, a),   κ = nλ,
// K the Gram matrix of the n training state-actions under the scaled Gaussian (M_SA, σ_SA),
// k(s, a) the kernel column of the query; the support is the successors S'. A contraction step
// then enforces ‖α‖₁ ≤ 1 (Lemma 3):
//   normalise      α / ‖α‖₁ (eq. 2.58; the plain CME and CME-Schur),
//   l1_projection  Euclidean projection onto the unit L1 ball when outside, normalisation when
//                  inside (§3.1.2; CME-Schur-L1ProjSparse): sparse, stored CSR,
//   clip           max(α, 0) / Σ max(α, 0): keeps the mass at 1 so the pseudo-MDP's effective
//                  discount stays γ. Not in the thesis: an addition, named as such.
//
// Cross-validation (§3.1.3): 5 folds × 10 σ_SA × 20 λ, scored by the held-out RKHS loss
//   ‖φ(s'ᵢ) − Σⱼ αⱼ φ(s'ⱼ)‖² = 1 − 2αᵀ L_{S's'ᵢ} + αᵀ L_{S'S'} α  (state kernel L: M_S, σ_S)
// of the raw α. One symmetric eigendecomposition K_tr = U Λ Uᵀ per (fold, σ) serves all λ:
// with B = UᵀK_{tr,te}, C = UᵀL_{tr,te}, M = UᵀL_tr U and dₚ = 1/(Λₚ + n_tr λ),
//   Σᵢ loss = n_te − 2 Σₚ dₚ (B∘C 1)ₚ + dᵀ (M ∘ BBᵀ) d,   O(n_tr²) per λ.
//
// CME-Schur (§3.1.2) relearns with CV only at the iterations in `relearn_at` (the thesis: 1, 2,
// 5) and otherwise extends the previous system by the new rows, keeping σ_SA and κ from the last
// relearn (the block formula needs the same ridge on the old and new blocks, so κ stays fixed
// between relearns rather than following n). The extension is the thesis's Schur-grown inverse
// (backend `schur`) or an appended Cholesky factor (`eigen`, `lapack`). The approximate backends
// (`cholmod`: tapered kernel; `incomplete_cholesky`: low rank) change the model the CV chose
// σ_SA and λ for: the CV itself is always the exact Gaussian one.
#include <memory>

#include "algorithms/common/cross_validation.h"
#include "algorithms/common/kernel_config.h"
#include "algorithms/common/relearn_schedule.h"
#include "algorithms/models/cme/action_factored_weights.h"
#include "algorithms/models/cme/growing_weights.h"
#include "algorithms/models/model_factory.h"
#include "algorithms/models/transition_model.h"
#include "backends/base/params.h"
#include "backends/kernel_system.h"
#include "data/mdps/mdp.h"

namespace cmerl {

enum class Contraction { kNormalise, kL1Projection, kClip };

struct CmeOptions {
  KernelConfig kernel;       // M_SA, and (M_S, σ_S) for the CV loss
  double bandwidth = 0.0;    // σ_SA; > 0 together with regulariser > 0 fixes both (no CV)
  double regulariser = 0.0;  // λ
  CrossValidationOptions cv;
  Contraction contraction = Contraction::kNormalise;
  bool incremental = false;  // CME-Schur
  RelearnSchedule relearn;   // incremental: the fits that relearn with CV
  // incremental, exact backends: between relearns update the support's weights by the block
  // inverse (growing_weights.h) instead of solving them again.
  bool incremental_weights = true;
  // schur backend: WeightsAllActions off the cache through action_factored_weights.h (other
  // backends keep no A⁻¹ and solve each action's columns). Same α up to rounding; with the
  // greedy policy's tie rule (greedy_action.h) the same runs (docs/performance.md).
  bool action_factored_weights = true;
  KernelSystemOptions system;  // backend by name and its options (`cmerl list backends`)
  // Memory budget of one solve's right-hand sides in WeightsAllActions: 2^28 doubles (2 GiB;
  // the solve's peak is a small multiple: the solution and its copy exist beside them)
  // lets the quadrocopter's 81 or 169 actions run at n = 7000; every quick-profile size of
  // the 2-D tasks is a single chunk.
  long long max_rhs_doubles = 1LL << 28;
  // The support weights GrowingWeights may hold (2^28 doubles: 2 GiB, 1.25× that with its
  // capacity): cart-pole's 3 actions to n ≈ 8000, the quadrocopter's 81 to n ≈ 1800.
  long long max_cached_doubles = 1LL << 28;
  bool IsValid(int state_dim, int action_dim, std::string* error) const;
};

// The CV writes the next-state Gram as L ≈ W Wᵀ (pivoted Cholesky) with every entry of
// L − W Wᵀ at most this: 45 ulps of its unit diagonal (cme.cc, docs/performance.md).
inline constexpr double kCvNextStateGramTolerance = 1e-14;

// The held-out losses of a CV grid: losses(g, l) for bandwidth g and λ index l, averaged over
// all points. Exposed for tests against a naive per-(fold, σ, λ) solve.
struct CmeCvGrid {
  Eigen::VectorXd bandwidths, lambdas;
  Eigen::MatrixXd losses;
};

// Query states per chunk of the action-factored weights (WeightsAllActions).
inline constexpr Eigen::Index kFactoredChunkStates = 64;

class CmeModel final : public TransitionModel {
 public:
  CmeModel(const Mdp& mdp, std::string name, const CmeOptions& options);
  std::string Name() const override { return name_; }
  bool Fit(const Dataset& data, Rng& rng, FitSummary* summary, std::string* error) override;
  // Fits, and with the block update also refreshes the support weights as the planner did
  // after that fit: the next fit's weights are computed from them, so a resumed run's bits
  // depend on it.
  bool Replay(const Dataset& data, Rng& rng, const FitSummary& recorded,
              std::string* error) override;
  // The kernel system and the cached support weights (n × n per action), once.
  void Reserve(int samples) override;
  const RowMatrix& Support() const override { return support_; }
  std::vector<WeightMatrix> WeightsAllActions(const RowMatrix& states, int num_actions,
                                              RowNorms* raw) const override;
  std::string Backend() const override { return ToString(options_.system.type); }

  double bandwidth() const { return bandwidth_; }
  double ridge() const { return ridge_; }
  // Columns of the last support weights updated by the block inverse rather than solved.
  Eigen::Index updated_weight_columns() const { return growing_.updated_columns(); }
  // Raw α (before contraction) of each row of `states` for action a, as columns (n × q).
  Eigen::MatrixXd RawWeights(const RowMatrix& states, int a) const;

  bool CrossValidate(const Dataset& data, const std::vector<int>& fold_of, CmeCvGrid* grid,
                     std::string* error) const;

 private:
  WeightMatrix ComputeWeights(const RowMatrix& states, int a, RowNorms* raw) const override;
  // GrowingWeights::Refresh for the support's state-actions under every action.
  bool RefreshSupportWeights(int num_actions) const;
  // Whether solving the support's weights afresh by factored_ beats the block update after an
  // append of m rows to n.
  bool FreshSupportWeightsAreCheaper(Eigen::Index n, Eigen::Index m) const;
  // Contracts raw α (one column per query) and stores it dense or CSR; the dense contractions
  // work in place.
  WeightMatrix Contract(Eigen::Ref<Eigen::MatrixXd> alpha, RowNorms* raw) const;
  // The L1 projection's CSR rows, read off α without changing it (§3.1.2).
  WeightMatrix ProjectedWeights(const Eigen::Ref<const Eigen::MatrixXd>& alpha,
                                RowNorms* raw) const;

  const Mdp& mdp_;
  std::string name_;
  CmeOptions options_;
  std::unique_ptr<KernelSystem> system_;
  // The support's raw weights between appends; a cache behind the const WeightsAllActions.
  bool use_growing_ = false;
  bool block_update_ = false;  // use_growing_, unless this fit's fresh solve is cheaper
  mutable GrowingWeights growing_;
  // Every action's weights at once from A⁻¹ (schur): WeightsAllActions' path off the cache.
  ActionFactoredWeights factored_;
  double bandwidth_ = 0.0, lambda_ = 0.0, ridge_ = 0.0;
  int fits_ = 0;
  RowMatrix train_;    // n × (d + action dims)
  RowMatrix support_;  // n × d
};

// The model: section's parameters of the CME variants.
ParamSpecs CmeParamSpecs();
// Options for the registry's CME variants from validated kernel: and model: sections (the
// contraction, incremental flag and backend are the registry's).
bool MakeCmeOptions(const Mdp& mdp, const Params& kernel, const Params& model, CmeOptions* out,
                    std::string* error);

// The registry's factory for one CME variant: its contraction, whether it grows (CME-Schur)
// and its default kernel system; backend: names another (`cmerl list backends`).
std::unique_ptr<TransitionModel> MakeCme(bool incremental, Contraction contraction,
                                         KernelSystemType default_system, const ModelInputs& in,
                                         std::string* error);
template <bool kIncremental, Contraction kContraction, KernelSystemType kDefaultSystem>
std::unique_ptr<TransitionModel> MakeCmeModel(const ModelInputs& in, std::string* error) {
  return MakeCme(kIncremental, kContraction, kDefaultSystem, in, error);
}

}  // namespace cmerl
