// The quadrocopter MDPs (data/mdps/quad_tasks.h): action sets, rewards, failure, the noise switch,
// option errors, and scripted oracles that reach the thesis's lines (navigation ≥ 45, holding
// ≥ 60 with γ = 0.99 over 100 decisions; §3.1.4, §5.2.1) — so those lines are reachable here.
#include "data/mdps/quad_tasks.h"

#include <gtest/gtest.h>

#include <cmath>

#include "data/mdps/registry.h"
#include "data/rollout.h"

namespace cmerl {
namespace {

// Flies towards the target: the action whose set-point is nearest to gain·(target − p) capped at
// the action speed, so it brakes to the hover action close to the target.
class NavigationOracle final : public Policy {
 public:
  explicit NavigationOracle(const QuadNavigation& mdp) : mdp_(mdp) {}
  int Act(const State& s) const override {
    const Eigen::Vector3d d = mdp_.nav_options().target - s.head<3>();
    Eigen::Vector3d want = 1.5 * d;
    if (want.norm() > mdp_.nav_options().speed) want *= mdp_.nav_options().speed / want.norm();
    return Nearest(want);
  }
  int Nearest(const Eigen::Vector3d& want) const {
    int best = 0;
    for (int a = 1; a < mdp_.NumActions(); ++a)
      if ((mdp_.DesiredVelocity(a) - want).norm() < (mdp_.DesiredVelocity(best) - want).norm())
        best = a;
    return best;
  }

 private:
  const QuadNavigation& mdp_;
};

// Flies the orbit: tangential target speed plus a radial correction, nearest grid set-point.
class HoldingOracle final : public Policy {
 public:
  explicit HoldingOracle(const QuadHolding& mdp) : mdp_(mdp) {}
  int Act(const State& s) const override {
    const QuadHoldingOptions& o = mdp_.holding_options();
    const Eigen::Vector2d p = s.head<2>();
    const double rho = std::max(p.norm(), 1e-9);
    const Eigen::Vector2d radial = p / rho, tangent(-radial[1], radial[0]);
    const Eigen::Vector2d want = o.target_speed * tangent + 1.5 * (o.radius - rho) * radial;
    int best = 0;
    for (int a = 1; a < mdp_.NumActions(); ++a)
      if ((mdp_.DesiredVelocity(a).head<2>() - want).norm() <
          (mdp_.DesiredVelocity(best).head<2>() - want).norm())
        best = a;
    return best;
  }

