#include "algorithms/models/cme/growing_weights.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "algorithms/models/cme/cme.h"
#include "data/mdps/cart_pole.h"
#include "data/rollout.h"

namespace cmerl {
namespace {

// Cart-pole data: ε-greedy constant policies, one rollout of `steps` per block.
Dataset CartPoleData(const CartPole& mdp, int blocks, int steps, Rng& rng) {
  Dataset data(2);
  for (int b = 0; b < blocks; ++b) Rollout(mdp, ConstantPolicy(b % 3), 0.5, steps, 0.99, rng, &data);
  return data;
}

// What the append tests grow a system over, 30 rows at a time: `blocks` cart-pole rollouts of
// 30 steps (seed 11), with σ_SA and λ as the CV picks them (0.4; λ = 1e-5 at n = 30: κ = 3e-4).
struct CartPoleAppends {
  explicit CartPoleAppends(int blocks) {
    Rng rng(11);
    data = CartPoleData(mdp, blocks, 30, rng);
    X = data.StateActions(mdp);
    S1 = data.NextStates();
  }
  const CartPole mdp{CartPoleOptions{}};
  Dataset data;
  RowMatrix X, S1;  // state-actions and successor states
  const GaussianKernel kernel{Eigen::VectorXd{{1, 0.25, 1e-4}}, 0.4};
  const double ridge = 30 * 1e-5;

