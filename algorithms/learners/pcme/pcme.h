#pragma once
// The parametric CME (PCME; thesis ch. 4, Alg 11–17) as a learner. It plans on features, not on
// a finite pseudo-MDP:
//   ψ(s, a)  Gaussian kernels at |B| ≤ d_max state-actions, kept by matching pursuit (Alg 16:
//            the dictionary B_prev ∪ Z_new, σ_SA cross-validated at full updates; targets the
//            rewards at the first fit, then φ(s′), or φ(s′) − φ(s) for the delta model);
//   φ(s)     fixed: Gaussians L(c, ·) on a grid over the state box (σ_S, §4.2.1); or learnt by
//            matching pursuit (Alg 17, m_max centres from C_prev ∪ S′_new) on the one-step
//            backup r(s, π(s)) + γ_fit (W ψ(s, π(s)))ᵀ w, only at full updates (§4.4.3);
//   model    E[φ(s′) | s, a] ≈ Wᵀψ(s, a), or φ(s) + Wᵀψ(s, a) (the delta model), W by
//            vector-valued ridge regression with λ by 5-fold CV (Alg 15, 25);
//   planning J_imp improvements (Alg 11 lines 13–21): fit w by LSTD or BRM (value_fitting.h,
//            λ by Alg 12's CV), take the conservative step w_π ← w_π + ω(w − w_π), and act
//            greedily on q(s, a) = r(s, a) + γ E[φ(s′) | s, a]ᵀ w_π. The first step of a fit
//            whose φ is new (the first fit; with learnt φ each full update) takes ω = 1, since
//            the previous weights refer to other features. Policies are evaluated at the data's
//            states; π_{k−1} starts the planning of fit k.
// Its record: basis_size = |B| (ψ's dimension), support_size = φ's dimension.
#include <memory>
#include <string>

#include "algorithms/common/cross_validation.h"
#include "algorithms/common/kernel_config.h"
#include "algorithms/common/relearn_schedule.h"
#include "algorithms/learners/learner_factory.h"
#include "algorithms/learners/pcme/value_fitting.h"
#include "backends/base/param_spec.h"

namespace cmerl {

struct PcmeOptions {
  KernelConfig kernel;               // M_SA for ψ; M_S and σ_S for φ
  bool learn_state_features = false; // φ by matching pursuit (Alg 17) instead of the grid
  int grid_points = 15;              // per state dimension (15 × 15, §4.2.1)
  Eigen::VectorXd grid_lower, grid_upper;  // the grid's box (empty: the MDP's box)
  int max_basis = 200;               // d_max (Table 4.1)
  int max_state_features = 225;      // m_max (Table 4.1)
  int eval_samples = 1000;           // |D_eval| of the pursuits
  bool delta_model = false;          // model φ(s′) − φ(s) (Deisenroth & Rasmussen 2011)
  ValueFit value_fit = ValueFit::kLstd;
  double fit_gamma = 0.96;           // γ_fit ∈ {0.96, 0.98, 0.99}
  double conservative = 0.1;         // ω ∈ {0.1, 0.4, 1}
  int improvements = 10;             // J_imp
  CrossValidationOptions cv;         // σ grid of the pursuits; λ grid of W
  Eigen::VectorXd value_lambdas;     // Alg 12's λ grid
  RelearnSchedule full_updates;      // fits that cross-validate σ (and relearn a learnt φ)
  bool IsValid(int state_dim, int action_dim, std::string* error) const;
};

class PcmeLearner final : public Learner {
 public:
  PcmeLearner(const Mdp& mdp, std::string name, const PcmeOptions& options, double gamma);
  std::string Name() const override { return name_; }
  bool Update(const Dataset& data, Rng& rng, LearnerRecord* record, std::string* error) override;
  const Policy& GreedyPolicy() const override { return policy_; }

  // q(s, a) for every row of `states` (rows) and action (columns) under the current fit.
  Eigen::MatrixXd ActionValues(const RowMatrix& states) const override;
  // φ at the rows of `states` (rows × m), and the model's E[φ(s′) | s, a] (rows × m).
  Eigen::MatrixXd StateFeatures(const RowMatrix& states) const;
  Eigen::MatrixXd ExpectedNextFeatures(const RowMatrix& states, const std::vector<int>& a) const;
  const Eigen::VectorXd& value_weights() const { return value_; }
  const RowMatrix& basis() const { return psi_centres_; }
  const RowMatrix& state_feature_centres() const { return phi_centres_; }
  double basis_bandwidth() const { return psi_bandwidth_; }

 private:
  struct Greedy final : Policy {
    explicit Greedy(const PcmeLearner& l) : learner(l) {}
    int Act(const State& s) const override { return ActMany(s.transpose())[0]; }
    std::vector<int> ActMany(const RowMatrix& states) const override;
    const PcmeLearner& learner;
  };
  std::vector<int> GreedyActions(const RowMatrix& states) const;
  bool LearnPsi(const Dataset& data, const std::vector<int>& eval, bool full, Rng& rng,
                Eigen::MatrixXd* weights, std::string* error);
  bool LearnPhi(const Dataset& data, const std::vector<int>& eval,
                const std::vector<int>& actions, const Eigen::MatrixXd& psi_weights, Rng& rng,
                std::string* error);
  bool FitModel(const Dataset& data, Rng& rng, FitSummary* summary, std::string* error);
  Eigen::MatrixXd Psi(const RowMatrix& state_actions) const;

  const Mdp& mdp_;
  std::string name_;
  PcmeOptions options_;
  double gamma_;               // the MDP's: q's discount (Alg 11 line 18)
  RowMatrix psi_centres_;      // B (state-action points)
  double psi_bandwidth_ = 0.0;
  RowMatrix psi_state_centres_;        // B's state coordinates
  Eigen::MatrixXd psi_action_kernel_;  // k_A(a, b_j^a), |A| × |B|
  double psi_ridge_ = 0.0;     // ψ's backfit λ (eq. 4.8), cross-validated with σ at full updates
  RowMatrix phi_centres_;      // φ's centres (states)
  double phi_bandwidth_ = 0.0;
  Eigen::MatrixXd model_;      // W as d × m: E[φ(s′)] = Ψ model_ (+ Φ for the delta model)
  Eigen::VectorXd value_;      // w_π over φ (empty before the first fit or after φ changed)
  int fits_ = 0, n_seen_ = 0;
  int n_phi_seen_ = 0;         // transitions whose successors a learnt φ's dictionary has had
  Greedy policy_;
};

ParamSpecs PcmeParamSpecs();
std::unique_ptr<Learner> MakePcmeLearner(const LearnerInputs& in, std::string* error);

}  // namespace cmerl
