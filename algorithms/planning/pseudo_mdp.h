#pragma once
// The pseudo-MDP a transition model induces (Yao et al. 2014; thesis §2.6, Alg 8 lines 6–17):
// its states are the model's support S', its transitions per action the weights α(s'ⱼ, a), its
// reward the known r(s'ⱼ, a). Policy iteration solves it exactly (finite_mdp.h), and the greedy
// policy extends to any continuous state s through the model: π(s) = argmax_a r(s, a) + γ α(s, a)ᵀ v.
#include <memory>

#include "algorithms/models/transition_model.h"
#include "algorithms/planning/finite_mdp.h"
#include "data/rollout.h"

namespace cmerl {

// R(j, a) = r(s'ⱼ, a), P_a(j, ·) = α(s'ⱼ, a). `raw` (optional) receives the rows' norms before
// the model's contraction step.
FiniteMdp BuildPseudoMdp(const Mdp& mdp, const TransitionModel& model, double gamma,
                         RowNorms* raw = nullptr);

// The greedy policy at continuous states. It reads the model, so it is valid until the model is
// refitted (Alg 8 uses π_k to collect data before fitting the next model).
class PseudoMdpGreedyPolicy final : public Policy {
 public:
  PseudoMdpGreedyPolicy(const Mdp& mdp, const TransitionModel& model, Eigen::VectorXd values,
                        double gamma)
      : mdp_(mdp), model_(model), values_(std::move(values)), gamma_(gamma) {}
  int Act(const State& s) const override;
  std::vector<int> ActMany(const RowMatrix& states) const override;
  // Q̂(q_i, a) = r(q_i, a) + γ α(q_i, a)ᵀv: row i, column a (what ActMany maximises).
  Eigen::MatrixXd ActionValues(const RowMatrix& states) const;
  const Eigen::VectorXd& values() const { return values_; }
  double gamma() const { return gamma_; }
  const TransitionModel& model() const { return model_; }

 private:
  const Mdp& mdp_;
  const TransitionModel& model_;
  Eigen::VectorXd values_;
  double gamma_;
};

struct PlanSummary {
  int improvements = 0;        // policy evaluations performed (≤ J_imp)
  bool stable = false;         // the policy stopped changing before J_imp
  int total_sweeps = 0;        // applications of T^π over all evaluations
  double max_residual = 0.0;   // worst ‖T^π v − v‖∞ at the end of an evaluation
  double value_mean = 0.0;     // mean of the final v over the support: the solution's scale,
                               // about r̄/(1 − γ·mass), whatever solver found it
  long long nonzeros = 0;      // stored weights over all actions
  WeightStats weights;         // mass and L1 norm of the support rows, all actions pooled
  WeightStats raw_weights;     // the same before the model's contraction step
  double build_seconds = 0.0;  // computing α over the support
  double solve_seconds = 0.0;  // policy iteration: its evaluations and improvements
  double evaluation_seconds = 0.0, improvement_seconds = 0.0;
};

struct PlanResult {
  std::unique_ptr<PseudoMdpGreedyPolicy> policy;  // null when no plan could be made:
  std::string error;                              // then why, in one line
  PlanSummary summary;
};

PlanResult PlanPseudoMdp(const Mdp& mdp, const TransitionModel& model, double gamma,
                         const PolicyIterationOptions& options);

}  // namespace cmerl
