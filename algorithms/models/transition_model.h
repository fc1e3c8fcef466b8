#pragma once
// The interface every non-parametric model of chapters 3–6 implements, so one
// planner and one loop serve them all. A model, fitted on D = {(sᵢ, aᵢ, s'ᵢ)}, gives for any
// state-action (s, a) weights α(s, a) over a finite support of successor states such that
//   E[v(S') | s, a] ≈ Σⱼ αⱼ(s, a) v(support_j),   with ‖α(s, a)‖₁ ≤ 1 (Lemma 3).
#include <string>
#include <vector>

#include "algorithms/common/row_norms.h"
#include "algorithms/planning/weight_matrix.h"
#include "backends/base/random.h"
#include "data/dataset.h"
#include "data/mdps/mdp.h"

namespace cmerl {

// What a fit chose and cost; written per iteration into the run's results.
struct FitSummary {
  double bandwidth = 0.0;        // the state-action bandwidth σ_SA in use
  double ridge = 0.0;            // κ on the system's diagonal: nλ at the CME's last full
                                 // relearn (CME-Schur keeps it while it grows), the F-step
                                 // ridge for FLAM-ADMM (0 for models that solve no system)
  bool cross_validated = false;  // whether this fit ran cross-validation
  double cv_loss = 0.0;          // held-out loss at the chosen hyperparameters
  double cv_seconds = 0.0;
  int solver_iterations = 0;     // iterative fits (FLAM-ADMM): iterations run
  double solver_residual = 0.0;  // and the residual they stopped at
};

class TransitionModel {
 public:
  virtual ~TransitionModel() = default;
  virtual std::string Name() const = 0;
  // Fits on all of `data`. Returns false with a message on numerical failure.
  virtual bool Fit(const Dataset& data, Rng& rng, FitSummary* summary, std::string* error) = 0;
  // Brings the model to the state Fit(data, rng) would leave, for a run resuming mid-way
  // (Learner::Resume): `recorded` is what that fit reported when it first ran. Only the state
  // the next Fit reads must be restored, not the weights, so a model whose fits carry little
  // from one to the next (FLAM-ADMM: σ_SA and the fit count) skips the solve. The default fits.
  virtual bool Replay(const Dataset& data, Rng& rng, const FitSummary& recorded,
                      std::string* error) {
    (void)recorded;
    FitSummary summary;
    return Fit(data, rng, &summary, error);
  }
  // A capacity hint before the first Fit: the data will hold at most `samples` transitions. A
  // model whose buffers grow with the data (the CME's kernel system and cached weights)
  // allocates them once at that size; the default ignores it. Changes no result.
  virtual void Reserve(int samples) { (void)samples; }
  // The support states (m × d), in the order of the weights' columns.
  virtual const RowMatrix& Support() const = 0;
  // α(q_i, a) for every row q_i of `states`: a states.rows() × m weight matrix. When `raw` is
  // non-null, appends each row's norms before contraction (models without one append nothing).
  WeightMatrix Weights(const RowMatrix& states, int a, RowNorms* raw = nullptr) const {
    return ComputeWeights(states, a, raw);
  }
  // α(q_i, a) for every action at once (index a of the result). Models whose weights come from
  // one linear system answer all actions with one pass over it; the default asks per action.
  virtual std::vector<WeightMatrix> WeightsAllActions(const RowMatrix& states, int num_actions,
                                                      RowNorms* raw) const {
    std::vector<WeightMatrix> out;
    for (int a = 0; a < num_actions; ++a) out.push_back(Weights(states, a, raw));
    return out;
  }
  // r(s, a) for each row of `states`: the MDP's known reward (thesis §2.5: r is known), or the
  // model's own estimate for models that learn it (ACCME-R, eq. 6.7).
  virtual Eigen::VectorXd Rewards(const Mdp& mdp, const RowMatrix& states, int a) const {
    Eigen::VectorXd r(states.rows());
    for (Eigen::Index i = 0; i < states.rows(); ++i) r[i] = mdp.Reward(states.row(i).transpose(), a);
    return r;
  }
  // Rewards(mdp, states, a) for every action: column a of a states.rows() × num_actions matrix.
  virtual Eigen::MatrixXd RewardsAllActions(const Mdp& mdp, const RowMatrix& states,
                                            int num_actions) const {
    Eigen::MatrixXd r(states.rows(), num_actions);
    for (int a = 0; a < num_actions; ++a) r.col(a) = Rewards(mdp, states, a);
    return r;
  }
  // The numerical backend in use, for manifests ("none" when the model solves no system).
  virtual std::string Backend() const { return "none"; }
  // Basis functions of the weights' features (|B| for CCME; 0 for models with none).
  virtual int BasisSize() const { return 0; }

 private:
  // What Weights returns; one name per model, so no overload hides another.
  virtual WeightMatrix ComputeWeights(const RowMatrix& states, int a, RowNorms* raw) const = 0;
};

}  // namespace cmerl
