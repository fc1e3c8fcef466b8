#include "data/rollout.h"

#include <cmath>

namespace cmerl {

RolloutResult Rollout(const Mdp& mdp, const Policy& policy, double epsilon, int horizon,
                      double gamma, Rng& rng, Dataset* data) {
  RolloutResult out;
  State s = mdp.Reset(rng);
  double discount = 1.0;
  for (int t = 0; t < horizon; ++t) {
    int a;
    // Draw the exploration coin only when exploring, so ε = 0 consumes no randomness.
    if (epsilon > 0.0 && Uniform(rng, 0.0, 1.0) < epsilon) {
      a = UniformInt(rng, 0, mdp.NumActions() - 1);
    } else {
      a = policy.Act(s);
    }
    const double r = mdp.Reward(s, a);
    const State next = mdp.Step(s, a, rng);
    if (data) data->Append(s, a, r, next);
    out.discounted_return += discount * r;
    out.undiscounted_return += r;
    discount *= gamma;
    s = next;
  }
  return out;
}

EvaluationResult EvaluatePolicy(const Mdp& mdp, const Policy& policy, int episodes, int horizon,
                                double gamma, Rng& rng) {
  std::vector<double> returns(episodes);
  for (int e = 0; e < episodes; ++e)
    returns[e] = Rollout(mdp, policy, 0.0, horizon, gamma, rng, nullptr).discounted_return;
  EvaluationResult out;
  for (double r : returns) out.mean_return += r;
  out.mean_return /= episodes;
  double ss = 0.0;
  for (double r : returns) ss += (r - out.mean_return) * (r - out.mean_return);
  out.std_return = episodes > 1 ? std::sqrt(ss / (episodes - 1)) : 0.0;
  return out;
}

}  // namespace cmerl

namespace cmerl {

int RewardGreedyPolicy::Act(const State& s) const {
  int best = 0;
  for (int a = 1; a < mdp_.NumActions(); ++a)
    if (mdp_.Reward(s, a) > mdp_.Reward(s, best)) best = a;
  return best;
}

}  // namespace cmerl
