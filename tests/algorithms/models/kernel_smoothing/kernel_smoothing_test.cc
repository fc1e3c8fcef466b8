#include "algorithms/models/kernel_smoothing/kernel_smoothing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "algorithms/learners/registry.h"
#include "backends/base/params.h"
#include "data/mdps/mountain_car.h"
#include "data/mdps/registry.h"
#include "data/rollout.h"

namespace cmerl {
namespace {

class KernelSmoothingTest : public ::testing::Test {
 protected:
  KernelSmoothingTest() : mdp_(MountainCarOptions{}), data_(2) {
    Rng rng(5);
    for (int e = 0; e < 3; ++e) Rollout(mdp_, ConstantPolicy(e), 0.5, 40, 0.99, rng, &data_);
    options_.kernel.state_action_scaling = Eigen::Vector3d(1, 100, 1.0 / 25);
    options_.kernel.state_scaling = Eigen::Vector2d(1, 100);
    options_.kernel.state_bandwidth = 0.5;
  }
  // αⱼ(s, a) by the formula, one loop per term (eq. 2.59), as an independent reference.
  std::vector<double> BruteForceWeights(const State& s, int a, double sigma, bool delta) const {
    const Eigen::VectorXd& m = options_.kernel.state_action_scaling;
    std::vector<double> w(data_.size());
    double total = 0.0;
    for (int j = 0; j < data_.size(); ++j) {
      const State sj = data_.state(j);
      double d = m[0] * (s[0] - sj[0]) * (s[0] - sj[0]) + m[1] * (s[1] - sj[1]) * (s[1] - sj[1]);
      if (!delta) {
        const double da = (a - 1.0) - (data_.actions()[j] - 1.0);
        d += m[2] * da * da;
      }
      w[j] = (delta && data_.actions()[j] != a) ? 0.0 : std::exp(-d / (2 * sigma * sigma));
      total += w[j];
    }
    for (double& x : w) x /= total;
    return w;
  }

