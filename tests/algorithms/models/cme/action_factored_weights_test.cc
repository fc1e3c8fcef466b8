#include "algorithms/models/cme/action_factored_weights.h"

#include <gtest/gtest.h>

#include "algorithms/models/cme/cme.h"
#include "backends/base/params.h"
#include "data/mdps/registry.h"
#include "data/rollout.h"

namespace cmerl {
namespace {

struct Task {
  std::string mdp;
  Eigen::VectorXd sa_scaling;
  double bandwidth;
};

Task CartPoleTask() { return {"cart_pole", Eigen::VectorXd{{1, 0.25, 1e-4}}, 0.4}; }
Task NavigationTask() {  // 13 state and 3 action coordinates, 81 actions
  Eigen::VectorXd m(16);
  m << 0.2, 0.2, 0.2, 0.01, 0.01, 0.01, 1, 1, 1, 0.01, 0.01, 0.01, 0, 0.01, 0.01, 0.01;
  return {"quad_navigation", m, 0.772226052473};
}

Dataset RandomActionData(const Mdp& mdp, int n, Rng& rng) {
  Dataset all(mdp.StateDim());
  const RewardGreedyPolicy any(mdp);
  while (all.size() < n) RolloutEpisodes(mdp, any, {1.0, 1.0}, 50, 0.99, rng, &all);
  return all.Head(n);
}

class ActionFactoredWeightsTest : public ::testing::TestWithParam<Task> {};

// Every action's weights from the kernel's product structure against each action's kernel
// columns solved by the same (schur) system: the same α up to rounding, 1e-10 relative. The
// ridge is fig3_3_quad_nav's first fit's (κ = 6.7e-5), and navigation's σ_SA too (0.772).
TEST_P(ActionFactoredWeightsTest, EqualEachActionsSolve) {
  const Task task = GetParam();
  std::string error;
  const auto mdp = MakeMdp(task.mdp, true, Params{}, &error);
  ASSERT_TRUE(mdp) << error;
  Rng rng(5);
  const Dataset data = RandomActionData(*mdp, 240, rng);
  const GaussianKernel kernel{task.sa_scaling, task.bandwidth};
  auto system = CreateKernelSystem(KernelSystemType::kSchur);
  ASSERT_TRUE(system->FactorKernel(kernel, data.StateActions(*mdp), 6.71963657257e-05, &error)) << error;
  ActionFactoredWeights factored;
  ASSERT_TRUE(factored.Prepare(*mdp, *system, kernel,
                               RowMatrix(data.StateActions(*mdp).leftCols(mdp->StateDim())),
                               data.actions()));
  const RowMatrix queries = data.NextStates().topRows(17);
  const Eigen::MatrixXd alpha = factored.Solve(queries);
  const int A = mdp->NumActions();
  ASSERT_EQ(alpha.rows(), 240);
  ASSERT_EQ(alpha.cols(), 17 * A);
  double worst = 0.0;
  for (int a = 0; a < A; ++a) {
    Eigen::MatrixXd each;
    system->SolveKernel(StateActionRows(*mdp, queries, a), &each);
    worst = std::max(worst, (alpha.middleCols(a * 17, 17) - each).norm() / each.norm());
  }
  std::printf("%s: worst relative difference %.3g over %d actions\n", task.mdp.c_str(), worst, A);
  EXPECT_LT(worst, 1e-10);
}

INSTANTIATE_TEST_SUITE_P(Tasks, ActionFactoredWeightsTest,
                         ::testing::Values(CartPoleTask(), NavigationTask()),
                         [](const auto& info) { return info.param.mdp; });

// Data of one action only (a constant policy, as greedy data often are early on): the mix runs
// over that action's Y alone, and every action's α still equals its own solve.
TEST(ActionFactoredWeights, DataOfOneActionServeEveryAction) {
  std::string error;
  const auto mdp = MakeMdp("quad_navigation", true, Params{}, &error);
  ASSERT_TRUE(mdp) << error;
  Rng rng(3);
  Dataset data(mdp->StateDim());
  while (data.size() < 120) RolloutEpisodes(*mdp, ConstantPolicy(40), {0.0, 0.0}, 50, 0.99, rng, &data);
  const Dataset head = data.Head(120);
  const Task task = NavigationTask();
  const GaussianKernel kernel{task.sa_scaling, task.bandwidth};
  auto system = CreateKernelSystem(KernelSystemType::kSchur);
  ASSERT_TRUE(system->FactorKernel(kernel, head.StateActions(*mdp), 0.01, &error)) << error;
  ActionFactoredWeights factored;
  ASSERT_TRUE(factored.Prepare(*mdp, *system, kernel,
                               RowMatrix(head.StateActions(*mdp).leftCols(mdp->StateDim())),
                               head.actions()));
  const RowMatrix queries = head.NextStates().topRows(5);
  const Eigen::MatrixXd alpha = factored.Solve(queries);
  for (int a = 0; a < 81; ++a) {
    Eigen::MatrixXd each;
    system->SolveKernel(StateActionRows(*mdp, queries, a), &each);
    EXPECT_LT((alpha.middleCols(a * 5, 5) - each).norm() / each.norm(), 1e-10) << a;
  }
}

// Eᵀk(X, (s, a)) for every action from the product kernel against the Gram matrix of each
// action's state-action queries, with E shorter than the data (the system before an append:
// the missing rows count as zero), to 1e-12 relative.
TEST(ActionFactoredWeights, TransposedProductsEqualEachActionsGramProduct) {
  std::string error;
  const auto mdp = MakeMdp("quad_navigation", true, Params{}, &error);
  ASSERT_TRUE(mdp) << error;
  Rng rng(9);
  const Dataset data = RandomActionData(*mdp, 200, rng);
  const Task task = NavigationTask();
  const GaussianKernel kernel{task.sa_scaling, task.bandwidth};
  auto system = CreateKernelSystem(KernelSystemType::kSchur);
  ASSERT_TRUE(system->FactorKernel(kernel, data.StateActions(*mdp), 1e-3, &error)) << error;
  ActionFactoredWeights factored;
  ASSERT_TRUE(factored.Prepare(*mdp, *system, kernel,
                               RowMatrix(data.StateActions(*mdp).leftCols(mdp->StateDim())),
                               data.actions()));
  const Eigen::MatrixXd E = Eigen::MatrixXd::Random(170, 7);
  const RowMatrix queries = data.NextStates().topRows(9);
  const Eigen::MatrixXd got = factored.TransposedProducts(E, queries);
  ASSERT_EQ(got.rows(), 7);
  ASSERT_EQ(got.cols(), 9 * 81);
  const RowMatrix X = data.StateActions(*mdp).topRows(170);
  double worst = 0.0;
  for (int a = 0; a < 81; ++a) {
    RowMatrix k;
    GramMatrix(kernel, X, StateActionRows(*mdp, queries, a), &k);
    const Eigen::MatrixXd want = E.transpose() * k;
    worst = std::max(worst, (got.middleCols(a * 9, 9) - want).norm() / want.norm());
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(ActionFactoredWeights, NeedsTheExplicitInverse) {
  std::string error;
  const auto mdp = MakeMdp("cart_pole", true, Params{}, &error);
  Rng rng(5);
  const Dataset data = RandomActionData(*mdp, 60, rng);
  const Task task = CartPoleTask();
  const GaussianKernel kernel{task.sa_scaling, task.bandwidth};
  auto system = CreateKernelSystem(KernelSystemType::kLapack);
  ASSERT_TRUE(system->FactorKernel(kernel, data.StateActions(*mdp), 0.01, &error)) << error;
  ActionFactoredWeights factored;
  EXPECT_FALSE(factored.Prepare(*mdp, *system, kernel,
                                RowMatrix(data.StateActions(*mdp).leftCols(2)), data.actions()));
  EXPECT_FALSE(factored.ready());
}

// The CME's WeightsAllActions through the factored path (schur's default), in several chunks of query
// states (a budget of 3 states per chunk), against the lapack backend's per-action solves:
// contracted weights (normalised: dense; L1-projected: CSR) agree to 1e-9 in every row.
TEST(ActionFactoredWeights, TheCmesWeightsAgreeWithTheCholeskyBackendsInChunks) {
  std::string error;
  const auto mdp = MakeMdp("quad_navigation", true, Params{}, &error);
  ASSERT_TRUE(mdp) << error;
  Rng data_rng(7);
  const Dataset data = RandomActionData(*mdp, 150, data_rng);
  const Task task = NavigationTask();
  const RowMatrix queries = data.NextStates().topRows(10);
  for (const Contraction contraction : {Contraction::kNormalise, Contraction::kL1Projection}) {
    std::vector<std::vector<WeightMatrix>> weights;
    for (const KernelSystemType type : {KernelSystemType::kSchur, KernelSystemType::kLapack}) {
      CmeOptions o;
      o.kernel.state_scaling = task.sa_scaling.head(13);
      o.kernel.state_action_scaling = task.sa_scaling;
      o.bandwidth = task.bandwidth;
      o.regulariser = 1e-4;
      o.contraction = contraction;
      o.system.type = type;
      o.max_rhs_doubles = 2 * 150 * 81 * 3;  // the factored path is the default (schur only)
      CmeModel model(*mdp, "cme", o);
      Rng rng(1);
      FitSummary s;
      ASSERT_TRUE(model.Fit(data, rng, &s, &error)) << error;
      weights.push_back(model.WeightsAllActions(queries, 81, nullptr));
    }
    ASSERT_EQ(weights[0].size(), 81u);
    for (int a = 0; a < 81; ++a) {
      ASSERT_EQ(weights[0][a].rows(), 10);
      EXPECT_EQ(weights[0][a].is_sparse(), contraction == Contraction::kL1Projection);
      const auto dense = [](const WeightMatrix& w) -> Eigen::MatrixXd {
        return w.is_sparse() ? Eigen::MatrixXd(w.sparse()) : Eigen::MatrixXd(w.dense());
      };
      EXPECT_LT((dense(weights[0][a]) - dense(weights[1][a])).cwiseAbs().maxCoeff(), 1e-9)
          << "action " << a;
    }
  }
}

// After an append, CME-Schur solves the support's weights afresh through the factored path
// where that is cheaper than the block update (81 actions, n = 600 after 300 new rows), and
// keeps the block update on cart-pole's 3 actions at the same sizes. Either way its weights
// equal the Cholesky backend's own solve, 1e-9 absolute (rows of unit L1 mass).
TEST(ActionFactoredWeights, TheCmeSolvesManyActionsSupportWeightsAfreshWhereThatIsCheaper) {
  for (const Task& task : {NavigationTask(), CartPoleTask()}) {
    std::string error;
    const auto mdp = MakeMdp(task.mdp, true, Params{}, &error);
    ASSERT_TRUE(mdp) << error;
    Rng data_rng(7);
    const Dataset all = RandomActionData(*mdp, 600, data_rng);
    std::vector<std::unique_ptr<CmeModel>> models;
    for (const KernelSystemType type : {KernelSystemType::kSchur, KernelSystemType::kLapack}) {
      CmeOptions o;
      o.kernel.state_scaling = task.sa_scaling.head(mdp->StateDim());
      o.kernel.state_action_scaling = task.sa_scaling;
      o.bandwidth = task.bandwidth;
      o.regulariser = 1e-4;
      o.contraction = Contraction::kL1Projection;
      o.system.type = type;
      o.incremental = true;  // CME-Schur: fit 2 appends to fit 1's system
      o.relearn.at = {1};
      models.push_back(std::make_unique<CmeModel>(*mdp, "cme", o));
    }
    for (const int n : {300, 600}) {
      for (auto& model : models) {
        Rng rng(1);
        FitSummary s;
        ASSERT_TRUE(model->Fit(all.Head(n), rng, &s, &error)) << error;
      }
      const CmeModel &schur_model = *models[0], &lapack_model = *models[1];
      const auto schur = schur_model.WeightsAllActions(schur_model.Support(), mdp->NumActions(), nullptr);
      const bool many = mdp->NumActions() == 81;
      EXPECT_EQ(schur_model.updated_weight_columns(), n == 600 && !many ? 300 : 0) << task.mdp;
      for (const int a : {0, mdp->NumActions() / 2, mdp->NumActions() - 1}) {
        const WeightMatrix own = lapack_model.Weights(lapack_model.Support(), a, nullptr);
        const Eigen::MatrixXd diff =
            Eigen::MatrixXd(schur[a].sparse()) - Eigen::MatrixXd(own.sparse());
        EXPECT_LT(diff.cwiseAbs().maxCoeff(), 1e-9) << task.mdp << " n " << n << " action " << a;
      }
    }
  }
}

}  // namespace
}  // namespace cmerl
