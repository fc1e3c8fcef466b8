// PCME (ch. 4) against independent references: its model against the ridge regression solved
// directly, its action values against r + γ E[φ(s′)]ᵀw computed from the model's parts, its
// greedy policy against that argmax; a seeded learning run on mountain car; learnt features
// within m_max; and bad configurations as one line.
#include "algorithms/learners/pcme/pcme.h"

#include <gtest/gtest.h>

#include "algorithms/learners/registry.h"
#include "backends/column_major_gram.h"
#include "data/mdps/mountain_car.h"
#include "data/mdps/registry.h"
#include "data/rollout.h"
#include "pipelines/run/run_loop.h"

namespace cmerl {
namespace {

LearnerSettings MountainCarSettings() {
  LearnerSettings s;
  s.kernel.Set("state_scaling", {1, 100});
  s.kernel.Set("state_action_scaling", {1, 100, 0.04});
  s.kernel.Set("state_bandwidth", 0.5);
  s.gamma = 0.99;
  s.planner.max_improvements = 10;
  return s;
}

std::unique_ptr<PcmeLearner> Make(const Mdp& mdp, const LearnerSettings& s) {
  std::string error;
  std::unique_ptr<Learner> l = MakeLearner("pcme", mdp, s, nullptr, &error);
  EXPECT_TRUE(l) << error;
  return std::unique_ptr<PcmeLearner>(dynamic_cast<PcmeLearner*>(l.release()));
}

// 400 transitions of a uniformly random policy.
Dataset RandomData(const Mdp& mdp, std::uint64_t seed) {
  Rng rng(seed);
  Dataset data(mdp.StateDim());
  RolloutEpisodes(mdp, ConstantPolicy(0), std::vector<double>(4, 1.0), 100, 0.99, rng, &data);
  return data;
}

TEST(Pcme, TheModelIsTheRidgeRegressionSolvedDirectly) {
  MountainCar mdp{MountainCarOptions{}};
  for (bool delta : {false, true}) {
    LearnerSettings s = MountainCarSettings();
    s.model.Set("delta_model", delta ? 1.0 : 0.0);
    s.model.Set("max_basis", 60);
    auto pcme = Make(mdp, s);
    const Dataset data = RandomData(mdp, 3);
    Rng rng(5);
    LearnerRecord record;
    std::string error;
    ASSERT_TRUE(pcme->Update(data, rng, &record, &error)) << error;
    EXPECT_EQ(record.basis_size, 60);
    EXPECT_EQ(record.support_size, 15 * 15);
    // Ψ over the data at the learnt basis, targets φ(s′) (− φ(s)), λ as reported: solve the
    // normal equations (ΨᵀΨ + λI) W = ΨᵀT by LDLᵀ (the learner uses an eigendecomposition).
    const Eigen::MatrixXd Psi =
        ColumnMajorGram({Eigen::Vector3d(1, 100, 0.04), pcme->basis_bandwidth()},
                        data.StateActions(mdp), pcme->basis());
    const RowMatrix S = data.States();
    Eigen::MatrixXd T = pcme->StateFeatures(data.NextStates());
    if (delta) T -= pcme->StateFeatures(S);
    Eigen::MatrixXd normal = Psi.transpose() * Psi;
    normal.diagonal().array() += record.fit.ridge;
    const Eigen::MatrixXd W = normal.ldlt().solve(Psi.transpose() * T);
    Eigen::MatrixXd expected = Psi * W;
    if (delta) expected += pcme->StateFeatures(S);
    const Eigen::MatrixXd got = pcme->ExpectedNextFeatures(S, data.actions());
    EXPECT_LT((got - expected).norm(), 1e-6 * expected.norm()) << "delta " << delta;
  }
}

// Before any fit there is no ψ: the values are the rewards alone.
TEST(Pcme, ActionValuesBeforeTheFirstFitAreTheRewards) {
  MountainCar mdp{MountainCarOptions{}};
  auto pcme = Make(mdp, MountainCarSettings());
  const RowMatrix S = RandomData(mdp, 4).States().topRows(5);
  const Eigen::MatrixXd Q = pcme->ActionValues(S);
  ASSERT_EQ(Q.rows(), 5);
  ASSERT_EQ(Q.cols(), mdp.NumActions());
  for (int a = 0; a < mdp.NumActions(); ++a)
    for (int i = 0; i < 5; ++i) EXPECT_EQ(Q(i, a), mdp.Reward(S.row(i).transpose(), a));
}

TEST(Pcme, ActionValuesAndThePolicyFollowTheModel) {
  MountainCar mdp{MountainCarOptions{}};
  for (bool delta : {false, true}) {
    LearnerSettings s = MountainCarSettings();
    s.model.Set("delta_model", delta ? 1.0 : 0.0);
    auto pcme = Make(mdp, s);
    const Dataset data = RandomData(mdp, 4);
    Rng rng(6);
    LearnerRecord record;
    std::string error;
    ASSERT_TRUE(pcme->Update(data, rng, &record, &error)) << error;
    const RowMatrix S = data.States().topRows(50);
    const Eigen::MatrixXd Q = pcme->ActionValues(S);
    const std::vector<int> acts = pcme->GreedyPolicy().ActMany(S);
    for (int a = 0; a < mdp.NumActions(); ++a) {
      const Eigen::VectorXd next =
          pcme->ExpectedNextFeatures(S, std::vector<int>(50, a)) * pcme->value_weights();
      for (int i = 0; i < 50; ++i) {
        const double q = mdp.Reward(S.row(i).transpose(), a) + 0.99 * next[i];
        EXPECT_NEAR(Q(i, a), q, 1e-9 * (1 + std::abs(q)));
      }
    }
    for (int i = 0; i < 50; ++i) {
      Eigen::Index best;
      Q.row(i).maxCoeff(&best);
      EXPECT_EQ(acts[i], best);
      EXPECT_EQ(pcme->GreedyPolicy().Act(S.row(i).transpose()), best);
    }
  }
}

// Seeded learning run (5 iterations, 1000 samples): the thesis's best setting (delta model,
// LSTD, ω = 0.1, γ_fit = 0.96) reaches mountain car's line of 40 by 1000 samples (§4.4.2).
TEST(Pcme, LearnsMountainCarBy1000Samples) {
  MountainCar mdp{MountainCarOptions{}};
  LearnerSettings s = MountainCarSettings();
  s.model.Set("delta_model", 1.0);
  LoopOptions loop;
  loop.iterations = 5;
  RunResult first, second;
  std::string error;
  auto pcme = Make(mdp, s);
  ASSERT_TRUE(RunLearnerLoop(mdp, *pcme, loop, Dataset(2), 1, nullptr, &first, &error)) << error;
  EXPECT_GE(first.iterations.back().mean_return, 40.0);
  auto again = Make(mdp, s);
  ASSERT_TRUE(RunLearnerLoop(mdp, *again, loop, Dataset(2), 1, nullptr, &second, &error)) << error;
  for (int k = 0; k < loop.iterations; ++k)
    EXPECT_EQ(first.iterations[k].mean_return, second.iterations[k].mean_return) << k;
}

TEST(Pcme, LearntStateFeaturesChangeOnlyAtFullUpdatesAndStayWithinMmax) {
  MountainCar mdp{MountainCarOptions{}};
  LearnerSettings s = MountainCarSettings();
  s.model.Set("learn_state_features", 1.0);
  s.model.Set("max_state_features", 40);
  s.model.Set("max_basis", 50);
  auto pcme = Make(mdp, s);
  // Three fits on growing random data; full updates at fits 1, 3, 5.
  Dataset all = RandomData(mdp, 7);
  std::vector<RowMatrix> centres;
  Rng rng(8);
  for (int k = 1; k <= 3; ++k) {
    Dataset data(2);
    for (int i = 0; i < 100 * (k + 1); ++i)
      data.Append(all.state(i), all.actions()[i], all.rewards()[i], all.next_state(i));
    LearnerRecord record;
    std::string error;
    ASSERT_TRUE(pcme->Update(data, rng, &record, &error)) << error;
    EXPECT_GT(record.support_size, 0);
    EXPECT_LE(record.support_size, 40);
    EXPECT_LE(record.basis_size, 50);
    centres.push_back(pcme->state_feature_centres());
  }
  EXPECT_TRUE(centres[1] == centres[0]) << "phi changed at a quick update";
  EXPECT_FALSE(centres[2] == centres[1]) << "phi kept at a full update";
}

TEST(Pcme, BadConfigurationsAreOneLine) {
  std::string error;
  Params none;
  auto quad = MakeMdp("quad_navigation", false, none, &error);
  ASSERT_TRUE(quad) << error;
  LearnerSettings q;
  q.kernel.Set("state_scaling", std::vector<double>(13, 1.0));
  q.kernel.Set("state_action_scaling", std::vector<double>(16, 1.0));
  MountainCar mc{MountainCarOptions{}};
  struct Case {
    const Mdp* mdp;
    LearnerSettings settings;
    const char* expect;
  };
  std::vector<Case> cases;
  cases.push_back({quad.get(), q, "learn_state_features"});  // a 15^13 grid
  LearnerSettings s = MountainCarSettings();
  s.model.Set("fit_gamma", 1.5);
  cases.push_back({&mc, s, "fit_gamma"});
  s = MountainCarSettings();
  s.model.Set("conservative", 1.5);
  cases.push_back({&mc, s, "conservative"});
  s = MountainCarSettings();
  s.model.Set("conservatism", 0.1);  // an unknown key
  cases.push_back({&mc, s, "conservatism"});
  s = MountainCarSettings();
  s.backend = "lapack";
  cases.push_back({&mc, s, "backend"});
  s = MountainCarSettings();
  s.model.Set("grid_lower", {0.0});
  s.model.Set("grid_upper", {1.0});
  cases.push_back({&mc, s, "grid_lower"});
  for (const auto& c : cases) {
    error.clear();
    EXPECT_FALSE(MakeLearner("pcme", *c.mdp, c.settings, nullptr, &error)) << c.expect;
    EXPECT_NE(error.find(c.expect), std::string::npos) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
}

}  // namespace
}  // namespace cmerl
