// The deep CMEs as transition models: their weights are distributions (the contraction by
// construction), training lowers the RKHS loss, a seed fixes the fit, DCCME's support is the
// δ-lossy set, and ACCME's shrinkage prunes C.
#include "algorithms/models/deep_cme/deep_cme.h"

#include <gtest/gtest.h>

#include "algorithms/common/kernel_config.h"
#include "data/mdps/registry.h"
#include "data/rollout.h"

namespace cmerl {
namespace {

struct Fixture {
  std::unique_ptr<Mdp> mdp;
  Dataset data{2};
  Params kernel;
};

Fixture MountainCarData(int episodes) {
  Fixture f;
  std::string error;
  f.mdp = MakeMdp("mountain_car", true, Params(), &error);
  Rng rng(3);
  const ConstantPolicy any(0);
  RolloutEpisodes(*f.mdp, any, std::vector<double>(episodes, 1.0), 100, 0.99, rng, &f.data);
  Params k;
  k.Set("state_scaling", std::vector<double>{1, 100});
  k.Set("state_action_scaling", std::vector<double>{1, 100, 0.04});
  ValidateParams(KernelParamSpecs(), k, "kernel", "test", &f.kernel, &error);
  return f;
}

std::unique_ptr<TransitionModel> Make(const Fixture& f, DeepCmeVariant v, Params given,
                                      std::string* error) {
  if (!given.Has("hidden")) given.Set("hidden", std::vector<double>{32, 32});
  Params model, ebo;
  std::string eb;
  if (!ValidateParams(DeepCmeParamSpecs(), given, "model", "deep", &model, error)) return nullptr;
  return MakeDeepCme(v, {"deep", *f.mdp, f.kernel, model, "", Params(), &eb, &ebo}, error);
}

Params Quick(int minibatches) {
  Params p;
  p.Set("minibatches", minibatches);
  p.Set("top_n", 5);
  p.Set("delta", 0.3);
  return p;
}

TEST(DeepCmeTest, WeightsAreDistributionsWithAtMostNNonZeros) {
  const Fixture f = MountainCarData(3);
  for (DeepCmeVariant v :
       {DeepCmeVariant::kSoftmax, DeepCmeVariant::kTopNMax, DeepCmeVariant::kActive}) {
    std::string error;
    auto model = Make(f, v, Quick(60), &error);
    ASSERT_TRUE(model) << error;
    Rng rng(1);
    FitSummary summary;
    ASSERT_TRUE(model->Fit(f.data, rng, &summary, &error)) << error;
    const Eigen::Index m = model->Support().rows();
    ASSERT_GT(m, 5);
    const RowMatrix queries = f.data.States().topRows(50);
    for (int a = 0; a < f.mdp->NumActions(); ++a) {
      const WeightMatrix w = model->Weights(queries, a);
      ASSERT_EQ(w.cols(), m);
      for (Eigen::Index i = 0; i < queries.rows(); ++i) {
        EXPECT_NEAR(w.RowSum(i), 1.0, 1e-12);
        EXPECT_NEAR(w.RowL1(i), 1.0, 1e-12);  // so no weight is negative
        if (v == DeepCmeVariant::kSoftmax)
          EXPECT_EQ(w.RowNonZeros(i), m);
        else
          EXPECT_LE(w.RowNonZeros(i), 5);
      }
    }
  }
}

TEST(DeepCmeTest, TrainingLowersTheLossAndASeedFixesTheFit) {
  const Fixture f = MountainCarData(4);
  std::string error;
  std::vector<RowMatrix> weights;
  for (int repeat = 0; repeat < 2; ++repeat) {
    auto model = Make(f, DeepCmeVariant::kTopNMax, Quick(600), &error);
    ASSERT_TRUE(model) << error;
    Rng rng(4);
    FitSummary summary;
    ASSERT_TRUE(model->Fit(f.data, rng, &summary, &error)) << error;
    const auto& t = static_cast<const DeepCmeModel&>(*model).training();
    EXPECT_LT(t.last_loss, 0.6 * t.first_loss) << t.first_loss << " -> " << t.last_loss;
    EXPECT_EQ(summary.solver_iterations, 600);
    EXPECT_EQ(summary.solver_residual, t.last_loss);
    weights.push_back(static_cast<const DeepCmeModel&>(*model).last_layer());
  }
  EXPECT_EQ(weights[0], weights[1]);
}

// DCCME's C is chapter 5's δ-lossy set over the same successors, in the same order.
TEST(DeepCmeTest, DccmeSupportIsTheDeltaLossySet) {
  const Fixture f = MountainCarData(3);
  std::string error;
  auto model = Make(f, DeepCmeVariant::kSoftmax, Quick(30), &error);
  ASSERT_TRUE(model) << error;
  Rng rng(1);
  FitSummary summary;
  ASSERT_TRUE(model->Fit(f.data, rng, &summary, &error)) << error;
  const GaussianKernel L{Eigen::Vector2d(1, 100), 0.5};
  CompressionSet reference(L, 0.3, LassoOptions());
  int added = 0;
  ASSERT_TRUE(reference.Augment(f.data.NextStates(), &added, &error)) << error;
  EXPECT_EQ(model->Support(), reference.states());
}

// With λ₂₁ = 0.1 and η = 1 a row TopNMax leaves inactive loses 0.1 of its norm per minibatch:
// rows that started at N(0, 1e-4) and stay unused are zero within a step and pruned with their
// member of C; every successor joined first.
TEST(DeepCmeTest, AccmeShrinksUnusedRowsToZeroAndPrunesThem) {
  const Fixture f = MountainCarData(3);
  std::string error;
  Params p = Quick(900);
  p.Set("prune_window", 100);
  auto model = Make(f, DeepCmeVariant::kActive, p, &error);
  ASSERT_TRUE(model) << error;
  Rng rng(2);
  FitSummary summary;
  ASSERT_TRUE(model->Fit(f.data, rng, &summary, &error)) << error;
  const auto& accme = static_cast<const DeepCmeModel&>(*model);
  const auto& t = accme.training();
  EXPECT_EQ(t.added, f.data.size());
  EXPECT_GT(t.pruned, 0);
  EXPECT_EQ(model->Support().rows(), t.added - t.pruned);
  EXPECT_EQ(accme.last_layer().rows(), model->Support().rows());
  const Eigen::Index zeros = (t.norms_after_shrinkage.array() == 0.0).count();
  EXPECT_GE(zeros, t.pruned) << "only rows shrunk to zero are pruned";
  EXPECT_EQ(t.norms_after_initial.size(), t.added);
  EXPECT_EQ((t.norms_after_initial.array() == 0.0).count(), 0);  // the initial phase zeroes none
  // What is left still gives distributions.
  const WeightMatrix w = model->Weights(f.data.States().topRows(10), 1);
  for (Eigen::Index i = 0; i < 10; ++i) EXPECT_NEAR(w.RowSum(i), 1.0, 1e-12);
}

TEST(DeepCmeTest, InvalidSettingsAreOneLine) {
  const Fixture f = MountainCarData(1);
  std::string error;
  Params p;
  p.Set("hidden", std::vector<double>{10.5});
  EXPECT_FALSE(Make(f, DeepCmeVariant::kSoftmax, p, &error));
  EXPECT_NE(error.find("whole widths"), std::string::npos) << error;
  Params q;
  q.Set("top_n", 0);
  EXPECT_FALSE(Make(f, DeepCmeVariant::kTopNMax, q, &error));
  EXPECT_NE(error.find("top_n"), std::string::npos) << error;
  Params r;
  r.Set("learning_rate", -1.0);
  EXPECT_FALSE(Make(f, DeepCmeVariant::kActive, r, &error));
  EXPECT_NE(error.find("learning_rate"), std::string::npos) << error;
}

// ACCME-R learns r on ψ (eq. 6.7): its reward fits the data's far better than their mean, and
// the planner reads that reward, not the MDP's.
TEST(DeepCmeTest, AccmeRLearnsTheRewardThePlannerUses) {
  std::string error;
  auto mdp = MakeMdp("cart_pole", true, Params(), &error);
  Fixture f;
  f.data = Dataset(mdp->StateDim());
  Rng rng(3);
  const ConstantPolicy any(0);
  RolloutEpisodes(*mdp, any, std::vector<double>(3, 1.0), 100, 0.99, rng, &f.data);
  Params k;
  k.Set("state_scaling", std::vector<double>{1, 0.25});
  k.Set("state_action_scaling", std::vector<double>{1, 0.25, 1e-4});
  ASSERT_TRUE(ValidateParams(KernelParamSpecs(), k, "kernel", "test", &f.kernel, &error));
  f.mdp = std::move(mdp);
  auto model = Make(f, DeepCmeVariant::kActiveReward, Quick(900), &error);
  ASSERT_TRUE(model) << error;
  Rng fit(2);
  FitSummary summary;
  ASSERT_TRUE(model->Fit(f.data, fit, &summary, &error)) << error;
  const Eigen::Map<const Eigen::VectorXd> r(f.data.rewards().data(), f.data.size());
  const double variance = (r.array() - r.mean()).square().mean();
  const auto& t = static_cast<const DeepCmeModel&>(*model).training();
  EXPECT_LT(t.reward_loss, 0.25 * 0.5 * variance) << t.reward_loss << " against " << 0.5 * variance;
  // Rewards() is the learnt one: close to r on the data, and not the MDP's exactly.
  const RowMatrix S = f.data.States();
  std::vector<Eigen::VectorXd> learnt;
  for (int a = 0; a < f.mdp->NumActions(); ++a) learnt.push_back(model->Rewards(*f.mdp, S, a));
  double squared = 0.0, largest_gap = 0.0;
  for (int i = 0; i < f.data.size(); ++i) {
    const double e = learnt[f.data.actions()[i]][i] - r[i];
    squared += e * e / f.data.size();
    largest_gap = std::max(largest_gap, std::abs(e));
  }
  EXPECT_LT(squared, 0.25 * variance);
  EXPECT_GT(largest_gap, 0.0);
  // All actions in one pass of ψ_θ: the same rewards, to float32's batch-size rounding.
  const Eigen::MatrixXd all = model->RewardsAllActions(*f.mdp, S, f.mdp->NumActions());
  for (int a = 0; a < f.mdp->NumActions(); ++a)
    EXPECT_LT((all.col(a) - learnt[a]).cwiseAbs().maxCoeff(), 1e-5) << "action " << a;
}

// WeightsAllActions batches ψ_θ over actions (in chunks of about 4096 rows): the same weights as
// asking per action, to float32's rounding of a batch-size-dependent product.
TEST(DeepCmeTest, AllActionsAtOnceEqualsPerAction) {
  const Fixture f = MountainCarData(3);
  for (DeepCmeVariant v : {DeepCmeVariant::kSoftmax, DeepCmeVariant::kTopNMax}) {
    std::string error;
    auto model = Make(f, v, Quick(30), &error);
    ASSERT_TRUE(model) << error;
    Rng rng(1);
    FitSummary summary;
    ASSERT_TRUE(model->Fit(f.data, rng, &summary, &error)) << error;
    const RowMatrix queries = f.data.States().topRows(300);  // 300 rows: all 3 actions in one chunk
    RowMatrix many(3000, 2);  // 3000 rows: one action per chunk
    for (int r = 0; r < 10; ++r) many.middleRows(300 * r, 300) = queries;
    for (const RowMatrix* q : std::vector<const RowMatrix*>{&queries, &many}) {
      const std::vector<WeightMatrix> all = model->WeightsAllActions(*q, f.mdp->NumActions(), nullptr);
      ASSERT_EQ(static_cast<int>(all.size()), f.mdp->NumActions());
      for (int a = 0; a < f.mdp->NumActions(); ++a) {
        const WeightMatrix one = model->Weights(*q, a);
        const Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(one.cols(), 0.0, 1.0);
        for (Eigen::Index i = 0; i < q->rows(); i += 37)
          EXPECT_NEAR(all[a].RowDot(i, v), one.RowDot(i, v), 1e-5) << "action " << a << " row " << i;
      }
    }
  }
}

}  // namespace
}  // namespace cmerl
