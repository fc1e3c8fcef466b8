#include "data/mdps/mountain_car.h"

#include <gtest/gtest.h>

#include <cmath>

#include "data/mdps/registry.h"

namespace cmerl {
namespace {

MountainCarOptions Deterministic(int repeat = 1) {
  MountainCarOptions o;
  o.noise = false;
  o.action_repeat = repeat;
  return o;
}

TEST(MountainCar, StepMatchesTheEquationsByHand) {
  MountainCar mdp(Deterministic());
  Rng rng(1);
  // s = (−0.5, 0.01), a = +1 (index 2): x' = −0.5 + 0.01 = −0.49,
  // v' = 0.01 + 0.001 − 0.0025 cos(−1.5) = 0.011 − 0.0025 · 0.0707372016677029.
  const State next = mdp.Step(Eigen::Vector2d(-0.5, 0.01), 2, rng);
  EXPECT_DOUBLE_EQ(next[0], -0.49);
  EXPECT_NEAR(next[1], 0.011 - 0.0025 * 0.0707372016677029, 1e-15);
  // a = −1 (index 0) from (0.2, −0.03): v' = −0.03 − 0.001 − 0.0025 cos(0.6).
  const State n2 = mdp.Step(Eigen::Vector2d(0.2, -0.03), 0, rng);
  EXPECT_DOUBLE_EQ(n2[0], 0.17);
  EXPECT_NEAR(n2[1], -0.031 - 0.0025 * 0.8253356149096783, 1e-15);
}

TEST(MountainCar, ActionRepeatComposesSimulatorSteps) {
  MountainCar one(Deterministic(1)), four(Deterministic(4));
  Rng rng(1);
  State s = Eigen::Vector2d(-0.7, 0.02);
  State t = s;
  for (int i = 0; i < 4; ++i) t = one.Step(t, 2, rng);
  EXPECT_EQ(four.Step(s, 2, rng), t);
}

TEST(MountainCar, ResetsToTheGoalPastXPointSix) {
  MountainCar mdp(Deterministic());
  Rng rng(1);
  const State next = mdp.Step(Eigen::Vector2d(0.59, 0.05), 2, rng);
  EXPECT_EQ(next, Eigen::Vector2d(0.6, 0.0));
  // Just short of the goal: no reset.
  const State stay = mdp.Step(Eigen::Vector2d(0.55, 0.04), 1, rng);
  EXPECT_DOUBLE_EQ(stay[0], 0.59);
}

TEST(MountainCar, ClipsToTheStateRange) {
  MountainCar mdp(Deterministic());
  Rng rng(1);
  // x' = −1.19 − 0.07 = −1.26 → −1.2 (v' = −0.071 + 0.0025·0.9 stays inside).
  const State left = mdp.Step(Eigen::Vector2d(-1.19, -0.07), 0, rng);
  EXPECT_DOUBLE_EQ(left[0], -1.2);
  EXPECT_NEAR(left[1], -0.071 - 0.0025 * std::cos(-3.57), 1e-15);
  // v' = −0.07 − 0.001 − 0.0025 cos(−0.9) < −0.07 → −0.07.
  const State slow = mdp.Step(Eigen::Vector2d(-0.3, -0.07), 0, rng);
  EXPECT_DOUBLE_EQ(slow[1], -0.07);
}

TEST(MountainCar, RewardAtKnownStates) {
  MountainCar mdp(Deterministic());
  EXPECT_DOUBLE_EQ(mdp.Reward(Eigen::Vector2d(0.6, 0.0), 0), 1.0);
  EXPECT_NEAR(mdp.Reward(Eigen::Vector2d(-0.5, 0.0), 1), std::exp(-8.0 * 1.21), 1e-15);
  EXPECT_NEAR(mdp.Reward(Eigen::Vector2d(0.1, 0.03), 2), std::exp(-2.0), 1e-15);
}

TEST(MountainCar, NoiseHasTheStatedMeanAndStandardDeviation) {
  MountainCarOptions o;
  o.noise = true;
  o.action_repeat = 1;
  MountainCar noisy(o);
  MountainCar clean(Deterministic());
  Rng rng(7), unused(0);
  const State s = Eigen::Vector2d(-0.5, 0.0);
  const State mean_next = clean.Step(s, 1, unused);
  const int n = 100000;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero(), sq = Eigen::Vector2d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d e = noisy.Step(s, 1, rng) - mean_next;
    sum += e;
    sq += e.cwiseProduct(e);
  }
  const Eigen::Vector2d mean = sum / n;
  const Eigen::Vector2d sd = (sq / n - mean.cwiseProduct(mean)).cwiseSqrt();
  // ε₁ ~ N(0, 0.02²) on x, ε₂/10 on v. Mean within 5 standard errors, sd within 2%.
  EXPECT_NEAR(mean[0], 0.0, 5 * 0.02 / std::sqrt(n));
  EXPECT_NEAR(mean[1], 0.0, 5 * 0.002 / std::sqrt(n));
  EXPECT_NEAR(sd[0], 0.02, 0.02 * 0.02);
  EXPECT_NEAR(sd[1], 0.002, 0.002 * 0.02);
}

TEST(MountainCar, NoiseOffIsDeterministicIncludingTheStart) {
  MountainCar mdp(Deterministic(4));
  Rng a(1), b(999);
  EXPECT_EQ(mdp.Reset(a), Eigen::Vector2d(-0.5, 0.0));
  EXPECT_EQ(mdp.Reset(a), mdp.Reset(b));
  EXPECT_EQ(mdp.Step(Eigen::Vector2d(-0.3, 0.01), 0, a), mdp.Step(Eigen::Vector2d(-0.3, 0.01), 0, b));
}

TEST(MdpRegistry, UnknownNamesAndParametersAreErrors) {
  std::string error;
  EXPECT_EQ(MakeMdp("mountain_kar", true, Params(), &error), nullptr);
  EXPECT_NE(error.find("unknown MDP 'mountain_kar'"), std::string::npos);
  Params p;
  p.Set("action_repeet", 3);
  EXPECT_EQ(MakeMdp("mountain_car", true, p, &error), nullptr);
  EXPECT_NE(error.find("unknown key 'mdp.action_repeet' for mountain_car"), std::string::npos)
      << error;
  Params bad;
  bad.Set("action_repeat", 0);
  EXPECT_EQ(MakeMdp("mountain_car", true, bad, &error), nullptr);
  EXPECT_NE(error.find("action_repeat must be >= 1"), std::string::npos);
  Params good;
  good.Set("action_repeat", 2);
  auto mdp = MakeMdp("mountain_car", false, good, &error);
  ASSERT_NE(mdp, nullptr) << error;
  EXPECT_EQ(mdp->Name(), "mountain_car");
}

}  // namespace
}  // namespace cmerl
