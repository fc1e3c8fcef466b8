#include "backends/l1_projection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "backends/base/random.h"

namespace cmerl {
namespace {

// Duchi et al. (2008), Fig. 1: sort |y| descending, ρ = max{j : μⱼ − (Σ_{r≤j} μᵣ − z)/j > 0},
// θ = (Σ_{r≤ρ} μᵣ − z)/ρ, x = sign(y) max(|y| − θ, 0).
Eigen::VectorXd SortReference(const Eigen::VectorXd& y, double z) {
  if (y.lpNorm<1>() <= z) return y;
  std::vector<double> mu(y.size());
  for (Eigen::Index i = 0; i < y.size(); ++i) mu[i] = std::abs(y[i]);
  std::sort(mu.begin(), mu.end(), std::greater<>());
  double cumulative = 0.0, theta = 0.0;
  for (size_t j = 0; j < mu.size(); ++j) {
    cumulative += mu[j];
    const double t = (cumulative - z) / (j + 1);
    if (mu[j] - t > 0) theta = t;
  }
  Eigen::VectorXd x(y.size());
  for (Eigen::Index i = 0; i < y.size(); ++i)
    x[i] = std::copysign(std::max(std::abs(y[i]) - theta, 0.0), y[i]);
  return x;
}

void ExpectMatchesReference(const Eigen::VectorXd& y, double z) {
  Eigen::VectorXd x = y;
  ProjectOntoL1Ball(z, x);
  const Eigen::VectorXd ref = SortReference(y, z);
  EXPECT_LT((x - ref).lpNorm<Eigen::Infinity>(), 1e-12 * std::max(1.0, y.lpNorm<Eigen::Infinity>()));
  EXPECT_LE(x.lpNorm<1>(), z * (1 + 1e-12));
  if (y.lpNorm<1>() > z) {
    EXPECT_NEAR(x.lpNorm<1>(), z, 1e-10 * z);
  }
}

TEST(L1Projection, MatchesTheSortReferenceOnRandomVectors) {
  Rng rng(42);
  for (int trial = 0; trial < 500; ++trial) {
    const int n = UniformInt(rng, 1, 300);
    Eigen::VectorXd y(n);
    const double scale = std::exp(Uniform(rng, -3, 3));
    for (int i = 0; i < n; ++i) y[i] = scale * StandardNormal(rng);
    ExpectMatchesReference(y, Uniform(rng, 0.05, 3.0));
  }
}

// Like a CME's raw weights: thousands of entries, mostly small, a few large, ‖y‖₁ ≫ z, so a
// few dozen survive; and geometric spacings, where each of Michelot's passes drops few entries.
TEST(L1Projection, MatchesTheSortReferenceOnLongHeavyTailedVectors) {
  Rng rng(3);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = UniformInt(rng, 500, 4000);
    Eigen::VectorXd y(n);
    for (int i = 0; i < n; ++i) y[i] = StandardNormal(rng) * std::exp(3.0 * StandardNormal(rng)) / n;
    ExpectMatchesReference(y, Uniform(rng, 0.1, 1.0) * y.lpNorm<1>());
    ExpectMatchesReference(y, 1.0);
  }
  Eigen::VectorXd geometric(200);
  for (int i = 0; i < 200; ++i) geometric[i] = std::pow(0.97, i) * (i % 2 ? -1 : 1);
  ExpectMatchesReference(geometric, 1.0);
  ExpectMatchesReference(geometric.reverse(), 5.0);
}

// τ's bits follow from the entries alone, not from where they lie in memory (the CME
// contracts columns of matrices at every offset).
TEST(L1Projection, ThresholdDoesNotDependOnTheAddress) {
  Rng rng(11);
  Eigen::VectorXd y(1001);
  for (Eigen::Index i = 0; i < y.size(); ++i) y[i] = StandardNormal(rng) / 50.0;
  const double tau = L1BallThreshold(y, 1.0);
  EXPECT_GT(tau, 0.0);
  Eigen::VectorXd buffer(y.size() + 8);
  for (int offset = 1; offset < 8; ++offset) {
    buffer.segment(offset, y.size()) = y;
    EXPECT_EQ(L1BallThreshold(buffer.segment(offset, y.size()), 1.0), tau) << "offset " << offset;
  }
}

TEST(L1Projection, TiesZerosAndSingleEntries) {
  ExpectMatchesReference(Eigen::VectorXd::Constant(7, 0.5), 1.0);             // all tied
  ExpectMatchesReference((Eigen::VectorXd(6) << 1, -1, 1, -1, 0, 0).finished(), 1.0);
  ExpectMatchesReference((Eigen::VectorXd(5) << 0, 0, 3, 0, 0).finished(), 1.0);  // one spike
  ExpectMatchesReference((Eigen::VectorXd(1) << -4.0).finished(), 1.0);
  ExpectMatchesReference((Eigen::VectorXd(4) << 2, 2, 2, 1e-17).finished(), 1.0);
  // A radius below the tied entries' rounding (z/n < ulp(0.1)/2): τ rounds to the entries, so
  // the result is all zeros, within z of the exact one in ‖·‖₁, not y left outside the ball.
  for (const double z : {1e-17, 1e-20}) {
    Eigen::VectorXd tied = Eigen::VectorXd::Constant(1001, 0.1);
    ProjectOntoL1Ball(z, tied);
    EXPECT_LE(tied.lpNorm<1>(), 2 * z) << z;
  }
  Eigen::VectorXd one_hot = Eigen::VectorXd::Zero(5);
  one_hot[2] = -3;
  ProjectOntoL1Ball(1.0, one_hot);
  EXPECT_EQ(one_hot, (Eigen::VectorXd(5) << 0, 0, -1, 0, 0).finished());
}

TEST(L1Projection, VectorsInsideTheBallAreUnchanged) {
  Eigen::VectorXd y(3);
  y << 0.2, -0.3, 0.1;
  Eigen::VectorXd x = y;
  ProjectOntoL1Ball(1.0, x);
  EXPECT_EQ(x, y);
  Eigen::VectorXd zero = Eigen::VectorXd::Zero(4);
  ProjectOntoL1Ball(1.0, zero);
  EXPECT_EQ(zero, Eigen::VectorXd::Zero(4));
}

TEST(L1Projection, ProjectionIsOptimal) {
  // KKT: every kept entry moves by exactly τ toward zero, every zeroed one had |y| ≤ τ.
  Rng rng(7);
  Eigen::VectorXd y(50);
  for (int i = 0; i < 50; ++i) y[i] = StandardNormal(rng);
  const double tau = L1BallThreshold(y, 1.0);
  Eigen::VectorXd x = y;
  ProjectOntoL1Ball(1.0, x);
  for (int i = 0; i < 50; ++i) {
    if (x[i] != 0.0) {
      EXPECT_NEAR(std::abs(y[i]) - std::abs(x[i]), tau, 1e-12);
    } else {
      EXPECT_LE(std::abs(y[i]), tau + 1e-12);
    }
  }
}

TEST(ProjectOrNormaliseL1, TheThesissContractionStep) {
  Eigen::VectorXd inside(3);
  inside << 0.2, -0.2, 0.1;  // ‖·‖₁ = 0.5 → normalised
  ProjectOrNormaliseL1(inside);
  EXPECT_NEAR(inside.lpNorm<1>(), 1.0, 1e-15);
  EXPECT_NEAR(inside[0], 0.4, 1e-15);
  Eigen::VectorXd outside(3);
  outside << 2.0, 1.5, -0.1;  // (2 − τ) + (1.5 − τ) = 1 ⇒ τ = 1.25 > 0.1
  ProjectOrNormaliseL1(outside);
  EXPECT_NEAR(outside[0], 0.75, 1e-15);
  EXPECT_NEAR(outside[1], 0.25, 1e-15);
  EXPECT_EQ(outside[2], 0.0);
}

// The entry rule against the contraction written out: τ from L1BallThreshold and
// sign(y)·max(|y| − τ, 0) outside the ball, Eigen's y /= ‖y‖₁ inside, and the rule applied in
// place must both give these bits.
TEST(L1Contraction, EqualsTheContractionStepBitForBit) {
  Rng rng(11);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Index n = 1 + trial % 37;
    Eigen::VectorXd y(n);
    for (Eigen::Index i = 0; i < n; ++i) y[i] = normal(rng) * (trial % 3 == 0 ? 0.01 : 1.0);
    if (trial % 17 == 0) y.setZero();
    Eigen::VectorXd expected = y;
    const double norm = y.lpNorm<1>();
    if (norm > 1.0) {
      const double tau = L1BallThreshold(y, 1.0);
      for (Eigen::Index i = 0; i < n; ++i)
        expected[i] = std::abs(y[i]) - tau > 0.0 ? std::copysign(std::abs(y[i]) - tau, y[i]) : 0.0;
    } else if (norm > 0.0) {
      expected /= norm;
    }
    const L1Contraction contract(y);
    Eigen::VectorXd in_place = y;
    ProjectOrNormaliseL1(in_place);
    for (Eigen::Index i = 0; i < n; ++i) {
      EXPECT_EQ(contract(y[i]), expected[i]) << "trial " << trial << " entry " << i;
      EXPECT_EQ(in_place[i], expected[i]) << "trial " << trial << " entry " << i;
    }
  }
}

}  // namespace
}  // namespace cmerl
