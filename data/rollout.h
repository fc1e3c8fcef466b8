#pragma once
// Behaviour policies and rollouts on the real MDP (Alg 8: data acquisition and evaluation).
#include <vector>

#include "data/dataset.h"
#include "data/mdps/mdp.h"

namespace cmerl {

// A deterministic policy over continuous states: the greedy policy of a planner, or a fixed one.
class Policy {
 public:
  virtual ~Policy() = default;
  virtual int Act(const State& s) const = 0;
  // The actions of many states at once (rows). Models answer a batch with one matrix product
  // instead of one matrix-vector product per state; the default asks Act row by row.
  virtual std::vector<int> ActMany(const RowMatrix& states) const;
};

// Always the same action (used by `cmerl simulate --policy INDEX` and tests).
class ConstantPolicy final : public Policy {
 public:
  explicit ConstantPolicy(int a) : a_(a) {}
  int Act(const State&) const override { return a_; }

 private:
  int a_;
};

// π₀(s) = argmax_a r(s, a), ties to the lowest index: Alg 8's initial policy (q₀ = r).
class RewardGreedyPolicy final : public Policy {
 public:
  explicit RewardGreedyPolicy(const Mdp& mdp) : mdp_(mdp) {}
  int Act(const State& s) const override;

 private:
  const Mdp& mdp_;
};

struct RolloutResult {
  double discounted_return = 0.0;
  double undiscounted_return = 0.0;
};

// Episodes of `horizon` decisions from s ~ P₁, run in lockstep (one batched policy query per
// step): episode e takes a uniformly random action with probability epsilons[e], otherwise the
// policy's. Randomness is drawn in a fixed order (starts, then per step: per episode the
// exploration coin if ε > 0, the random action if exploring, the step's noise). Transitions
// are appended to *data (when non-null) episode after episode. An episode ends after its one
// transition out of an absorbing state (Mdp::IsAbsorbing), which earns 0 from then on.
std::vector<RolloutResult> RolloutEpisodes(const Mdp& mdp, const Policy& policy,
                                           const std::vector<double>& epsilons, int horizon,
                                           double gamma, Rng& rng, Dataset* data);

// One episode (RolloutEpisodes with a single ε).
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
