// The action ranking of `cmerl value-error --ranking` (pipelines/studies/diagnostics/action_ranking.h): Spearman by
// hand, the report against a state-by-state loop, and a model that knows every action's
// successor ranking them exactly as the simulator does.
#include "pipelines/studies/diagnostics/action_ranking.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "algorithms/learners/registry.h"
#include "backends/base/params.h"
#include "data/dataset.h"
#include "data/mdps/registry.h"
#include "pipelines/run/config.h"
#include "pipelines/run/run_loop.h"
#include "pipelines/studies/diagnostics/value_error.h"

namespace cmerl {
namespace {

namespace fs = std::filesystem;

const std::string kData =
    std::string(CMERL_SOURCE_DIR) + "/data/reference/offline/cart_pole_ks_800.csv";

Eigen::VectorXd Vec(std::initializer_list<double> x) {
  Eigen::VectorXd v(x.size());
  int i = 0;
  for (double e : x) v[i++] = e;
  return v;
}

// Ranks by hand: x = (1, 2, 2, 3) has ranks (0, 1.5, 1.5, 3), y = (1, 2, 3, 4) has (0, 1, 2, 3);
// centred, Σ dx·dy = 4.5, Σ dx² = 4.5, Σ dy² = 5, so ρ = 4.5 / √22.5.
TEST(ActionRanking, SpearmanByHand) {
  EXPECT_DOUBLE_EQ(SpearmanCorrelation(Vec({1, 2, 3, 4}), Vec({10, 20, 35, 400})), 1.0);
  EXPECT_DOUBLE_EQ(SpearmanCorrelation(Vec({1, 2, 3, 4}), Vec({4, 3, 2, 1})), -1.0);
  EXPECT_NEAR(SpearmanCorrelation(Vec({1, 2, 2, 3}), Vec({1, 2, 3, 4})), 4.5 / std::sqrt(22.5),
              1e-15);
  EXPECT_EQ(SpearmanCorrelation(Vec({5, 5, 5}), Vec({1, 2, 3})), 0.0);  // constant: no ranking
}

std::string WriteConfig(const std::string& name, const std::string& yaml) {
  const fs::path p = fs::temp_directory_path() / ("cmerl_action_ranking_" + name + ".yaml");
  std::ofstream(p) << yaml;
  return p.string();
}

// KS fitted on cart-pole's data: RankActions against a loop over states that asks the policy
// about one state at a time and draws the successors in the documented order (state, action,
// sample). An indexing slip between the blocked successor matrix and its states would show.
TEST(ActionRanking, EqualsAStateByStateLoop) {
  std::string error;
  RunConfig config;
  ASSERT_TRUE(LoadRunConfig(
      WriteConfig("loop",
                  "algorithm: ks\nseed: 1\niterations: 1\nmdp: {name: cart_pole, noise: true}\n"
                  "kernel: {state_scaling: [1, 0.25], state_action_scaling: [1, 0.25, 0.0001], "
                  "state_bandwidth: 0.5}\nmodel: {bandwidth: 0.136}\n"
                  "loop: {horizon: 100, gamma: 0.99}\n"),
      {}, &config, &error))
      << error;
  const auto mdp = MakeMdp(config.mdp, config.noise, config.mdp_params, &error);
  ASSERT_TRUE(mdp) << error;
  EffectiveParameters parameters;
  const auto learner =
      MakeLearner(config.algorithm, *mdp, LearnerSettingsOf(config), &parameters, &error);
  ASSERT_TRUE(learner) << error;
  Dataset data(mdp->StateDim());
  ASSERT_TRUE(Dataset::Load(kData, mdp->NumActions(), &data, &error)) << error;
  Rng rng(1);
  LearnerRecord record;
  ASSERT_TRUE(learner->Update(data.Head(600), rng, &record, &error)) << error;
  ASSERT_NE(learner->PseudoMdpPlan(), nullptr);
  const PseudoMdpGreedyPolicy& policy = *learner->PseudoMdpPlan();

  const RowMatrix states = data.States().middleRows(600, 40);
  const int samples = 3, actions = mdp->NumActions();
  Rng draw(7);
  const ActionRanking got = RankActions(*mdp, policy, states, samples, draw);
  ASSERT_EQ(got.states, 40);

  Rng again(7);
  double spearman = 0, agree = 0, regret = 0, random = 0, split = 0;
  int ranked = 0;
  std::vector<int> lookahead_actions;
  for (int i = 0; i < 40; ++i) {
    Eigen::VectorXd q_real(actions), first(actions), second(actions);
    for (int a = 0; a < actions; ++a) {
      double sum = 0.0, sum_first = 0.0;
      for (int k = 0; k < samples; ++k) {
        const RowMatrix next = mdp->Step(states.row(i).transpose(), a, again).transpose();
        const double v = policy.ActionValues(next).maxCoeff();
        sum += v;
        if (k < samples / 2) sum_first += v;
      }
      const double r = mdp->Reward(states.row(i).transpose(), a);
      q_real[a] = r + 0.99 * sum / samples;
      first[a] = r + 0.99 * sum_first / (samples / 2);
      second[a] = r + 0.99 * (sum - sum_first) / (samples - samples / 2);
    }
    const RowMatrix s = states.row(i);
    const Eigen::VectorXd q_hat = policy.ActionValues(s).row(0).transpose();
    const int chosen = policy.Act(states.row(i).transpose());
    Eigen::Index argmax;
    const double top = q_real.maxCoeff(&argmax);
    lookahead_actions.push_back(static_cast<int>(argmax));
    agree += q_real[chosen] == top;
    regret += top - q_real[chosen];
    random += top - q_real.mean();
    if (q_real.minCoeff() == top) continue;
    ++ranked;
    spearman += SpearmanCorrelation(q_hat, q_real);
    split += SpearmanCorrelation(first, second);
  }
  EXPECT_EQ(got.ranked, ranked);
  EXPECT_GT(ranked, 30);
  EXPECT_NEAR(got.spearman_mean, spearman / ranked, 1e-12);
  EXPECT_NEAR(got.top_agreement, agree / 40, 1e-12);
  EXPECT_NEAR(got.regret_greedy, regret / 40, 1e-9);
  EXPECT_NEAR(got.regret_random, random / 40, 1e-9);
  EXPECT_NEAR(got.split_half_spearman, split / ranked, 1e-12);
  // The look-ahead policy acts on the same Q̃ when its engine starts where the loop's did.
  EXPECT_EQ(LookaheadPolicy(*mdp, policy, samples, Rng(7)).ActMany(states), lookahead_actions);
  EXPECT_GT(got.regret_random, 0.0);
  EXPECT_EQ(got.absorbed_fraction, 0.0);  // cart-pole has no absorbing state
}

// A model that has seen every action's successor ranks the actions exactly as the simulator
// does. Noise off; the data hold (s, a, s′_a) for all three actions at 60 states, and from
// every s′_a the transitions of all three actions again; KS is as narrow as the value-error
// test's nearest-neighbour model, so α(s, a) sits on s′_a and Q̂(s, a) = r + γ v(s′_a). The plan
// is exact and stable, so v(s′_a) = V̂(s′_a), and at the first level's states Q̃ = Q̂. (One level
// would not do: a decision moves the pole's angle by its velocity alone, so r(s′_a) is the same
// for every a; the second level's rewards tell the actions apart.)
TEST(ActionRanking, AModelThatKnowsTheSuccessorsRanksLikeTheSimulator) {
  std::string error;
  const auto mdp = MakeMdp("cart_pole", false, Params{}, &error);
  ASSERT_TRUE(mdp) << error;
  Dataset source(mdp->StateDim()), first(mdp->StateDim()), both(mdp->StateDim());
  ASSERT_TRUE(Dataset::Load(kData, mdp->NumActions(), &source, &error)) << error;
  Rng unused(1);
  const auto append_all_actions = [&](const State& s, Dataset* d) {
    for (int a = 0; a < mdp->NumActions(); ++a)
      d->Append(s, a, mdp->Reward(s, a), mdp->Step(s, a, unused));
  };
  for (int i = 0; i < 60; ++i) append_all_actions(source.state(10 * i), &first);
  for (int i = 0; i < first.size(); ++i)
    both.Append(first.state(i), first.actions()[i], first.rewards()[i], first.next_state(i));
  for (int i = 0; i < first.size(); ++i) append_all_actions(first.next_state(i), &both);
  const std::string train = (fs::temp_directory_path() / "cmerl_action_ranking_2.csv").string();
  const std::string held = (fs::temp_directory_path() / "cmerl_action_ranking_1.csv").string();
  ASSERT_TRUE(both.Save(train, &error)) << error;
  ASSERT_TRUE(first.Save(held, &error)) << error;
  const std::string config = WriteConfig(
      "exact", "algorithm: ks\nseed: 1\niterations: 1\nmdp: {name: cart_pole, noise: false}\n"
               "kernel: {state_scaling: [1, 0.25], state_action_scaling: [1, 0.25, 0.0001], "
               "state_bandwidth: 0.5}\nmodel: {bandwidth: 0.0005}\n"
               "loop: {horizon: 100, gamma: 0.99}\n"
               "planner: {evaluation: direct, improvements: 100}\n");
  ValueErrorOptions options{config, {}, train, both.size(), held};
  options.ranking = first.size();
  ValueErrorReport r;
  ASSERT_TRUE(MeasureValueError(options, &r, &error)) << error;
  const ActionRanking& k = r.ranking;
  EXPECT_EQ(k.states, 180);
  EXPECT_EQ(k.ranked, 180);  // the second level's rewards differ by action everywhere
  EXPECT_NEAR(k.spread_model, k.spread_real, 1e-8);
  EXPECT_LT(k.regret_greedy, 1e-12);
  EXPECT_GT(k.regret_random, 1e-6);
  EXPECT_EQ(k.top_agreement, 1.0);
  EXPECT_DOUBLE_EQ(k.spearman_mean, 1.0);
  EXPECT_DOUBLE_EQ(k.split_half_spearman, 1.0);  // noise off: the halves' successors are equal
  const std::string text = FormatValueError(r);
  EXPECT_NE(text.find("Spearman(Q̂, Q̃) 1.000 over the 180"), std::string::npos) << text;
  EXPECT_NE(text.find("split halves 1.000"), std::string::npos) << text;
}

TEST(ActionRanking, BadOptionsAreOneLine) {
  const std::string ks = WriteConfig(
      "bad", "algorithm: ks\nseed: 1\niterations: 1\nmdp: {name: cart_pole}\n"
             "kernel: {state_scaling: [1, 0.25], state_action_scaling: [1, 0.25, 0.0001]}\n"
             "model: {bandwidth: 0.136}\n");
  ValueErrorOptions options{ks, {}, kData, 600, ""};
  options.ranking = -1;
  ValueErrorReport r;
  std::string error;
  EXPECT_FALSE(MeasureValueError(options, &r, &error));
  EXPECT_EQ(error, "--ranking and --lookahead-episodes must be >= 0, --ranking-samples >= 1");
  options.ranking = 0;
  options.lookahead_episodes = -2;
  EXPECT_FALSE(MeasureValueError(options, &r, &error));
  EXPECT_EQ(error, "--ranking and --lookahead-episodes must be >= 0, --ranking-samples >= 1");
  options.lookahead_episodes = 0;
  options.ranking = 10;
  options.ranking_samples = 0;
  EXPECT_FALSE(MeasureValueError(options, &r, &error));
  EXPECT_EQ(error, "--ranking and --lookahead-episodes must be >= 0, --ranking-samples >= 1");
}

}  // namespace
}  // namespace cmerl
