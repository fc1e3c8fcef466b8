#include "algorithms/planning/greedy_action.h"

#include <gtest/gtest.h>

#include <limits>

#include "algorithms/models/cme/cme.h"
#include "algorithms/planning/pseudo_mdp.h"
#include "backends/base/params.h"
#include "data/mdps/registry.h"
#include "data/rollout.h"

namespace cmerl {
namespace {

TEST(GreedyAction, TheLargestValueWins) {
  EXPECT_EQ(GreedyAction(Eigen::Vector3d(0.5, 2.0, 1.0)), 1);
  EXPECT_EQ(GreedyAction(Eigen::Vector3d(-3.0, -1.0, -2.0)), 1);
  // A gap of 1e-7 of the scale is a preference, not a tie.
  EXPECT_EQ(GreedyAction(Eigen::Vector3d(1.0, 1.0 + 1e-7, 0.0)), 1);
}

// Within 1e-9 of max |Q̂| the values are ties, and go to the lowest index, whichever of them
// rounding made largest; the scale is the row's, so negative values tie the same way.
TEST(GreedyAction, ValuesWithinTheToleranceAreTiesToTheLowestIndex) {
  EXPECT_EQ(GreedyAction(Eigen::Vector3d(0.2, 1.0, 1.0)), 1);
  EXPECT_EQ(GreedyAction(Eigen::Vector3d(0.2, 1.0, 1.0 + 1e-12)), 1);
  EXPECT_EQ(GreedyAction(Eigen::Vector3d(-5.0 - 1e-11, -5.0, -6.0)), 0);
  EXPECT_EQ(GreedyAction(Eigen::Vector3d(0.0, 0.0, 0.0)), 0);
}

TEST(GreedyAction, AnInfiniteValueIsTheOnlyBest) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(GreedyAction(Eigen::Vector3d(1.0, inf, 2.0)), 1);
  EXPECT_EQ(GreedyAction(Eigen::Vector3d(-inf, -inf, -1.0)), 2);
}

// The case that made the rule: navigation data that only hover (fig3_3_quad_nav's ε = 0 start),
// so every direction's α(s, a) is k_A(hover, a)·α(s, hover) with the same k_A, and their Q̂ tie
// in exact arithmetic. With v = −1 the directions (less mass) beat hover where the mass is
// positive. The per-action solves and the action-factored weights round differently; their
// greedy actions must not: hover or direction 1, the same at every state. (The strict argmax
// differed at 294 of 1000 states of a real run's first fit; with tolerance 0
// this test fails.)
TEST(GreedyAction, PerActionAndFactoredWeightsAgreeWhereTheDataCannotTellActionsApart) {
  std::string error;
  const auto mdp = MakeMdp("quad_navigation", true, Params{}, &error);
  ASSERT_TRUE(mdp) << error;
  Rng rng(11);
  Dataset data(mdp->StateDim());
  while (data.size() < 150) RolloutEpisodes(*mdp, ConstantPolicy(0), {0.0, 0.0}, 50, 0.99, rng, &data);
  const Dataset train = data.Head(120);
  const RowMatrix queries = data.States().bottomRows(data.size() - 120);
  Eigen::VectorXd sa(16);
  sa << 0.2, 0.2, 0.2, 0.01, 0.01, 0.01, 1, 1, 1, 0.01, 0.01, 0.01, 0, 0.01, 0.01, 0.01;
  std::vector<std::vector<int>> actions;
  for (const bool factored : {false, true}) {
    CmeOptions o;
    o.kernel.state_scaling = sa.head(13);
    o.kernel.state_action_scaling = sa;
    o.bandwidth = 0.772226052473;
    o.regulariser = 3.36e-7;
    o.contraction = Contraction::kL1Projection;
    o.system.type = KernelSystemType::kSchur;
    o.action_factored_weights = factored;
    CmeModel model(*mdp, "cme", o);
    FitSummary s;
    ASSERT_TRUE(model.Fit(train, rng, &s, &error)) << error;
    const PseudoMdpGreedyPolicy policy(*mdp, model, -Eigen::VectorXd::Ones(train.size()), 0.99);
    actions.push_back(policy.ActMany(queries));
  }
  int directions = 0;
  for (size_t i = 0; i < actions[0].size(); ++i) {
    EXPECT_EQ(actions[0][i], actions[1][i]) << "state " << i;
    EXPECT_LE(actions[0][i], 1) << "state " << i;  // hover, or the lowest of the tied directions
    directions += actions[0][i] == 1;
  }
  EXPECT_GT(directions, 0);
}

}  // namespace
}  // namespace cmerl