  MountainCar mdp_;
  Dataset data_;
  KernelSmoothingOptions options_;
};

TEST_F(KernelSmoothingTest, WeightsMatchTheNadarayaWatsonFormula) {
  for (bool delta : {false, true}) {
    KernelSmoothingOptions o = options_;
    o.delta_action_kernel = delta;
    o.bandwidth = 0.3;
    KernelSmoothingModel model(mdp_, o);
    Rng rng(1);
    FitSummary summary;
    std::string error;
    ASSERT_TRUE(model.Fit(data_, rng, &summary, &error)) << error;
    EXPECT_FALSE(summary.cross_validated);
    RowMatrix queries(2, 2);
    queries << -0.45, 0.01, -0.8, -0.03;
    for (int a = 0; a < 3; ++a) {
      const WeightMatrix w = model.Weights(queries, a);
      ASSERT_TRUE(w.is_sparse());
      ASSERT_EQ(w.cols(), data_.size());
      const RowMatrix dense(w.sparse());
      for (int q = 0; q < 2; ++q) {
        const auto ref = BruteForceWeights(queries.row(q).transpose(), a, 0.3, delta);
        // Exact up to the dropped tail: weights below 1e-16 of the row's largest.
        for (int j = 0; j < data_.size(); ++j)
          ASSERT_NEAR(dense(q, j), ref[j], 1e-12) << "delta " << delta << " a " << a;
        EXPECT_NEAR(w.RowSum(q), 1.0, 1e-12);
        EXPECT_NEAR(w.RowL1(q), 1.0, 1e-12);
      }
    }
  }
}

// WeightsAllActions (the planner's and the rollouts' path: one state-block distance matrix for
// every action) against Weights asked per action: the same sparsity and the same bits.
void ExpectSameWeightsAllActions(const KernelSmoothingModel& model, const RowMatrix& queries,
                                 int num_actions) {
  const std::vector<WeightMatrix> all = model.WeightsAllActions(queries, num_actions, nullptr);
  ASSERT_EQ(static_cast<int>(all.size()), num_actions);
  for (int a = 0; a < num_actions; ++a) {
    const SparseRowMatrix one = model.Weights(queries, a).sparse();
    const SparseRowMatrix& fused = all[a].sparse();
    ASSERT_EQ(fused.nonZeros(), one.nonZeros()) << "action " << a;
    for (Eigen::Index i = 0; i <= queries.rows(); ++i)
      ASSERT_EQ(fused.outerIndexPtr()[i], one.outerIndexPtr()[i]) << "action " << a;
    for (Eigen::Index k = 0; k < one.nonZeros(); ++k) {
      ASSERT_EQ(fused.innerIndexPtr()[k], one.innerIndexPtr()[k]) << "action " << a;
      ASSERT_EQ(fused.valuePtr()[k], one.valuePtr()[k]) << "action " << a << " entry " << k;
    }
  }
}

TEST_F(KernelSmoothingTest, AllActionsAtOnceGiveTheSameBitsAsEachAction) {
  // At σ_SA = 0.02 adjacent actions' term is 0.04 / (2 · 0.02²) = 50 > 37: whole action groups
  // are skipped; at 0.05 (8 and 32) none is.
  for (const auto& [delta, bandwidth] : {std::pair{false, 0.05}, std::pair{true, 0.05},
                                         std::pair{false, 0.02}, std::pair{true, 0.02}}) {
    KernelSmoothingOptions o = options_;
    o.delta_action_kernel = delta;
    o.bandwidth = bandwidth;
    KernelSmoothingModel model(mdp_, o);
    Rng rng(1);
    FitSummary summary;
    std::string error;
    Dataset two_actions(2);  // KBRL's action 2 then has no training pair: a zero row
    for (int i = 0; i < data_.size(); ++i)
      if (data_.actions()[i] != 2)
        two_actions.Append(data_.state(i), data_.actions()[i], data_.rewards()[i],
                           data_.next_state(i));
    ASSERT_TRUE(model.Fit(two_actions, rng, &summary, &error)) << error;
    RowMatrix queries = data_.States().topRows(50);
    ASSERT_EQ(queries.rows(), 50);
    queries.row(0) << 50.0, 3.0;  // far from every point
    ExpectSameWeightsAllActions(model, queries, 3);
  }
}

// The quadrocopter: 13 state and 3 action coordinates, 81 actions, at the direct path's limit.
TEST(KernelSmoothingQuadrocopter, AllActionsAtOnceGiveTheSameBitsAsEachAction) {
  std::string error;
  const auto mdp = MakeMdp("quad_navigation", true, Params{}, &error);
  ASSERT_TRUE(mdp) << error;
  Rng rng(2);
  Dataset data(mdp->StateDim());
  const RewardGreedyPolicy any(*mdp);
  while (data.size() < 300) RolloutEpisodes(*mdp, any, {1.0, 1.0}, 100, 0.99, rng, &data);
  KernelSmoothingOptions o;
  o.kernel.state_scaling = Eigen::VectorXd{{0.2, 0.2, 0.2, 0.01, 0.01, 0.01, 1, 1, 1, 0.01, 0.01, 0.01, 0}};
  o.kernel.state_action_scaling.resize(16);
  o.kernel.state_action_scaling << o.kernel.state_scaling, 0.01, 0.01, 0.01;
  o.bandwidth = 0.1357;
  KernelSmoothingModel model(*mdp, o);
  FitSummary summary;
  ASSERT_TRUE(model.Fit(data, rng, &summary, &error)) << error;
  ExpectSameWeightsAllActions(model, data.States().topRows(60), mdp->NumActions());
}

TEST_F(KernelSmoothingTest, FarAwayStatesStillGetADistribution) {
  KernelSmoothingOptions o = options_;
  o.bandwidth = 0.01;  // every kernel value underflows at this distance without the shift
  KernelSmoothingModel model(mdp_, o);
  Rng rng(1);
  FitSummary summary;
  std::string error;
  ASSERT_TRUE(model.Fit(data_, rng, &summary, &error));
  RowMatrix far(1, 2);
  far << 50.0, 3.0;
  const WeightMatrix w = model.Weights(far, 1);
  EXPECT_NEAR(w.RowSum(0), 1.0, 1e-12);
  EXPECT_TRUE(RowMatrix(w.sparse()).allFinite());
}

TEST_F(KernelSmoothingTest, CrossValidationLossMatchesABruteForceLoop) {
  for (bool delta : {false, true}) {
    KernelSmoothingOptions o = options_;
    o.delta_action_kernel = delta;
    KernelSmoothingModel model(mdp_, o);
    Rng rng(3);
    const std::vector<int> fold_of = AssignFolds(data_.size(), 5, rng);
    const Eigen::VectorXd grid = LogSpaced(0.01, 25, 10);
    const Eigen::VectorXd fast = model.CrossValidationLosses(data_, grid, fold_of);
    const GaussianKernel L{o.kernel.state_scaling, o.kernel.state_bandwidth};
    for (int g = 0; g < grid.size(); ++g) {
      double loss = 0.0;
      for (int i = 0; i < data_.size(); ++i) {
        std::vector<int> tr;
        for (int j = 0; j < data_.size(); ++j)
          if (fold_of[j] != fold_of[i]) tr.push_back(j);
        // α over the training folds, by the formula.
        std::vector<double> w(tr.size());
        double total = 0.0, dmin = INFINITY;
        std::vector<double> d(tr.size());
        for (size_t k = 0; k < tr.size(); ++k) {
          const Eigen::VectorXd x = StateAction(mdp_, data_.state(i), data_.actions()[i]);
          const Eigen::VectorXd y = StateAction(mdp_, data_.state(tr[k]), data_.actions()[tr[k]]);
          Eigen::VectorXd m = o.kernel.state_action_scaling;
          if (delta) m[2] = 0.0;
          d[k] = ((x - y).array().square() * m.array()).sum();
          if (delta && data_.actions()[tr[k]] != data_.actions()[i]) d[k] = INFINITY;
          dmin = std::min(dmin, d[k]);
        }
        for (size_t k = 0; k < tr.size(); ++k) {
          w[k] = std::exp(-(d[k] - dmin) / (2 * grid[g] * grid[g]));
          total += w[k];
        }
        for (double& x : w) x /= total;
        double term = L(data_.next_state(i), data_.next_state(i));
        for (size_t k = 0; k < tr.size(); ++k) {
          term -= 2 * w[k] * L(data_.next_state(tr[k]), data_.next_state(i));
          for (size_t l = 0; l < tr.size(); ++l)
            term += w[k] * w[l] * L(data_.next_state(tr[k]), data_.next_state(tr[l]));
        }
        loss += term;
      }
      EXPECT_NEAR(fast[g], loss / data_.size(), 1e-10) << "delta " << delta << " σ " << grid[g];
    }
  }
}

TEST_F(KernelSmoothingTest, FitChoosesTheBandwidthWithTheLowestHeldOutLoss) {
  KernelSmoothingModel model(mdp_, options_);
  Rng rng(8), replay(8);
  FitSummary summary;
  std::string error;
  ASSERT_TRUE(model.Fit(data_, rng, &summary, &error));
  EXPECT_TRUE(summary.cross_validated);
  const std::vector<int> folds = AssignFolds(data_.size(), 5, replay);
  const Eigen::VectorXd grid = LogSpaced(0.01, 25, 10);
  const Eigen::VectorXd losses = model.CrossValidationLosses(data_, grid, folds);
  Eigen::Index best;
  losses.minCoeff(&best);
  EXPECT_EQ(summary.bandwidth, grid[best]);
  EXPECT_EQ(model.bandwidth(), grid[best]);
  EXPECT_DOUBLE_EQ(summary.cv_loss, losses[best]);
  // Neither end of the thesis's grid is optimal on this data (a loss that cannot be read
  // would pick one).
  EXPECT_GT(best, 0);
  EXPECT_LT(best, grid.size() - 1);
}

TEST(AssignFolds, BalancedAndSeeded) {
  Rng a(1), b(1);
  const auto f = AssignFolds(103, 5, a);
  EXPECT_EQ(f, AssignFolds(103, 5, b));
  std::vector<int> count(5, 0);
  for (int x : f) ++count[x];
  for (int c : count) EXPECT_TRUE(c == 20 || c == 21);
}

TEST(LogSpaced, ThesisGrid) {
  const Eigen::VectorXd g = LogSpaced(0.01, 25, 10);
  EXPECT_DOUBLE_EQ(g[0], 0.01);
  EXPECT_NEAR(g[9], 25.0, 1e-12);
  for (int i = 1; i < 10; ++i) EXPECT_NEAR(g[i] / g[i - 1], std::pow(2500.0, 1.0 / 9), 1e-12);
}

// Each config section is checked against its own declaration (algorithms/learners/registry.h):
// a key in the wrong section is unknown there, never silently applied elsewhere.
TEST(LearnerRegistry, BadParametersAreOneLineErrors) {
  MountainCar mdp{MountainCarOptions{}};
  std::string error;
  LearnerSettings ok;
  ok.kernel.Set("state_action_scaling", {1, 100, 0.04});
  ok.kernel.Set("state_scaling", {1, 100});
  auto fails = [&](const std::string& name, const LearnerSettings& s, const std::string& message) {
    EXPECT_EQ(MakeLearner(name, mdp, s, nullptr, &error), nullptr) << message;
    EXPECT_NE(error.find(message), std::string::npos) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  };
  EffectiveParameters effective;
  EXPECT_NE(MakeLearner("ks", mdp, ok, &effective, &error), nullptr) << error;
  // The defaults a run records in its manifest.
  double folds = 0.0, sigma_s = 0.0;
  ASSERT_TRUE(effective.model.Get("cv_folds", &folds, &error) &&
              effective.kernel.Get("state_bandwidth", &sigma_s, &error));
  EXPECT_EQ(folds, 5.0);
  EXPECT_EQ(sigma_s, 0.5);
  EXPECT_FALSE(effective.model.Has("bandwidth"));  // absent: cross-validated
  fails("kss", ok, "unknown algorithm 'kss'");
  LearnerSettings zero = ok;
  zero.model.Set("bandwidth", 0.0);
  fails("ks", zero, "model.bandwidth must be > 0, got 0");
  LearnerSettings negative = ok;
  negative.kernel.Set("state_bandwidth", -1.0);
  fails("kbrl", negative, "kernel.state_bandwidth must be > 0, got -1");
  LearnerSettings missing;
  missing.kernel.Set("state_scaling", {1, 100});
  fails("ks", missing, "missing key kernel.state_action_scaling");
  LearnerSettings wrong = ok;
  wrong.kernel.Set("state_action_scaling", {1, 100});
  fails("ks", wrong, "3 entries");
  LearnerSettings typo = ok;
  typo.model.Set("bandwith", 0.2);
  fails("ks", typo, "unknown key 'model.bandwith' for ks");
  LearnerSettings folds_ill = ok;
  folds_ill.model.Set("cv_folds", 2.5);
  fails("ks", folds_ill, "model.cv_folds must be an integer, got 2.5");
  // A bandwidth under kernel: is not σ_SA (that is model.bandwidth).
  LearnerSettings misplaced = ok;
  misplaced.kernel.Set("bandwidth", 0.2);
  fails("ks", misplaced, "unknown key 'kernel.bandwidth' for ks");
  // A CME's model keys do not reach its backend, nor backend keys another backend.
  LearnerSettings tolerance = ok;
  tolerance.model.Set("tolerance", 1e-3);
  fails("cme_schur", tolerance, "unknown key 'model.tolerance' for cme_schur");
  LearnerSettings rank = ok;
  rank.backend = "cholmod";
  rank.backend_options.Set("rank_cap", 5);
  fails("cme_schur", rank, "unknown key 'backend.rank_cap' for backend cholmod");
  LearnerSettings ks_backend = ok;
  ks_backend.backend = "lapack";
  fails("ks", ks_backend, "ks solves no linear system");
}

}  // namespace
}  // namespace cmerl
