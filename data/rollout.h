#pragma once
// Behaviour policies and rollouts on the real MDP (Alg 8, lines 5 and evaluation).
#include <functional>

#include "data/dataset.h"
#include "data/mdps/mdp.h"

namespace cmerl {

// A deterministic policy over continuous states: the greedy policy of a planner, or a fixed one.
class Policy {
 public:
  virtual ~Policy() = default;
  virtual int Act(const State& s) const = 0;
};

// Always the same action (used by `cmerl simulate --policy INDEX` and tests).
class ConstantPolicy final : public Policy {
 public:
  explicit ConstantPolicy(int a) : a_(a) {}
  int Act(const State&) const override { return a_; }

 private:
  int a_;
};

struct RolloutResult {
  double discounted_return = 0.0;
  double undiscounted_return = 0.0;
};

// One episode of `horizon` decisions from s ~ P₁: with probability ε a uniformly random action,
// otherwise the policy's (ε = 0 is greedy). Appends each transition to *data when non-null.
RolloutResult Rollout(const Mdp& mdp, const Policy& policy, double epsilon, int horizon,
                      double gamma, Rng& rng, Dataset* data);

struct EvaluationResult {
  double mean_return = 0.0;  // mean discounted return over the episodes
  double std_return = 0.0;   // their standard deviation
};

// Mean discounted return of the greedy policy over `episodes` episodes of `horizon` decisions.
EvaluationResult EvaluatePolicy(const Mdp& mdp, const Policy& policy, int episodes, int horizon,
                                double gamma, Rng& rng);

}  // namespace cmerl

namespace cmerl {

// π₀(s) = argmax_a r(s, a), ties to the lowest index: Alg 8's initial policy (q₀ = r).
class RewardGreedyPolicy final : public Policy {
 public:
  explicit RewardGreedyPolicy(const Mdp& mdp) : mdp_(mdp) {}
  int Act(const State& s) const override;

 private:
  const Mdp& mdp_;
};

}  // namespace cmerl
