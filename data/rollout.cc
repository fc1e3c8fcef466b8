#include "data/rollout.h"

#include <cmath>

namespace cmerl {

std::vector<int> Policy::ActMany(const RowMatrix& states) const {
  std::vector<int> actions(states.rows());
  for (Eigen::Index i = 0; i < states.rows(); ++i) actions[i] = Act(states.row(i).transpose());
  return actions;
}

int RewardGreedyPolicy::Act(const State& s) const {
  int best = 0;
  for (int a = 1; a < mdp_.NumActions(); ++a)
    if (mdp_.Reward(s, a) > mdp_.Reward(s, best)) best = a;
  return best;
}

std::vector<RolloutResult> RolloutEpisodes(const Mdp& mdp, const Policy& policy,
                                           const std::vector<double>& epsilons, int horizon,
                                           double gamma, Rng& rng, Dataset* data) {
  const int episodes = static_cast<int>(epsilons.size());
  const int d = mdp.StateDim();
  RowMatrix states(episodes, d);
  for (int e = 0; e < episodes; ++e) states.row(e) = mdp.Reset(rng).transpose();
  std::vector<RolloutResult> out(episodes);
  std::vector<Dataset> trajectories(data ? episodes : 0, Dataset(d));
  std::vector<int> running(episodes);  // episodes not yet absorbed, in order
  for (int e = 0; e < episodes; ++e) running[e] = e;
  double discount = 1.0;
  for (int t = 0; t < horizon && !running.empty(); ++t) {
    RowMatrix current(running.size(), d);
    for (std::size_t i = 0; i < running.size(); ++i) current.row(i) = states.row(running[i]);
    const std::vector<int> greedy = policy.ActMany(current);
    std::vector<int> still_running;
    for (std::size_t i = 0; i < running.size(); ++i) {
      const int e = running[i];
      int a = greedy[i];
      // Draw the exploration coin only when exploring, so ε = 0 consumes no randomness.
      if (epsilons[e] > 0.0 && Uniform(rng, 0.0, 1.0) < epsilons[e])
        a = UniformInt(rng, 0, mdp.NumActions() - 1);
      const State s = current.row(i).transpose();
      const double r = mdp.Reward(s, a);
      const State next = mdp.Step(s, a, rng);
      if (data) trajectories[e].Append(s, a, r, next);
      out[e].discounted_return += discount * r;
      out[e].undiscounted_return += r;
      states.row(e) = next.transpose();
      // An absorbing state's one recorded transition tells a model how it behaves; the rest of
      // the episode would repeat it and earn 0.
      if (!mdp.IsAbsorbing(s)) still_running.push_back(e);
    }
    running.swap(still_running);
    discount *= gamma;
  }
  for (const auto& trajectory : trajectories)
    for (int i = 0; i < trajectory.size(); ++i)
      data->Append(trajectory.state(i), trajectory.actions()[i], trajectory.rewards()[i],
                   trajectory.next_state(i));
  return out;
}

RolloutResult Rollout(const Mdp& mdp, const Policy& policy, double epsilon, int horizon,
                      double gamma, Rng& rng, Dataset* data) {
  return RolloutEpisodes(mdp, policy, {epsilon}, horizon, gamma, rng, data).front();
}

EvaluationResult EvaluatePolicy(const Mdp& mdp, const Policy& policy, int episodes, int horizon,
                                double gamma, Rng& rng) {
  const auto results =
      RolloutEpisodes(mdp, policy, std::vector<double>(episodes, 0.0), horizon, gamma, rng, nullptr);
  EvaluationResult out;
  for (const auto& r : results) out.mean_return += r.discounted_return;
  out.mean_return /= episodes;
  double ss = 0.0;
  for (const auto& r : results)
    ss += (r.discounted_return - out.mean_return) * (r.discounted_return - out.mean_return);
  out.std_return = episodes > 1 ? std::sqrt(ss / (episodes - 1)) : 0.0;
  return out;
}

}  // namespace cmerl