  // One append: the system grows to X's first n rows (from n − 30; none at n = 30), the
  // factored weights are prepared for it (with `all_actions`), and the weights are refreshed
  // for the first n successor states under each action, which it returns.
  std::vector<RowMatrix> GrowAndRefresh(int n, KernelSystem* system, GrowingWeights* growing,
                                        ActionFactoredWeights* all_actions) const {
    std::string error;
    if (n > 30) {
      EXPECT_TRUE(growing->Append(system, kernel, X.topRows(n - 30), X.middleRows(n - 30, 30),
                                  ridge, &error)) << error;
    }
    if (all_actions) {
      const std::vector<int> actions(data.actions().begin(), data.actions().begin() + n);
      EXPECT_TRUE(all_actions->Prepare(mdp, *system, kernel, data.States().topRows(n), actions));
    }
    std::vector<RowMatrix> queries;
    for (int a = 0; a < 3; ++a) queries.push_back(StateActionRows(mdp, S1.topRows(n), a));
    const RowMatrix states = S1.topRows(n);
    EXPECT_TRUE(growing->Refresh(*system, queries, all_actions, &states));
    return queries;
  }
};

class GrowingWeightsTest : public ::testing::TestWithParam<KernelSystemType> {};

// The block update over many appends against K + κI assembled and factored from scratch: the
// worst relative error of the cached weights, and of the backend's own solve (*worst_own).
// Bandwidth and ridge as the CV picks them on cart-pole (σ_SA 0.4, λ = 1e-5 at n = 30: κ =
// 3e-4), 19 appends of 30 rows. With `factored` (schur only), the new columns come from the
// action-factored weights, prepared for each grown system as the CME does.
double WorstOverAppends(KernelSystemType type, bool factored, double* worst_own) {
  const CartPoleAppends c(20);
  const RowMatrix& X = c.X;
  const GaussianKernel& kernel = c.kernel;
  const double ridge = c.ridge;
  auto system = CreateKernelSystem(type);
  std::string error;
  EXPECT_TRUE(system->FactorKernel(kernel, X.topRows(30), ridge, &error)) << error;
  GrowingWeights growing(1LL << 26);
  ActionFactoredWeights all_actions;
  double worst = 0.0;  // the update's error
  *worst_own = 0.0;
  for (int n = 30; n <= X.rows(); n += 30) {
    const std::vector<RowMatrix> queries =
        c.GrowAndRefresh(n, system.get(), &growing, factored ? &all_actions : nullptr);
    EXPECT_EQ(growing.updated_columns(), n - 30);  // every old column updated, none re-solved
    // The reference: K + κI assembled and factored from scratch (dense LLT).
    RowMatrix K;
    GramMatrix(kernel, X.topRows(n), X.topRows(n), &K);
    Eigen::MatrixXd A = K;
    A.diagonal().array() += ridge;
    const Eigen::LLT<Eigen::MatrixXd> llt(A);
    for (int a = 0; a < 3; ++a) {
      RowMatrix k;
      GramMatrix(kernel, X.topRows(n), queries[a], &k);
      const Eigen::MatrixXd truth = llt.solve(Eigen::MatrixXd(k));
      Eigen::MatrixXd own;
      system->SolveKernel(queries[a], &own);
      const Eigen::MatrixXd got = growing.Weights(a);
      EXPECT_EQ(got.rows(), n);
      EXPECT_EQ(got.cols(), n);
      if (got.rows() != n || got.cols() != n) return 1.0;
      worst = std::max(worst, (got - truth).norm() / truth.norm());
      *worst_own = std::max(*worst_own, (own - truth).norm() / truth.norm());
    }
  }
  EXPECT_EQ(X.rows(), 600);
  return worst;
}

// The schur backend's grown inverse is itself off by ~1e-9 after the appends, and E = A⁻¹B
// inherits it: the bound is 1e-10 beyond the backend's own solve's error.
TEST_P(GrowingWeightsTest, UpdatedWeightsEqualAFreshSolveOverManyAppends) {
  double worst_own = 0.0;
  const double worst = WorstOverAppends(GetParam(), false, &worst_own);
  EXPECT_LT(worst, 1e-10 + worst_own) << ToString(GetParam());
  char text[64];
  std::snprintf(text, sizeof text, "%.3g (the backend's own solve: %.3g)", worst, worst_own);
  RecordProperty("worst_relative_error", text);
}

// The new columns from the action-factored weights (the CME-Schur default), to the same bound.
TEST(GrowingWeights, FactoredNewColumnsEqualAFreshSolveOverManyAppends) {
  double worst_own = 0.0;
  const double worst = WorstOverAppends(KernelSystemType::kSchur, true, &worst_own);
  EXPECT_LT(worst, 1e-10 + worst_own);
  std::printf("factored: worst %.3g, the backend's own solve %.3g\n", worst, worst_own);
}

// The capacity hint (Reserve, before the first fit) allocates the weights once, at the final
// size, and changes no bit: the same appends with and without it give identical weights and
// identical solves of the system. Without it the weights' buffer is regrown (the check sees it).
TEST_P(GrowingWeightsTest, ReservedBuffersAreNotRegrownAndChangeNoBit) {
  const CartPoleAppends c(10);
  const bool factored = GetParam() == KernelSystemType::kSchur;
  struct Run {
    std::vector<Eigen::MatrixXd> weights;
    Eigen::MatrixXd solve;
    bool regrown = false;
  };
  const auto run = [&](bool reserve) {
    Run out;
    auto system = CreateKernelSystem(GetParam());
    GrowingWeights growing(1LL << 26);
    ActionFactoredWeights all_actions;
    const auto final_n = static_cast<int>(c.X.rows());
    if (reserve) {
      system->Reserve(final_n);
      growing.Reserve(final_n, final_n, 3);
    }
    std::string error;
    EXPECT_TRUE(system->FactorKernel(c.kernel, c.X.topRows(30), c.ridge, &error)) << error;
    const double* first = nullptr;
    std::vector<RowMatrix> queries;
    for (int n = 30; n <= final_n; n += 30) {
      queries = c.GrowAndRefresh(n, system.get(), &growing, factored ? &all_actions : nullptr);
      if (first == nullptr) first = growing.Weights(0).data();
      out.regrown = out.regrown || growing.Weights(0).data() != first;
    }
    for (int a = 0; a < 3; ++a) out.weights.push_back(growing.Weights(a));
    system->SolveKernel(queries[0], &out.solve);
    return out;
  };
  const Run plain = run(false), reserved = run(true);
  EXPECT_TRUE(plain.regrown);
  EXPECT_FALSE(reserved.regrown);
  for (int a = 0; a < 3; ++a) EXPECT_TRUE(plain.weights[a] == reserved.weights[a]) << "action " << a;
  EXPECT_TRUE(plain.solve == reserved.solve);
}

// Nothing is cached beyond the budget; the caller then solves from scratch.
TEST_P(GrowingWeightsTest, DeclinesBeyondItsMemoryBudget) {
  const CartPole mdp{CartPoleOptions{}};
  Rng rng(2);
  const Dataset data = CartPoleData(mdp, 2, 40, rng);
  auto system = CreateKernelSystem(GetParam());
  std::string error;
  ASSERT_TRUE(system->FactorKernel({Eigen::VectorXd{{1, 0.25, 1e-4}}, 0.5},
                                   data.StateActions(mdp), 1e-3, &error));
  std::vector<RowMatrix> queries(3, StateActionRows(mdp, data.NextStates(), 0));
  GrowingWeights small(80LL * 80 * 4 - 1), enough(80LL * 80 * 4);
  EXPECT_FALSE(small.Refresh(*system, queries));
  EXPECT_TRUE(enough.Refresh(*system, queries));
}

// Through the model: CME-Schur-L1ProjSparse's contracted weights with the update equal those
// solved from scratch each fit, across a relearn (fit 3) that must drop the cache.
TEST_P(GrowingWeightsTest, CmeSchurWeightsMatchTheSolvedOnes) {
  const CartPole mdp{CartPoleOptions{}};
  CmeOptions o;
  o.kernel.state_action_scaling = Eigen::VectorXd{{1, 0.25, 1e-4}};
  o.kernel.state_scaling = Eigen::VectorXd{{1, 0.25}};
  o.system.type = GetParam();
  o.incremental = true;
  o.relearn.at = {1, 3};
  o.cv.bandwidth_count = 3;
  o.cv.lambda_count = 4;
  o.contraction = Contraction::kL1Projection;
  CmeOptions solved_options = o;
  solved_options.incremental_weights = false;
  CmeModel updated(mdp, "cme_schur_l1proj", o), solved(mdp, "cme_schur_l1proj", solved_options);
  Rng data_rng(5), rng_a(9), rng_b(9);
  Dataset data(2);
  std::string error;
  for (int fit = 1; fit <= 6; ++fit) {
    Rollout(mdp, ConstantPolicy(fit % 3), 0.5, 50, 0.99, data_rng, &data);
    FitSummary sa, sb;
    ASSERT_TRUE(updated.Fit(data, rng_a, &sa, &error)) << error;
    ASSERT_TRUE(solved.Fit(data, rng_b, &sb, &error)) << error;
    ASSERT_EQ(updated.bandwidth(), solved.bandwidth());
    const auto wa = updated.WeightsAllActions(updated.Support(), 3, nullptr);
    const auto wb = solved.WeightsAllActions(solved.Support(), 3, nullptr);
    // Fits 2, 4, 5 and 6 extend the last one: all but the 50 new columns per action are updated.
    const bool extends = fit != 1 && fit != 3;
    EXPECT_EQ(updated.updated_weight_columns(), extends ? data.size() - 50 : 0) << fit;
    EXPECT_EQ(solved.updated_weight_columns(), 0);
    for (int a = 0; a < 3; ++a) {
      const RowMatrix da = wa[a].sparse().toDense(), db = wb[a].sparse().toDense();
      EXPECT_LT((da - db).cwiseAbs().maxCoeff(), 1e-9) << "fit " << fit << " action " << a;
      for (Eigen::Index i = 0; i < da.rows(); ++i) EXPECT_LE(da.row(i).lpNorm<1>(), 1 + 1e-12);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ExactBackends, GrowingWeightsTest,
                         ::testing::Values(KernelSystemType::kEigen, KernelSystemType::kLapack,
                                           KernelSystemType::kSchur),
                         [](const auto& info) { return ToString(info.param); });

}  // namespace
}  // namespace cmerl
