#pragma once
// FLAM-ADMM: the factored linear action model of Yao et al. (2014, Part IV B), as the thesis
// ran it (§2.6.2, §3.1.3). Features are kernels at the n training state-actions,
// ψ(s, a) = [K((s, a), x₁), …, K((s, a), xₙ)], and α(s, a) = F ψ(s, a) over the support S'.
//   minimise_F  ½‖F Ψᵀ − I‖²_F   subject to  ‖F ψ(s'ᵢ, a)‖₁ ≤ 1  for every support state and
//                                            action (the rows the planner uses),
// by scaled ADMM on the split Z = F Φ_c (Φ_c: d × n|A| constraint features), each iteration
//   (i)   Z ← column-wise projection of F Φ_c + U onto the unit L1 ball (Duchi et al. 2008),
//   (ii)  F ← argmin ½‖FΨᵀ − I‖² + μ/2 ‖FΦ_c − Z + U‖² + ridge/2 ‖F‖²  (a ridge least squares:
//         `eigen` factors its normal equations once per fit and iterates on F Φ_c alone, 12n²k
//         flop per iteration with 3 actions, k ≤ n the F step's numerical rank (flam_admm.cc);
//         `ceres` solves it row by row, the cross-check),
//   (iii) U ← U + F Φ_c − Z,
// until the primal residual ‖FΦ_c − Z‖_F / √(n·n|A|) ≤ tolerance or max_iterations.
// The thesis's modifications: μ = 0.5 and a ridge of 1e-6 in the F step; σ_SA is not
// cross-validated by FLAM's own loss but taken from the CME's cross-validation (run at the
// iterations in `relearn_at`, as CME-Schur). Queries off the constraint set (continuous states
// during rollouts) can exceed the ball slightly; they are projected onto it, never rescaled.
#include <memory>

#include "algorithms/models/cme/cme.h"
#include "backends/least_squares.h"

namespace cmerl {

struct FlamAdmmOptions {
  CmeOptions cme;  // kernel scalings and the CV grid the bandwidth comes from
  double mu = 0.5;
  double ridge = 1e-6;
  int max_iterations = 50;
  double tolerance = 1e-4;
  LeastSquaresType least_squares = LeastSquaresType::kEigen;
  // `eigen`'s F step keeps only the directions of μRRᵀ (flam_admm.cc) with eigenvalue above
  // this, so F Φ_c moves by at most this times ‖Z − U‖; 0 keeps all n. Not a config key.
  double f_step_rank_tolerance = 1e-14;
  bool IsValid(std::string* error) const;
};

class FlamAdmmModel final : public TransitionModel {
 public:
  FlamAdmmModel(const Mdp& mdp, const FlamAdmmOptions& options);
  std::string Name() const override { return "flam_admm"; }
  bool Fit(const Dataset& data, Rng& rng, FitSummary* summary, std::string* error) override;
  // A fit carries only σ_SA and the fit count to the next (F is solved afresh each time), so a
  // resuming run restores those from the record instead of re-running hours of ADMM.
  bool Replay(const Dataset& data, Rng& rng, const FitSummary& recorded,
              std::string* error) override;
  const RowMatrix& Support() const override { return support_; }
  std::string Backend() const override { return ToString(options_.least_squares); }

  const Eigen::MatrixXd& F() const { return F_; }
  // The largest ‖F ψ(s'ᵢ, a)‖₁ over the constraint set after the last fit.
  double MaxConstraintNorm() const { return max_constraint_norm_; }
  // The directions the last fit's `eigen` F step kept (n without compression; 0 with `ceres`).
  Eigen::Index FStepRank() const { return f_step_rank_; }

 private:
  WeightMatrix ComputeWeights(const RowMatrix& states, int a, RowNorms* raw) const override;
  Eigen::MatrixXd Features(const RowMatrix& states, int a) const;  // d × q

  const Mdp& mdp_;
  FlamAdmmOptions options_;
  std::unique_ptr<RidgeLeastSquares> solver_;
  double bandwidth_ = 0.0;
  int fits_ = 0;
  RowMatrix train_, support_;
  Eigen::MatrixXd F_;  // m × d
  double max_constraint_norm_ = 0.0;
  Eigen::Index f_step_rank_ = 0;
};

// The model: section's parameters of FLAM-ADMM (its bandwidth's CV is the CME's).
ParamSpecs FlamAdmmParamSpecs();
bool MakeFlamAdmmOptions(const Mdp& mdp, const Params& kernel, const Params& model,
                         FlamAdmmOptions* out, std::string* error);

// The registry's factory; backend: names the F step's least squares (eigen or ceres).
std::unique_ptr<TransitionModel> MakeFlamAdmmModel(const ModelInputs& in, std::string* error);

}  // namespace cmerl
