#include "pipelines/studies/diagnostics/value_error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "algorithms/learners/registry.h"
#include "data/dataset.h"
#include "data/mdps/registry.h"
#include "data/rollout.h"
#include "pipelines/run/config.h"
#include "pipelines/run/data_root.h"
#include "pipelines/run/run_loop.h"

namespace cmerl {

namespace {

// Held-out transitions as matrices, rows in the dataset's order.
struct Transitions {
  RowMatrix s, s1;
  std::vector<int> a;
  std::vector<double> r;
};

Transitions Rows(const Dataset& d, int from) {
  const int n = d.size() - from;
  Transitions t{d.States().bottomRows(n), d.NextStates().bottomRows(n), {}, {}};
  t.a.assign(d.actions().begin() + from, d.actions().end());
  t.r.assign(d.rewards().begin() + from, d.rewards().end());
  return t;
}

double Median(std::vector<double> x) {
  if (x.empty()) return 0.0;
  const size_t m = x.size() / 2;
  std::nth_element(x.begin(), x.begin() + m, x.end());
  return x[m];
}

}  // namespace

bool MeasureValueError(const ValueErrorOptions& options, ValueErrorReport* report,
                       std::string* error) {
  RunConfig config;
  if (!LoadRunConfig(options.config, options.overrides, &config, error)) return false;
  const std::unique_ptr<Mdp> mdp = MakeMdp(config.mdp, config.noise, config.mdp_params, error);
  if (!mdp) return false;
  EffectiveParameters parameters;
  std::unique_ptr<Learner> learner =
      MakeLearner(config.algorithm, *mdp, LearnerSettingsOf(config), &parameters, error);
  if (!learner) return false;
  AlgorithmInfo info;
  if (!FindAlgorithm(config.algorithm, &info) || !info.plans_pseudo_mdp) {
    *error = config.algorithm + " does not plan a pseudo-MDP: it has no weights α(s, a) to check";
    return false;
  }
  Dataset data(mdp->StateDim()), held(mdp->StateDim());
  if (!Dataset::Load(ResolveDataPath(options.data), mdp->NumActions(), &data, error)) return false;
  if (options.train < 1 || options.train > data.size()) {
    *error = "--train must be in [1, " + std::to_string(data.size()) + "] (the rows of " +
             options.data + "), got " + std::to_string(options.train);
    return false;
  }
  if (options.rollouts < 0 || (options.rollouts > 0 && !options.held_out.empty())) {
    *error = "--rollouts must be >= 0, and is not given with --held-out";
    return false;
  }
  if (options.ranking < 0 || options.ranking_samples < 1 || options.lookahead_episodes < 0) {
    *error = "--ranking and --lookahead-episodes must be >= 0, --ranking-samples >= 1";
    return false;
  }
  Transitions test;
  if (options.rollouts > 0) {
    // Collected below, once the plan exists.
  } else if (options.held_out.empty()) {
    test = Rows(data, options.train);
  } else {
    if (!Dataset::Load(ResolveDataPath(options.held_out), mdp->NumActions(), &held, error))
      return false;
    test = Rows(held, 0);
  }
  for (const Dataset* d : {&data, &held})
    if (d->size() > 0 && d->state_dim() != mdp->StateDim()) {
      *error = "the data's states have " + std::to_string(d->state_dim()) + " dimensions, " +
               config.mdp + " has " + std::to_string(mdp->StateDim());
      return false;
    }
  if (options.rollouts == 0 && test.a.empty()) {
    *error = "no held-out transitions: give --held-out or --rollouts, or a --train below the "
             "data's " + std::to_string(data.size()) + " rows";
    return false;
  }

  Rng rng(config.seed);
  LearnerRecord record;
  if (!learner->Update(data.Head(options.train), rng, &record, error)) return false;
  const PseudoMdpGreedyPolicy& policy = *learner->PseudoMdpPlan();
  StartValueCheck& start = report->start;
  start = {};
  if (options.rollouts > 0) {
    // One episode at a time, so each one's first and last states are known.
    Dataset episodes(mdp->StateDim());
    const double gamma = config.loop.gamma;
    for (int e = 0; e < options.rollouts; ++e) {
      const int first = episodes.size();
      const RolloutResult r =
          Rollout(*mdp, policy, 0.0, config.loop.horizon, gamma, rng, &episodes);
      RowMatrix s1_sh(2, mdp->StateDim());
      s1_sh.row(0) = episodes.state(first).transpose();
      s1_sh.row(1) = episodes.next_state(episodes.size() - 1).transpose();
      const Eigen::VectorXd v = policy.ActionValues(s1_sh).rowwise().maxCoeff();
      const bool absorbed = mdp->IsAbsorbing(episodes.next_state(episodes.size() - 1));
      const double tail =
          absorbed ? 0.0 : std::pow(gamma, episodes.size() - first) * v[1];
      start.per_episode.push_back({episodes.size() - first, absorbed, tail});
      start.absorbed += absorbed;
      start.start_value_mean += v[0];
      start.return_mean += r.discounted_return;
      start.tail_mean += tail;
      start.gap_mean += v[0] - (r.discounted_return + tail);
    }
    start.episodes = options.rollouts;
    for (double* x : {&start.start_value_mean, &start.return_mean, &start.tail_mean,
                      &start.gap_mean})
      *x /= options.rollouts;
    test = Rows(episodes, 0);
  }
  const int m = static_cast<int>(test.a.size());
  const TransitionModel& model = policy.model();
  const int actions = mdp->NumActions();
  const std::vector<WeightMatrix> weights = model.WeightsAllActions(test.s, actions, nullptr);
  const Eigen::MatrixXd rewards = model.RewardsAllActions(*mdp, test.s, actions);
  const Eigen::VectorXd next_values = policy.ActionValues(test.s1).rowwise().maxCoeff();
  const std::vector<int> greedy = policy.ActMany(test.s);

  report->algorithm = config.algorithm;
  report->train = options.train;
  report->held_out = m;
  report->value_mean = record.plan.value_mean;
  report->rows.clear();
  for (const std::string subset : {"all", "greedy", "other"}) {
    ValueErrorRow row{subset};
    std::vector<double> biases;
    for (int i = 0; i < m; ++i) {
      const bool on_policy = test.a[i] == greedy[i];
      if ((subset == "greedy" && !on_policy) || (subset == "other" && on_policy)) continue;
      const double expected = weights[test.a[i]].RowDot(i, policy.values());
      const double q = rewards(i, test.a[i]) + policy.gamma() * expected;
      biases.push_back(expected - next_values[i]);
      row.next_value_mean += next_values[i];
      row.reward_error_mean += rewards(i, test.a[i]) - test.r[i];
      row.td_mean += test.r[i] + policy.gamma() * next_values[i] - q;
    }
    row.count = static_cast<int>(biases.size());
    if (row.count > 0) {
      for (double b : biases)
        row.bias_mean += b, row.bias_abs_mean += std::abs(b), row.positive_fraction += b > 0.0;
      for (double* x : {&row.bias_mean, &row.bias_abs_mean, &row.positive_fraction,
                        &row.next_value_mean,
                        &row.reward_error_mean, &row.td_mean})
        *x /= row.count;
      row.bias_median = Median(biases);
    }
    report->rows.push_back(row);
  }
  report->ranking = {};
  if (options.ranking > 0) {
    const int k = std::min(options.ranking, m);
    RowMatrix at(k, mdp->StateDim());
    for (int j = 0; j < k; ++j) at.row(j) = test.s.row(static_cast<Eigen::Index>(j) * m / k);
    // A fresh engine: every model checked on the same states draws the same successors.
    Rng successors(config.seed);
    report->ranking = RankActions(*mdp, policy, at, options.ranking_samples, successors);
  }
  report->lookahead = {};
  if (options.lookahead_episodes > 0) {
    LookaheadCheck& l = report->lookahead;
    l.episodes = options.lookahead_episodes;
    const LookaheadPolicy lookahead(*mdp, policy, options.ranking_samples, Rng(config.seed + 1));
    Rng plan_episodes(config.seed), lookahead_episodes(config.seed);  // the same starts
    l.plan = EvaluatePolicy(*mdp, policy, l.episodes, config.loop.horizon, config.loop.gamma,
                            plan_episodes);
    l.lookahead = EvaluatePolicy(*mdp, lookahead, l.episodes, config.loop.horizon,
                                 config.loop.gamma, lookahead_episodes);
  }
  return true;
}

std::string FormatValueError(const ValueErrorReport& r) {
  std::string out;
  char line[1024];
  std::snprintf(line, sizeof line,
                "%s fitted on %d transitions, checked on %d held out; plan's value_mean %.4g\n",
                r.algorithm.c_str(), r.train, r.held_out, r.value_mean);
  out += line;
  out += "subset   count  bias_mean  bias_median  |bias|_mean  bias>0  next_value  reward_err"
         "  td_mean\n";
  for (const ValueErrorRow& row : r.rows) {
    std::snprintf(line, sizeof line, "%-7s %6d %10.4f %12.4f %12.4f %7.3f %11.4f %11.4f %8.4f\n",
                  row.subset.c_str(), row.count, row.bias_mean, row.bias_median,
                  row.bias_abs_mean, row.positive_fraction, row.next_value_mean,
                  row.reward_error_mean, row.td_mean);
    out += line;
  }
  out += "bias = α(s, a)ᵀv − V̂(s′): the model's expected next value minus the plan's value at the "
         "real next state\n";
  if (r.start.episodes > 0) {
    std::snprintf(line, sizeof line,
                  "over %d greedy episodes (%d ended absorbed): V̂(s₁) %.4f, discounted return "
                  "G_H %.4f, tail γ^H V̂(s_H) %.4f, gap V̂(s₁) − (G_H + tail) %.4f\n",
                  r.start.episodes, r.start.absorbed, r.start.start_value_mean, r.start.return_mean,
                  r.start.tail_mean, r.start.gap_mean);
    out += line;
  }
  const ActionRanking& k = r.ranking;
  if (k.states > 0) {
    char ceiling[64] = "no split halves with one successor";
    if (k.samples >= 2)
      std::snprintf(ceiling, sizeof ceiling, "split halves %.3f", k.split_half_spearman);
    std::snprintf(line, sizeof line,
                  "action ranking at %d held-out states, %d simulated successors per action:\n"
                  "  Spearman(Q̂, Q̃) %.3f over the %d where Q̃ is not constant (the noise's "
                  "ceiling: %s)\n"
                  "  argmax Q̂ among Q̃'s best %.3f\n"
                  "  regret of argmax Q̂ %.4f, of a random action %.4f (ratio %.3f; 1 is chance)\n"
                  "  spread over actions: Q̂ %.4f, Q̃ %.4f; successors absorbed %.3f\n",
                  k.states, k.samples, k.spearman_mean, k.ranked, ceiling, k.top_agreement,
                  k.regret_greedy, k.regret_random,
                  k.regret_random > 0.0 ? k.regret_greedy / k.regret_random : 0.0,
                  k.spread_model, k.spread_real, k.absorbed_fraction);
    out += line;
    out += "Q̃(s, a) = r(s, a) + γ E V̂(s′_a) over the simulator's successors: the plan's own "
           "value, looked ahead through the real dynamics\n";
  }
  if (r.lookahead.episodes > 0) {
    std::snprintf(line, sizeof line,
                  "over %d evaluation episodes: the plan's policy argmax Q̂ earns %.4f (std %.4f), "
                  "the look-ahead policy argmax Q̃ %.4f (std %.4f)\n",
                  r.lookahead.episodes, r.lookahead.plan.mean_return, r.lookahead.plan.std_return,
                  r.lookahead.lookahead.mean_return, r.lookahead.lookahead.std_return);
    out += line;
  }
  return out;
}

}  // namespace cmerl
