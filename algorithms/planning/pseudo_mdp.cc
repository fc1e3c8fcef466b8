#include "algorithms/planning/pseudo_mdp.h"

#include "algorithms/planning/greedy_action.h"
#include "backends/base/stopwatch.h"

namespace cmerl {

FiniteMdp BuildPseudoMdp(const Mdp& mdp, const TransitionModel& model, double gamma,
                         RowNorms* raw) {
  const RowMatrix& support = model.Support();
  FiniteMdp out;
  out.gamma = gamma;
  out.rewards.resize(support.rows(), mdp.NumActions());
  out.rewards = model.RewardsAllActions(mdp, support, mdp.NumActions());
  out.transitions = model.WeightsAllActions(support, mdp.NumActions(), raw);
  return out;
}

int PseudoMdpGreedyPolicy::Act(const State& s) const { return ActMany(s.transpose()).front(); }

Eigen::MatrixXd PseudoMdpGreedyPolicy::ActionValues(const RowMatrix& states) const {
  const std::vector<WeightMatrix> weights =
      model_.WeightsAllActions(states, mdp_.NumActions(), nullptr);
  Eigen::MatrixXd q = model_.RewardsAllActions(mdp_, states, mdp_.NumActions());
  Eigen::VectorXd dots(q.rows());
  for (int a = 0; a < mdp_.NumActions(); ++a) {
    weights[a].RowDots(0, q.rows(), values_, dots.data());
    for (Eigen::Index i = 0; i < q.rows(); ++i) q(i, a) += gamma_ * dots[i];
  }
  return q;
}

std::vector<int> PseudoMdpGreedyPolicy::ActMany(const RowMatrix& states) const {
  const Eigen::MatrixXd q = ActionValues(states);
  std::vector<int> best(q.rows());
  for (Eigen::Index i = 0; i < q.rows(); ++i) best[i] = GreedyAction(q.row(i));
  return best;
}

PlanResult PlanPseudoMdp(const Mdp& mdp, const TransitionModel& model, double gamma,
                         const PolicyIterationOptions& options) {
  PlanResult out;
  Stopwatch start;
  RowNorms raw;
  const FiniteMdp pseudo = BuildPseudoMdp(mdp, model, gamma, &raw);
  out.summary.build_seconds = start.Seconds();

  for (const auto& p : pseudo.transitions) out.summary.nonzeros += p.NonZeros();
  out.summary.weights = ComputeWeightStats(pseudo.transitions);
  // Models without a contraction step report nothing: their raw rows are the final ones.
  out.summary.raw_weights = raw.mass.empty()
                                ? out.summary.weights
                                : ComputeWeightStats(std::move(raw.mass), std::move(raw.l1));

  if (!CheckToleranceIsReachable(pseudo, options.evaluation, &out.error)) return out;
  start = Stopwatch();
  const FinitePolicy initial = GreedyPolicy(pseudo, Eigen::VectorXd::Zero(pseudo.num_states()));
  PolicyIterationResult pi = PolicyIteration(pseudo, options, initial);
  out.summary.solve_seconds = start.Seconds();
  out.summary.evaluation_seconds = pi.evaluation_seconds;
  out.summary.improvement_seconds = start.Seconds() - pi.evaluation_seconds;  // with the first
  out.summary.improvements = pi.improvements;
  out.summary.stable = pi.stable;
  out.summary.total_sweeps = pi.total_sweeps;
  out.summary.max_residual = pi.max_residual;
  out.summary.value_mean = pi.values.size() > 0 ? pi.values.mean() : 0.0;
  out.policy = std::make_unique<PseudoMdpGreedyPolicy>(mdp, model, std::move(pi.values), gamma);
  return out;
}

}  // namespace cmerl
