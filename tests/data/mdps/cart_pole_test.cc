#include "data/mdps/cart_pole.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cmerl {
namespace {

CartPole Deterministic() {
  CartPoleOptions o;
  o.noise = false;
  return CartPole(o);
}

TEST(CartPole, StepMatchesTheEquationsByHand) {
  CartPole mdp = Deterministic();
  Rng rng(1);
  // θ = 0.5, θ̇ = 1, u = +50: α = 0.1, mℓα = 0.1;
  // θ̈ = (9.8 sin0.5 − 0.1·1·sin(1)/2 − 0.1 cos0.5·50) / (2/3 − 0.1 cos²0.5).
  const double num = 9.8 * std::sin(0.5) - 0.1 * std::sin(1.0) / 2.0 - 5.0 * std::cos(0.5);
  const double den = 2.0 / 3.0 - 0.1 * std::cos(0.5) * std::cos(0.5);
  const State next = mdp.Step(Eigen::Vector2d(0.5, 1.0), 2, rng);
  EXPECT_NEAR(next[0], 0.5 + 0.1 * 1.0, 1e-15);
  EXPECT_NEAR(next[1], 1.0 + 0.1 * num / den, 1e-14);
  EXPECT_NEAR(CartPole::AngularAcceleration(0.5, 1.0, 50.0), num / den, 1e-14);
}

TEST(CartPole, AngleWrapsToMinusPiPi) {
  EXPECT_DOUBLE_EQ(WrapAngle(M_PI), M_PI);
  EXPECT_DOUBLE_EQ(WrapAngle(-M_PI), M_PI);
  EXPECT_NEAR(WrapAngle(3 * M_PI / 2), -M_PI / 2, 1e-15);
  EXPECT_NEAR(WrapAngle(-7.0), -7.0 + 2 * M_PI, 1e-15);
  CartPole mdp = Deterministic();
  Rng rng(1);
  const State next = mdp.Step(Eigen::Vector2d(3.1, 1.0), 1, rng);  // 3.1 + 0.1 > π
  EXPECT_NEAR(next[0], 3.2 - 2 * M_PI, 1e-14);
}

TEST(CartPole, ReleasedNearUprightWithNoForceFalls) {
  CartPole mdp = Deterministic();
  Rng rng(1);
  State s = Eigen::Vector2d(0.01, 0.0);
  double prev = s[0];
  int t = 0;
  for (; t < 100 && std::abs(s[0]) < M_PI / 2; ++t) {
    s = mdp.Step(s, 1, rng);
    EXPECT_GT(std::abs(s[0]), std::abs(prev) - 1e-15);  // the lean only grows on the way down
    prev = s[0];
  }
  EXPECT_LT(t, 60) << "still above horizontal after 6 s";
  EXPECT_LT(mdp.Reward(s, 1), 0.5 + 1e-12);
}

TEST(CartPole, HangingAtRestStays) {
  CartPole mdp = Deterministic();
  Rng rng(1);
  State s = Eigen::Vector2d(M_PI, 0.0);
  for (int t = 0; t < 100; ++t) s = mdp.Step(s, 1, rng);
  EXPECT_NEAR(std::abs(s[0]), M_PI, 1e-10);
  EXPECT_NEAR(s[1], 0.0, 1e-10);
  EXPECT_NEAR(mdp.Reward(s, 1), 0.0, 1e-15);
}

TEST(CartPole, RewardAtKnownStates) {
  CartPole mdp = Deterministic();
  EXPECT_DOUBLE_EQ(mdp.Reward(Eigen::Vector2d(0.0, 3.0), 0), 1.0);
  EXPECT_NEAR(mdp.Reward(Eigen::Vector2d(M_PI / 2, 0.0), 1), 0.5, 1e-15);
  EXPECT_NEAR(mdp.Reward(Eigen::Vector2d(M_PI / 3, 0.0), 2), 0.75, 1e-15);
}

TEST(CartPole, ForceNoiseIsUniformWithTheStatedMoments) {
  CartPoleOptions o;
  o.noise = true;
  CartPole noisy(o);
  Rng rng(3);
  // From θ = 0 at rest, θ̇' = Δt θ̈ = −Δt α u / (4ℓ/3 − αmℓ): linear in u, so the noise in θ̇'
  // is U[−10, 10] scaled by c = Δt α / (4ℓ/3 − αmℓ): mean 0, sd 20 c / √12.
  const double c = 0.1 * 0.1 / (2.0 / 3.0 - 0.1);
  const int n = 100000;
  double sum = 0.0, sq = 0.0, lo = INFINITY, hi = -INFINITY;
  for (int i = 0; i < n; ++i) {
    const double e = noisy.Step(Eigen::Vector2d(0.0, 0.0), 1, rng)[1];
    sum += e;
    sq += e * e;
    lo = std::min(lo, e);
    hi = std::max(hi, e);
  }
  const double mean = sum / n, sd = std::sqrt(sq / n - mean * mean);
  const double expected_sd = 20.0 * c / std::sqrt(12.0);
  EXPECT_NEAR(mean, 0.0, 5 * expected_sd / std::sqrt(n));
  EXPECT_NEAR(sd, expected_sd, 0.01 * expected_sd);
  EXPECT_GE(lo, -10.0 * c - 1e-15);
  EXPECT_LE(hi, 10.0 * c + 1e-15);
}

TEST(CartPole, NoiseOffStartIsHangingAtRest) {
  CartPole mdp = Deterministic();
  Rng rng(5);
  EXPECT_EQ(mdp.Reset(rng), Eigen::Vector2d(M_PI, 0.0));
}

}  // namespace
}  // namespace cmerl