 private:
  const QuadHolding& mdp_;
};

TEST(QuadNavigation, EightyOneActionsHoverAndUniformDirections) {
  const QuadNavigation mdp{QuadNavigationOptions()};
  ASSERT_EQ(mdp.NumActions(), 81);
  ASSERT_EQ(mdp.StateDim(), 13);
  EXPECT_TRUE(mdp.DesiredVelocity(0).isZero());
  double min_dot = 1, max_dot = -1, sum_z = 0;
  for (int a = 1; a < 81; ++a) {
    EXPECT_NEAR(mdp.DesiredVelocity(a).norm(), 3.0, 1e-12);
    EXPECT_EQ(mdp.ActionValue(a).size(), 3);
    sum_z += mdp.DesiredVelocity(a)[2];
    // Nearest-neighbour angle: a uniform spread of 80 points leaves every one within ~25°.
    double nearest = -1;
    for (int b = 1; b < 81; ++b)
      if (b != a)
        nearest = std::max(nearest, mdp.DesiredVelocity(a).dot(mdp.DesiredVelocity(b)) / 9.0);
    min_dot = std::min(min_dot, nearest);
    max_dot = std::max(max_dot, nearest);
  }
  EXPECT_NEAR(sum_z, 0.0, 1e-9);  // balanced up and down
  EXPECT_GT(min_dot, std::cos(30.0 * M_PI / 180));
  EXPECT_LT(max_dot, std::cos(10.0 * M_PI / 180));
}

TEST(QuadNavigation, RewardIsAGaussianBlobAtTheTarget) {
  const QuadNavigation mdp{QuadNavigationOptions()};
  State s = State::Zero(13);
  s[12] = 16.0;
  EXPECT_NEAR(mdp.Reward(s, 0), std::exp(-25.0 / 5.0), 1e-15);  // at the start: 0.0067
  s.head<3>() = Eigen::Vector3d(4, 0, -3);
  EXPECT_DOUBLE_EQ(mdp.Reward(s, 7), 1.0);
  s[0] = 5;
  EXPECT_NEAR(mdp.Reward(s, 7), std::exp(-0.2), 1e-15);
}

TEST(QuadHolding, GridOf169PlanarSetPointsAndTheOrbitReward) {
  const QuadHolding mdp{QuadHoldingOptions()};
  ASSERT_EQ(mdp.NumActions(), 169);
  EXPECT_TRUE(mdp.DesiredVelocity(0).isApprox(Eigen::Vector3d(-3, -3, 0)));
  EXPECT_TRUE(mdp.DesiredVelocity(84).isZero());  // centre of the 13 × 13 grid
  EXPECT_TRUE(mdp.DesiredVelocity(1 * 13 + 12).isApprox(Eigen::Vector3d(-2.5, 3, 0)));
  EXPECT_EQ(mdp.ActionValue(5).size(), 2);
  State s = State::Zero(13);
  s[12] = 16.0;
  s.head<3>() = Eigen::Vector3d(3, 4, -2);           // ρ = 5
  s.segment<3>(3) = Eigen::Vector3d(0.9, 1.2, 0.7);  // c = 1.5 (vertical speed ignored)
  EXPECT_NEAR(mdp.Reward(s, 0), 1.0, 1e-15);
  s.head<2>() = Eigen::Vector2d(7, 0);        // ρ − 5 = 2 = σ_ρ
  s.segment<2>(3) = Eigen::Vector2d(0, 0.5);  // c − 1.5 = −1 = σ_c
  EXPECT_NEAR(mdp.Reward(s, 0), std::exp(-0.5) * std::exp(-0.5), 1e-15);
}

TEST(QuadNavigation, NoiseOffIsDeterministicAndNoiseOnFollowsTheSeed) {
  QuadNavigationOptions o;
  o.quad.noise = false;
  const QuadNavigation clean(o);
  Rng r1(1), r2(99);
  EXPECT_EQ(clean.Reset(r1), clean.Reset(r2));
  const State s = clean.Reset(r1);
  EXPECT_EQ(clean.Step(s, 5, r1), clean.Step(s, 5, r2));
  const QuadNavigation noisy{QuadNavigationOptions()};
  Rng a(7), b(7), c(8);
  const State s0 = noisy.Reset(a);
  EXPECT_EQ(s0, noisy.Reset(b));
  const State s1 = noisy.Step(s0, 5, a);
  EXPECT_EQ(s1, noisy.Step(s0, 5, b));
  EXPECT_NE(s1, noisy.Step(s0, 5, c));
}

TEST(QuadNavigation, FailureEndsInTheAbsorbingCrashedStateWithZeroReward) {
  QuadNavigationOptions o;
  o.quad.noise = false;
  const QuadNavigation mdp(o);
  Rng rng(1);
  State s = mdp.Reset(rng);
  s[0] = 24.5;  // 0.5 m inside the northern edge of the area, flying north at 3 m/s
  s[3] = 3.0;
  const int north = NavigationOracle(mdp).Nearest(Eigen::Vector3d(3, 0, 0));
  State next = mdp.Step(s, north, rng);
  ASSERT_TRUE(IsCrashed(next));
  EXPECT_TRUE(mdp.IsAbsorbing(next));
  EXPECT_FALSE(mdp.IsAbsorbing(s));
  EXPECT_EQ(next, mdp.CrashedState());
  // One point far from every flight state, so no kernel mistakes it for a flight through the
  // crash position: 100 m beyond the area in each axis.
  EXPECT_DOUBLE_EQ(next[0], 125.0);
  EXPECT_DOUBLE_EQ(next[2], 109.0);
  EXPECT_DOUBLE_EQ(mdp.Reward(next, 0), 0.0);
  EXPECT_EQ(mdp.Step(next, 3, rng), next);
  // A rate beyond 3 rad/s fails too.
  State spin = mdp.Reset(rng);
  spin[11] = 3.5;
  EXPECT_TRUE(IsCrashed(mdp.Step(spin, 0, rng)));
}

// Flying north (set-point 3 m/s) from the launch point leaves the ±25 m area after about 12 s
// (measured: 60 decisions, so about 25 m in 12 s with the PID reset at every decision): the rollout
// records the flight, the crash, one transition out of the crashed state, and stops (61 of the
// 100); its return is the recorded rewards' discounted sum.
TEST(QuadNavigation, RolloutStopsAfterOneTransitionOutOfTheCrash) {
  QuadNavigationOptions o;
  o.quad.noise = false;
  const QuadNavigation mdp(o);
  const int north = NavigationOracle(mdp).Nearest(Eigen::Vector3d(3, 0, 0));
  Rng rng(1);
  Dataset data(13);
  const RolloutResult r = Rollout(mdp, ConstantPolicy(north), 0.0, 100, 0.99, rng, &data);
  const int n = data.size();
  ASSERT_GT(n, 40);
  ASSERT_LT(n, 80);
  EXPECT_FALSE(mdp.IsAbsorbing(data.state(n - 2)));
  EXPECT_TRUE(mdp.IsAbsorbing(data.next_state(n - 2)));
  EXPECT_EQ(data.state(n - 1), mdp.CrashedState());
  EXPECT_EQ(data.next_state(n - 1), mdp.CrashedState());
  EXPECT_EQ(data.rewards()[n - 1], 0.0);
  double expected = 0.0;
  for (int i = 0; i < n; ++i) expected += std::pow(0.99, i) * data.rewards()[i];
  EXPECT_NEAR(r.discounted_return, expected, 1e-12);
}

TEST(QuadNavigation, ScriptedOracleReachesTheNearOptimalLine) {
  for (bool noise : {false, true}) {
    QuadNavigationOptions o;
    o.quad.noise = noise;
    const QuadNavigation mdp(o);
    Rng rng(3);
    const EvaluationResult e =
        EvaluatePolicy(mdp, NavigationOracle(mdp), noise ? 10 : 1, 100, 0.99, rng);
    std::printf("navigation oracle, noise %s: return %.2f (sd %.2f)\n", noise ? "on" : "off",
                e.mean_return, e.std_return);
    EXPECT_GE(e.mean_return, 45.0);
  }
}

TEST(QuadHolding, ScriptedOracleReachesTheNearOptimalLine) {
  for (bool noise : {false, true}) {
    QuadHoldingOptions o;
    o.quad.noise = noise;
    const QuadHolding mdp(o);
    Rng rng(3);
    const EvaluationResult e =
        EvaluatePolicy(mdp, HoldingOracle(mdp), noise ? 10 : 1, 100, 0.99, rng);
    std::printf("holding oracle, noise %s: return %.2f (sd %.2f; max Σγ^t = %.2f)\n",
                noise ? "on" : "off", e.mean_return, e.std_return,
                (1 - std::pow(0.99, 100)) / 0.01);
    EXPECT_GE(e.mean_return, 60.0);
  }
}

TEST(QuadRegistry, BothTasksByNameAndBadOptionsGiveOneClearLine) {
  std::string error;
  Params p;
  p.Set("action_repeat", 5.0);
  p.Set("turbulence_w20", 1.0);
  auto nav = MakeMdp("quad_navigation", true, p, &error);
  ASSERT_TRUE(nav) << error;
  EXPECT_EQ(nav->Name(), "quad_navigation");
  auto hold = MakeMdp("quad_holding", false, Params(), &error);
  ASSERT_TRUE(hold) << error;
  EXPECT_EQ(hold->NumActions(), 169);
  Params bad;
  bad.Set("action_repeat", 0.0);
  EXPECT_FALSE(MakeMdp("quad_holding", true, bad, &error));
  EXPECT_EQ(error, "mdp.action_repeat must be >= 1, got 0");
  Params wind;
  wind.Set("mean_wind_w20", -1.0);
  EXPECT_FALSE(MakeMdp("quad_navigation", true, wind, &error));
  EXPECT_EQ(error, "mdp.mean_wind_w20 must be >= 0, got -1");
  Params typo;
  typo.Set("sped", 2.0);
  EXPECT_FALSE(MakeMdp("quad_navigation", true, typo, &error));
  EXPECT_EQ(error.rfind("unknown key 'mdp.sped' for quad_navigation (known: ", 0), 0u) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos);
}

}  // namespace
}  // namespace cmerl
