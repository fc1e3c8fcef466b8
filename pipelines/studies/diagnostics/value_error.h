#pragma once
// Does a model's plan overrate where its actions lead? (ACCME's pseudo-MDP values its support
// near the holding line while its policy realises less than half of it.) Fits the
// pseudo-MDP learner of a run config once on the first `train` transitions of a dataset and
// plans (as one iteration of Alg 8 would), then on held-out transitions (s, a, r, s′) compares
// the model's expected next value α(s, a)ᵀv with the plan's own value at the real next state,
//   V̂(s′) = max_b Q̂(s′, b),   Q̂(s, b) = r̂(s, b) + γ α(s, b)ᵀv.
// Their mean difference is the model's one-step value bias. Policy iteration maximises α(s, a)ᵀv
// over actions, so a bias that is positive on the greedy actions is optimism the real
// transitions do not redeem; the TD error r + γV̂(s′) − Q̂(s, a) is (r − r̂) − γ·bias. Held-out
// data collected by another policy rarely takes the plan's greedy actions; `rollouts` collects
// the plan's own episodes, so the greedy row is the plan's own.
#include <cstdint>
#include <string>
#include <vector>

#include "data/rollout.h"
#include "pipelines/studies/diagnostics/action_ranking.h"

namespace cmerl {

struct ValueErrorOptions {
  std::string config;                  // a run config whose learner plans a pseudo-MDP
  std::vector<std::string> overrides;  // key=value, as `cmerl run --set`
  std::string data;                    // dataset.csv (a run's, or any in its format)
  int train = 0;                       // fit on the first `train` transitions
  std::string held_out;                // held-out transitions; empty: data's rows after `train`
  int rollouts = 0;  // > 0: held out instead are this many greedy episodes of the fitted plan
  // > 0: also rank the actions (action_ranking.h) at this many held-out states, evenly spaced,
  // with `ranking_samples` simulated successors per action.
  int ranking = 0;
  int ranking_samples = 2;
  // > 0: this many evaluation episodes of the plan's policy and of the look-ahead policy π̃
  // (action_ranking.h, `ranking_samples` successors), from the same engine state.
  int lookahead_episodes = 0;
};

// The plan's value acted on through its model and through the simulator.
struct LookaheadCheck {
  int episodes = 0;
  EvaluationResult plan, lookahead;  // mean and std of the discounted return G_H
};

// With rollouts, the plan's promise from the start against what its episodes earn. A model
// whose value is right for its own policy has V̂(s₁) = E[G_H + γ^H V̂(s_H)]: the gap is the sum
// of the episode's discounted TD errors, −Σ γᵗ δ_t, so it splits the optimism over the steps.
struct StartValueCheck {
  struct Episode {
    int steps = 0;
    bool absorbed = false;
    double tail = 0.0;  // γ^steps V̂(s_steps), 0 after an absorbing state
  };
  std::vector<Episode> per_episode;
  int episodes = 0;
  int absorbed = 0;               // episodes that ended in an absorbing state before H (a crash)
  double start_value_mean = 0.0;  // V̂(s₁)
  double return_mean = 0.0;       // G_H = Σ_{t<H} γᵗ r_t, as the loop evaluates a policy
  double tail_mean = 0.0;         // γ^H V̂(s_H) (0 after an absorbing state)
  double gap_mean = 0.0;          // V̂(s₁) − (G_H + tail)
};

// One subset of the held-out transitions.
struct ValueErrorRow {
  std::string subset;  // "all", "greedy" (a = π̂(s)) or "other"
  int count = 0;
  double bias_mean = 0.0, bias_median = 0.0;  // α(s, a)ᵀv − V̂(s′)
  double bias_abs_mean = 0.0;                 // its spread: the mean of |bias|
  double positive_fraction = 0.0;             // of bias > 0
  double next_value_mean = 0.0;               // V̂(s′): the scale the bias compares with
  double reward_error_mean = 0.0;             // r̂(s, a) − r (0 for models given r)
  double td_mean = 0.0;                       // r + γV̂(s′) − Q̂(s, a)
};

struct ValueErrorReport {
  std::string algorithm;
  int train = 0, held_out = 0;
  double value_mean = 0.0;  // mean of v over the support, as results.csv's value_mean
  std::vector<ValueErrorRow> rows;
  StartValueCheck start;  // episodes = 0 without rollouts
  ActionRanking ranking;  // states = 0 without ranking
  LookaheadCheck lookahead;  // episodes = 0 without lookahead_episodes
};

bool MeasureValueError(const ValueErrorOptions& options, ValueErrorReport* report,
                       std::string* error);
std::string FormatValueError(const ValueErrorReport& report);

}  // namespace cmerl
