#pragma once
// Does a model rank the actions as the real dynamics would? (On the holding pattern ACCME's
// plan is as self-consistent as KS's, yet picks worse actions.) At a state s the
// plan acts on Q̂(s, a) = r̂(s, a) + γ α(s, a)ᵀv. The simulator's one-step look-ahead under the
// plan's own value is Q̃(s, a) = r(s, a) + γ E V̂(s′_a), s′_a ~ P(· | s, a), with V̂ the plan's
// value at any state (max_b Q̂) and 0 at an absorbing state (a crash). Both use the same v, so
// how far Q̂'s ordering of the actions is from Q̃'s is the transition model's (and r̂'s) doing,
// not the value's: a model that cannot tell the actions' successors apart ranks them at random
// even where its value is right.
#include <vector>

#include "algorithms/planning/pseudo_mdp.h"
#include "backends/base/random.h"
#include "data/mdps/mdp.h"

namespace cmerl {

struct ActionRanking {
  int states = 0;
  int samples = 0;  // successors drawn per (s, a) for E V̂(s′_a)
  // States where Q̃ is not the same for every action (where all successors crash it is r): the
  // rank correlations are taken over these only, since a constant Q̃ ranks nothing.
  int ranked = 0;
  double spearman_mean = 0.0;  // rank correlation over actions of Q̂(s, ·) and Q̃(s, ·)
  double top_agreement = 0.0;  // fraction of all s where argmax Q̂ is among Q̃'s best
  // Q̃'s loss from acting on Q̂: max_a Q̃(s, a) − Q̃(s, argmax Q̂), mean over s; and a uniformly
  // random action's, mean_a (max Q̃ − Q̃(s, a)). Their ratio is 1 for a ranking no better than
  // chance and 0 for the simulator's.
  double regret_greedy = 0.0, regret_random = 0.0;
  double spread_model = 0.0, spread_real = 0.0;  // std over actions of Q̂ and Q̃, mean over s
  double absorbed_fraction = 0.0;  // of the drawn successors that are absorbing
  // With samples ≥ 2: the rank correlation of Q̃ from the first half of the successors with Q̃
  // from the second (over the ranked states). The noise alone keeps a perfect model's Spearman
  // about this far below 1.
  double split_half_spearman = 0.0;
};

// Q̃(s, a) at every row of `states` (row i, column a), from `samples` successors per action
// drawn from `rng` in the order (state, action, sample). `first` and `second`, if given, receive
// Q̃ from the first samples/2 successors and from the rest; `absorbed`, the fraction of
// successors that are absorbing.
Eigen::MatrixXd LookaheadValues(const Mdp& mdp, const PseudoMdpGreedyPolicy& policy,
                                const RowMatrix& states, int samples, Rng& rng,
                                Eigen::MatrixXd* first = nullptr, Eigen::MatrixXd* second = nullptr,
                                double* absorbed = nullptr);

// Over `states` (rows), `samples` successors per action drawn from `rng`.
ActionRanking RankActions(const Mdp& mdp, const PseudoMdpGreedyPolicy& policy,
                          const RowMatrix& states, int samples, Rng& rng);

// π̃(s) = argmax_a Q̃(s, a): the plan's value with the simulator as its one-step model. A
// diagnostic, not a learner (it reads the true dynamics): if π̃ earns what the task allows
// while the plan's own policy does not, the value is good enough and the transition model's
// ranking of the actions is what falls short. Its successors come from its own engine.
class LookaheadPolicy final : public Policy {
 public:
  LookaheadPolicy(const Mdp& mdp, const PseudoMdpGreedyPolicy& policy, int samples, Rng rng)
      : mdp_(mdp), policy_(policy), samples_(samples), rng_(rng) {}
  int Act(const State& s) const override;
  std::vector<int> ActMany(const RowMatrix& states) const override;

 private:
  const Mdp& mdp_;
  const PseudoMdpGreedyPolicy& policy_;
  int samples_;
  mutable Rng rng_;
};

// Spearman's rank correlation, ties given their mean rank; 0 when either side is constant.
double SpearmanCorrelation(const Eigen::VectorXd& x, const Eigen::VectorXd& y);

}  // namespace cmerl
