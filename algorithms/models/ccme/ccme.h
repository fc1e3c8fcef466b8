#pragma once
// The compressed CME (CCME; thesis ch. 5, Alg 19–21, 26, App. C; Lever et al. 2016) as a
// transition model: weights over a compression set C of successor states (compression_set.h)
// from features over a compact state-action basis B,
//   α(s, a) = contract(W ψ_B(s, a)),   W by Lemma 6 (primal_weights.h),
// so fitting costs follow |B| and |C| rather than n², and the pseudo-MDP has |C| states.
// Each fit (Alg 19 lines 11–18):
//   1. C grows by the new successors that lie farther than δ from it (Alg 26);
//   2. B is rebuilt by approximate matching pursuit (Alg 20, §5.1.1) from the candidates
//      B_prev ∪ Z_new on an evaluation subset D_eval of the data: targets are the rows of an
//      incomplete Cholesky factor of L over D_eval's successors (rank ≤ m_chol; "a subset of
//      states" as §5.1.1 allows, rather than all of S′), or at the first fit the rewards (Alg 20's
//      proxy while W = 0). Full updates (`relearn_at`) choose σ_SA among log-spaced bandwidths
//      by matching-pursuit CV (Alg 9); other fits keep the previous σ_SA;
//   3. W by Lemma 6 with λ cross-validated by the held-out RKHS loss (Alg 21) every fit.
// Contraction, as figures 5.1–5.4 compare:
//   lasso_sparse   eq. C.5: β = argmin_{‖β‖₁≤1} ‖Pᵀα − Pᵀβ‖ with P the incomplete Cholesky
//                  features of C (L_CC ≈ PPᵀ, rank ≤ m_chol), i.e. the projection onto the L1
//                  ball in the RKHS metric instead of the Euclidean one; α with ‖α‖₁ ≤ 1 is its
//                  own solution. Then normalised, β/‖β‖₁ (§5.1.1 "normalised after each
//                  constraint");
//   l1_projection  the chapter-3 Euclidean projection onto the L1 ball, normalised inside it;
//   clip           max(α, 0)/Σ max(α, 0), mass 1 (not in the thesis: chapter 3's diagnostic
//                  addition, for separating the mass a contraction loses from the model).
// The lasso (both the compression set's and LassoSparse's) is the backend: chosen by name.
#include <memory>

#include "algorithms/common/cross_validation.h"
#include "algorithms/common/kernel_config.h"
#include "algorithms/common/relearn_schedule.h"
#include "algorithms/models/ccme/compression_set.h"
#include "algorithms/models/model_factory.h"
#include "algorithms/models/transition_model.h"
#include "backends/lasso.h"

namespace cmerl {

enum class CcmeContraction { kLassoSparse, kL1Projection, kClip };

struct CcmeOptions {
  KernelConfig kernel;          // M_SA for ψ; (M_S, σ_S) the state kernel L of C
  double delta = 0.1;           // δ_lossy (Table 5.1)
  int max_basis = 200;          // |B| ≤ d_max (Table 5.1)
  int cholesky_rank = 200;      // m_chol
  int eval_samples = 1000;      // |D_eval| for matching pursuit (the thesis gives no size)
  CrossValidationOptions cv;    // folds; σ_SA grid for B; λ grid for W
  RelearnSchedule full_updates; // fits that cross-validate σ_SA
  CcmeContraction contraction = CcmeContraction::kLassoSparse;
  LassoOptions lasso;
  bool IsValid(int state_dim, int action_dim, std::string* error) const;
};

class CcmeModel final : public TransitionModel {
 public:
  CcmeModel(const Mdp& mdp, std::string name, const CcmeOptions& options);
  std::string Name() const override { return name_; }
  bool Fit(const Dataset& data, Rng& rng, FitSummary* summary, std::string* error) override;
  const RowMatrix& Support() const override { return compression_.states(); }
  int BasisSize() const override { return static_cast<int>(basis_.rows()); }
  std::string Backend() const override { return ToString(options_.lasso.type); }

  // Raw α = W ψ_B (before contraction) of each row of `states` for action a, as columns.
  Eigen::MatrixXd RawWeights(const RowMatrix& states, int a) const;
  const Eigen::MatrixXd& weights() const { return W_; }
  const RowMatrix& basis() const { return basis_; }
  double bandwidth() const { return bandwidth_; }
  double lambda() const { return lambda_; }

 private:
  WeightMatrix ComputeWeights(const RowMatrix& states, int a, RowNorms* raw) const override;
  bool LearnBasis(const Dataset& data, const RowMatrix& X, int n_old, bool full, Rng& rng,
                  std::string* error);
  bool SetUpContraction(std::string* error);

  const Mdp& mdp_;
  std::string name_;
  CcmeOptions options_;
  CompressionSet compression_;
  RowMatrix basis_;      // B's centres (d × state-action dims)
  Eigen::MatrixXd W_;    // m × d
  double bandwidth_ = 0.0, lambda_ = 0.0;
  int fits_ = 0, n_seen_ = 0;
  std::unique_ptr<ConstrainedLasso> contraction_lasso_;  // on Pᵀ (lasso_sparse)
  Eigen::MatrixXd contraction_design_;                   // Pᵀ: m_chol × m
};

ParamSpecs CcmeParamSpecs();
std::unique_ptr<TransitionModel> MakeCcme(CcmeContraction contraction, const ModelInputs& in,
                                          std::string* error);
template <CcmeContraction kContraction>
std::unique_ptr<TransitionModel> MakeCcmeModel(const ModelInputs& in, std::string* error) {
  return MakeCcme(kContraction, in, error);
}

}  // namespace cmerl
