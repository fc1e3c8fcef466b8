#include "algorithms/planning/finite_mdp.h"

#include <gtest/gtest.h>

#include <cmath>

#include "backends/base/random.h"

namespace cmerl {
namespace {

// A random MDP: dense row-stochastic transitions, rewards in [0, 1].
FiniteMdp RandomMdp(int states, int actions, double gamma, std::uint64_t seed, bool sparse) {
  Rng rng(seed);
  FiniteMdp m;
  m.gamma = gamma;
  m.rewards.resize(states, actions);
  for (int s = 0; s < states; ++s)
    for (int a = 0; a < actions; ++a) m.rewards(s, a) = Uniform(rng, 0.0, 1.0);
  for (int a = 0; a < actions; ++a) {
    RowMatrix p(states, states);
    for (int s = 0; s < states; ++s) {
      for (int t = 0; t < states; ++t) p(s, t) = sparse && Uniform(rng, 0, 1) < 0.7 ? 0.0 : Uniform(rng, 0, 1);
      p(s, (s + 1) % states) += 0.1;  // no empty rows
      p.row(s) /= p.row(s).sum();
    }
    if (sparse) {
      m.transitions.emplace_back(SparseRowMatrix(p.sparseView()));
    } else {
      m.transitions.emplace_back(std::move(p));
    }
  }
  return m;
}

// Two states, one action each way: 0 → 1 with reward 1, 1 → 0 with reward 0.
// Closed form: v0 = 1 + γ v1, v1 = γ v0 ⇒ v0 = 1/(1 − γ²), v1 = γ/(1 − γ²).
FiniteMdp Alternating(double gamma) {
  FiniteMdp m;
  m.gamma = gamma;
  m.rewards = Eigen::MatrixXd::Zero(2, 1);
  m.rewards(0, 0) = 1.0;
  RowMatrix p(2, 2);
  p << 0, 1, 1, 0;
  m.transitions.emplace_back(std::move(p));
  return m;
}

TEST(FiniteMdp, EvaluationMatchesTheClosedForm) {
  const double g = 0.9;
  const FiniteMdp m = Alternating(g);
  const FinitePolicy pi{0, 0};
  for (auto mode : {EvaluationMode::kDirect, EvaluationMode::kTolerance, EvaluationMode::kKrylov}) {
    EvaluationOptions o;
    o.mode = mode;
    o.tolerance = 1e-13;
    Eigen::VectorXd v;
    const auto summary = EvaluatePolicy(m, pi, o, &v);
    EXPECT_NEAR(v[0], 1.0 / (1 - g * g), 1e-11) << ToString(mode);
    EXPECT_NEAR(v[1], g / (1 - g * g), 1e-11) << ToString(mode);
    EXPECT_LE(summary.residual, 1e-12);
  }
}

// The direct solve on sparse storage: near-dense rows (a CSR matrix with every entry set) go to
// dense LU, truly sparse rows to sparse LU; both against closed forms.
// Uniform rows: P = 11ᵀ/n ⇒ v = r + γ/(1 − γ)·mean(r)·1.
TEST(FiniteMdp, DirectSolveOfDenseRowsInSparseStorage) {
  const int n = 300;
  const double g = 0.99;
  FiniteMdp m;
  m.gamma = g;
  m.rewards.resize(n, 1);
  for (int s = 0; s < n; ++s) m.rewards(s, 0) = std::sin(0.1 * s) + 1.0;
  m.transitions.emplace_back(SparseRowMatrix(RowMatrix::Constant(n, n, 1.0 / n).sparseView()));
  EvaluationOptions o;
  o.mode = EvaluationMode::kDirect;
  Eigen::VectorXd v;
  const auto summary = EvaluatePolicy(m, FinitePolicy(n, 0), o, &v);
  const Eigen::VectorXd r = m.rewards.col(0);
  const Eigen::VectorXd expected = r.array() + g / (1 - g) * r.mean();
  EXPECT_LT((v - expected).lpNorm<Eigen::Infinity>(), 1e-10);
  EXPECT_EQ(summary.sweeps, 0);
  EXPECT_LE(summary.residual, 1e-10);
}

// Four successors ahead on a ring, each 1/8 (mass 0.5): every state is alike, so
// v = 1 / (1 − 0.99·0.5). Density 0.2%: the sparse LU path.
TEST(FiniteMdp, DirectSolveOfSparseRows) {
  const int n = 2000;
  FiniteMdp m;
  m.gamma = 0.99;
  m.rewards = Eigen::MatrixXd::Ones(n, 1);
  std::vector<Eigen::Triplet<double>> t;
  for (int s = 0; s < n; ++s)
    for (int k = 1; k <= 4; ++k) t.emplace_back(s, (s + k) % n, 0.125);
  SparseRowMatrix p(n, n);
  p.setFromTriplets(t.begin(), t.end());
  m.transitions.emplace_back(std::move(p));
  EvaluationOptions o;
  o.mode = EvaluationMode::kDirect;
  Eigen::VectorXd v;
  EvaluatePolicy(m, FinitePolicy(n, 0), o, &v);
  EXPECT_LT((v.array() - 1.0 / (1 - 0.495)).abs().maxCoeff(), 1e-12);
}

// A KS-like pseudo-MDP: each row a few dozen successors near the state on a ring, γ = 0.99
// (the sweeps' slow case: ~690 sweeps per decade of residual).
FiniteMdp LocalRing(int n, std::uint64_t seed) {
  Rng rng(seed);
  FiniteMdp m;
  m.gamma = 0.99;
  m.rewards.resize(n, 1);
  std::vector<Eigen::Triplet<double>> t;
  for (int s = 0; s < n; ++s) {
    m.rewards(s, 0) = std::sin(0.01 * s) + Uniform(rng, 0.0, 0.1);
    std::vector<double> w(40);
    double total = 0.0;
    for (double& x : w) total += x = Uniform(rng, 0.0, 1.0);
    for (int k = 0; k < 40; ++k) t.emplace_back(s, (s + 3 * k + n - 20) % n, w[k] / total);
  }
  SparseRowMatrix p(n, n);
  p.setFromTriplets(t.begin(), t.end());
  m.transitions.emplace_back(std::move(p));
  return m;
}

// The Krylov solve stops on the sweeps' criterion, ‖T^π v − v‖∞ ≤ tolerance, checked here on
// an independently computed residual; the error bound it implies, tolerance/(1 − γ), holds
// against the direct solve; and it needs far fewer passes over P^π than the sweeps.
TEST(FiniteMdp, KrylovEvaluationMeetsTheSweepsCriterionInFewerProducts) {
  const int n = 1500;
  const FiniteMdp m = LocalRing(n, 3);
  const FinitePolicy pi(n, 0);
  EvaluationOptions direct, sweeps, krylov;
  direct.mode = EvaluationMode::kDirect;
  sweeps.mode = EvaluationMode::kTolerance;
  krylov.mode = EvaluationMode::kKrylov;
  sweeps.tolerance = krylov.tolerance = 1e-8;
  Eigen::VectorXd exact, v_sweeps, v_krylov;
  EvaluatePolicy(m, pi, direct, &exact);
  const auto s = EvaluatePolicy(m, pi, sweeps, &v_sweeps);
  const auto k = EvaluatePolicy(m, pi, krylov, &v_krylov);
  EXPECT_LE(k.residual, 1e-8);
  // The same residual computed as (r + γPv) − v instead of r − (v − γPv): values near 100, so a
  // few ulps of 100 apart.
  EXPECT_NEAR(BellmanResidual(m, pi, v_krylov), k.residual, 1e-13);
  EXPECT_LT((v_krylov - exact).lpNorm<Eigen::Infinity>(), 1e-8 / (1 - 0.99));
  EXPECT_LT((v_sweeps - exact).lpNorm<Eigen::Infinity>(), 1e-8 / (1 - 0.99));
  EXPECT_LT(5 * k.sweeps, s.sweeps) << k.sweeps << " products against " << s.sweeps << " sweeps";
  // Warm-started at the answer, it only checks: one product.
  const auto again = EvaluatePolicy(m, pi, krylov, &v_krylov);
  EXPECT_EQ(again.sweeps, 1);
}

// Out of products it stops and reports the residual it reached, as the sweeps do.
TEST(FiniteMdp, KrylovEvaluationReportsTheResidualWhenOutOfProducts) {
  const FiniteMdp m = LocalRing(500, 4);
  EvaluationOptions o;
  o.mode = EvaluationMode::kKrylov;
  o.tolerance = 1e-12;
  o.max_sweeps = 6;
  Eigen::VectorXd v;
  const auto k = EvaluatePolicy(m, FinitePolicy(500, 0), o, &v);
  EXPECT_LE(k.sweeps, 7);
  EXPECT_GT(k.residual, 1e-12);
  EXPECT_NEAR(BellmanResidual(m, FinitePolicy(500, 0), v), k.residual, 1e-12);
}

TEST(FiniteMdp, FixedSweepsFromZeroGiveTheTruncatedSeries) {
  // k sweeps from v = 0 on a one-state MDP with reward 1: v = Σ_{t<k} γᵗ.
  FiniteMdp m;
  m.gamma = 0.99;
  m.rewards = Eigen::MatrixXd::Ones(1, 1);
  m.transitions.emplace_back(RowMatrix::Ones(1, 1));
  EvaluationOptions o;
  o.mode = EvaluationMode::kSweeps;
  o.sweeps = 37;
  Eigen::VectorXd v;
  const auto s = EvaluatePolicy(m, {0}, o, &v);
  EXPECT_EQ(s.sweeps, 37);
  EXPECT_NEAR(v[0], (1 - std::pow(0.99, 37)) / 0.01, 1e-10);
  EXPECT_NEAR(s.residual, std::pow(0.99, 36), 1e-12);
}

TEST(FiniteMdp, ValueIterationPolicyIterationAndDirectSolveAgreeOnRandomMdps) {
  for (bool sparse : {false, true}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const FiniteMdp m = RandomMdp(40, 4, 0.95, seed, sparse);
      const ValueIterationResult vi = ValueIteration(m, 1e-13, 100000);
      PolicyIterationOptions po;
      po.max_improvements = 100;
      po.evaluation.mode = EvaluationMode::kDirect;
      const PolicyIterationResult pi = PolicyIteration(m, po, FinitePolicy(40, 0));
      EXPECT_TRUE(pi.stable);
      EXPECT_EQ(pi.policy, vi.policy) << "seed " << seed;
      // VI stops at a sup-norm change of 1e-13, so it is within γ/(1−γ)·1e-13 of v*.
      EXPECT_LT((pi.values - vi.values).lpNorm<Eigen::Infinity>(), 1e-9);
      // Direct evaluation of the optimal policy reproduces the same values.
      Eigen::VectorXd v;
      EvaluationOptions direct;
      direct.mode = EvaluationMode::kDirect;
      EvaluatePolicy(m, vi.policy, direct, &v);
      EXPECT_LT((v - vi.values).lpNorm<Eigen::Infinity>(), 1e-9);
      // Iterative evaluation to a tolerance agrees with the direct solve.
      EvaluationOptions iterative;
      iterative.tolerance = 1e-12;
      Eigen::VectorXd w;
      EvaluatePolicy(m, vi.policy, iterative, &w);
      EXPECT_LT((w - v).lpNorm<Eigen::Infinity>(), 1e-9);
    }
  }
}

TEST(FiniteMdp, DenseAndSparseStorageGiveTheSameAnswer) {
  const FiniteMdp dense = RandomMdp(30, 3, 0.9, 9, true);  // sparse pattern...
  FiniteMdp as_dense = dense;                                // ...stored dense
  for (auto& p : as_dense.transitions) p = WeightMatrix(RowMatrix(p.sparse()));
  const auto a = ValueIteration(dense, 1e-12, 10000);
  const auto b = ValueIteration(as_dense, 1e-12, 10000);
  EXPECT_EQ(a.policy, b.policy);
  EXPECT_LT((a.values - b.values).lpNorm<Eigen::Infinity>(), 1e-12);
}

TEST(FiniteMdp, PolicyIterationImprovesMonotonically) {
  const FiniteMdp m = RandomMdp(25, 3, 0.97, 4, false);
  FinitePolicy pi(25, 0);
  Eigen::VectorXd prev;
  EvaluationOptions direct;
  direct.mode = EvaluationMode::kDirect;
  EvaluatePolicy(m, pi, direct, &prev);
  for (int i = 0; i < 10; ++i) {
    pi = GreedyPolicy(m, prev);
    Eigen::VectorXd v;
    EvaluatePolicy(m, pi, direct, &v);
    EXPECT_GE((v - prev).minCoeff(), -1e-10);  // Alg 4's improvement theorem
    prev = v;
  }
}

TEST(FiniteMdp, FiniteHorizonValuesOfAChain) {
  // One state, two actions with rewards 0.2 and 0.7: V_H = 0.7 (1 − γ^H)/(1 − γ).
  FiniteMdp m;
  m.gamma = 0.9;
  m.rewards.resize(1, 2);
  m.rewards << 0.2, 0.7;
  m.transitions.emplace_back(RowMatrix::Ones(1, 1));
  m.transitions.emplace_back(RowMatrix::Ones(1, 1));
  EXPECT_NEAR(FiniteHorizonValues(m, 10)[0], 0.7 * (1 - std::pow(0.9, 10)) / 0.1, 1e-12);
}

TEST(FiniteMdp, OptionsValidation) {
  std::string error;
  EvaluationOptions o;
  o.tolerance = 0.0;
  EXPECT_FALSE(o.IsValid(&error));
  PolicyIterationOptions p;
  p.max_improvements = 0;
  EXPECT_FALSE(p.IsValid(&error));
  FiniteMdp m = Alternating(1.0);
  EXPECT_FALSE(m.IsValid(&error));
  EXPECT_NE(error.find("gamma"), std::string::npos);
  EvaluationMode mode;
  EXPECT_TRUE(FromString("direct", &mode));
  EXPECT_EQ(mode, EvaluationMode::kDirect);
  EXPECT_TRUE(FromString("krylov", &mode));
  EXPECT_EQ(mode, EvaluationMode::kKrylov);
  EXPECT_FALSE(FromString("exact", &mode));
}

// The floor is ε·max|R|/(1 − γ): here max|R| = 1 and γ = 0.99, so 2.2e-14.
TEST(FiniteMdp, AToleranceBelowTheRoundingFloorIsOneLine) {
  FiniteMdp m = RandomMdp(6, 2, 0.99, 3, false);
  m.rewards.setConstant(0.5);
  m.rewards(2, 1) = -1.0;
  EvaluationOptions o;
  o.mode = EvaluationMode::kTolerance;
  std::string error;
  o.tolerance = 1e-6;
  EXPECT_TRUE(CheckToleranceIsReachable(m, o, &error));
  o.tolerance = 1e-15;
  EXPECT_FALSE(CheckToleranceIsReachable(m, o, &error));
  EXPECT_NE(error.find("planner.tolerance=1e-15 is below the rounding floor 2.22e-14"),
            std::string::npos)
      << error;
  EXPECT_EQ(error.find('\n'), std::string::npos);
  o.mode = EvaluationMode::kSweeps;  // a fixed number of sweeps has no tolerance to meet
  EXPECT_TRUE(CheckToleranceIsReachable(m, o, &error));
}

}  // namespace
}  // namespace cmerl
