#include "algorithms/models/cme/cme.h"

#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/models/kernel_smoothing/kernel_smoothing.h"
#include "data/mdps/cart_pole.h"
#include "data/rollout.h"

namespace cmerl {
namespace {

class CmeTest : public ::testing::TestWithParam<KernelSystemType> {
 protected:
  CmeTest() : mdp_(CartPoleOptions{}), data_(2) {
    Rng rng(17);
    for (int e = 0; e < 3; ++e) Rollout(mdp_, ConstantPolicy(e), 0.5, 30, 0.99, rng, &data_);
    options_.kernel.state_action_scaling = Eigen::VectorXd{{1, 0.25, 1e-4}};
    options_.kernel.state_scaling = Eigen::VectorXd{{1, 0.25}};
    options_.system.type = GetParam();
  }
  // The scaled Gaussian by the formula, entry by entry (independent of the Gram builder).
  double K(const Eigen::VectorXd& x, const Eigen::VectorXd& y, double sigma) const {
    double d = 0.0;
    for (int i = 0; i < 3; ++i) d += options_.kernel.state_action_scaling[i] * (x[i] - y[i]) * (x[i] - y[i]);
    return std::exp(-d / (2 * sigma * sigma));
  }
  // (K + κI)⁻¹ k(q) by a full-pivoting LU of the explicitly assembled matrix.
  Eigen::VectorXd NaiveAlpha(const Dataset& d, const Eigen::VectorXd& q, double sigma,
                             double ridge) const {
    const int n = d.size();
    Eigen::MatrixXd A(n, n);
    Eigen::VectorXd k(n);
    for (int i = 0; i < n; ++i) {
      const Eigen::VectorXd xi = StateAction(mdp_, d.state(i), d.actions()[i]);
      k[i] = K(xi, q, sigma);
      for (int j = 0; j < n; ++j)
        A(i, j) = K(xi, StateAction(mdp_, d.state(j), d.actions()[j]), sigma) + (i == j) * ridge;
    }
    return A.fullPivLu().solve(k);
  }
  CartPole mdp_;
  Dataset data_;
  CmeOptions options_;
};

TEST_P(CmeTest, RawWeightsAreTheRegularisedKernelSolve) {
  CmeOptions o = options_;
  o.bandwidth = 0.5;
  o.regulariser = 1e-3;
  CmeModel model(mdp_, "cme", o);
  Rng rng(1);
  FitSummary s;
  std::string error;
  ASSERT_TRUE(model.Fit(data_, rng, &s, &error)) << error;
  EXPECT_DOUBLE_EQ(s.ridge, data_.size() * 1e-3);  // κ = nλ
  RowMatrix q(2, 2);
  q << 2.5, 0.3, -1.0, 2.0;
  for (int a = 0; a < 3; ++a) {
    const Eigen::MatrixXd raw = model.RawWeights(q, a);
    for (int i = 0; i < 2; ++i) {
      const Eigen::VectorXd ref = NaiveAlpha(data_, StateAction(mdp_, q.row(i).transpose(), a),
                                             0.5, data_.size() * 1e-3);
      EXPECT_LT((raw.col(i) - ref).norm() / ref.norm(), 1e-8) << ToString(GetParam());
    }
  }
}

TEST_P(CmeTest, ContractionsKeepTheL1NormAtOne) {
  for (auto c : {Contraction::kNormalise, Contraction::kL1Projection, Contraction::kClip}) {
    CmeOptions o = options_;
    o.bandwidth = 0.3;
    o.regulariser = 1e-6;  // small λ: raw ‖α‖₁ well above 1, negative weights
    o.contraction = c;
    CmeModel model(mdp_, "cme", o);
    Rng rng(1);
    FitSummary s;
    std::string error;
    ASSERT_TRUE(model.Fit(data_, rng, &s, &error));
    RowNorms raw;
    const WeightMatrix w = model.Weights(model.Support(), 1, &raw);
    ASSERT_EQ(raw.l1.size(), static_cast<size_t>(data_.size()));
    double max_raw = 0.0;
    for (double x : raw.l1) max_raw = std::max(max_raw, x);
    EXPECT_GT(max_raw, 1.5);
    EXPECT_EQ(w.is_sparse(), c == Contraction::kL1Projection);
    for (Eigen::Index i = 0; i < w.rows(); ++i) {
      EXPECT_NEAR(w.RowL1(i), 1.0, 1e-10);
      if (c == Contraction::kClip) {
        EXPECT_NEAR(w.RowSum(i), 1.0, 1e-10);
      }
    }
    if (c == Contraction::kL1Projection) {
      EXPECT_LT(w.NonZeros(), w.rows() * w.cols() / 2);
    }
  }
}

// WeightsAllActions solves several actions at once within a memory budget; one action per chunk
// (budget 1) and all in one (the default) must give each action's own Weights().
TEST_P(CmeTest, ChunkedAllActionWeightsEqualPerActionWeights) {
  for (long long budget : {1LL, 1LL << 28}) {
    CmeOptions o = options_;
    o.bandwidth = 0.3;
    o.regulariser = 1e-4;
    o.contraction = Contraction::kL1Projection;
    o.max_rhs_doubles = budget;
    CmeModel model(mdp_, "cme", o);
    Rng rng(1);
    FitSummary s;
    std::string error;
    ASSERT_TRUE(model.Fit(data_, rng, &s, &error)) << error;
    const std::vector<WeightMatrix> all = model.WeightsAllActions(model.Support(), 3, nullptr);
    ASSERT_EQ(all.size(), 3u);
    for (int a = 0; a < 3; ++a) {
      const WeightMatrix one = model.Weights(model.Support(), a, nullptr);
      const Eigen::MatrixXd diff = Eigen::MatrixXd(all[a].sparse()) - Eigen::MatrixXd(one.sparse());
      EXPECT_LT(diff.cwiseAbs().maxCoeff(), 1e-12) << "budget " << budget << " action " << a;
    }
  }
}

TEST_P(CmeTest, FastCrossValidationEqualsTheNaiveOne) {
  CmeOptions o = options_;
  o.cv.bandwidth_count = 4;
  o.cv.lambda_count = 6;
  CmeModel model(mdp_, "cme", o);
  Rng rng(2);
  const std::vector<int> folds = AssignFolds(data_.size(), 5, rng);
  CmeCvGrid grid;
  std::string error;
  ASSERT_TRUE(model.CrossValidate(data_, folds, &grid, &error)) << error;
  const GaussianKernel L{o.kernel.state_scaling, o.kernel.state_bandwidth};
  Eigen::MatrixXd naive = Eigen::MatrixXd::Zero(4, 6);
  for (int g = 0; g < 4; ++g) {
    for (int l = 0; l < 6; ++l) {
      for (int f = 0; f < 5; ++f) {
        Dataset train(2);
        std::vector<int> test;
        for (int i = 0; i < data_.size(); ++i) {
          if (folds[i] == f) test.push_back(i);
          else train.Append(data_.state(i), data_.actions()[i], 0.0, data_.next_state(i));
        }
        for (int i : test) {
          const Eigen::VectorXd alpha =
              NaiveAlpha(train, StateAction(mdp_, data_.state(i), data_.actions()[i]),
                         grid.bandwidths[g], train.size() * grid.lambdas[l]);
          double loss = L(data_.next_state(i), data_.next_state(i));
          for (int j = 0; j < train.size(); ++j) {
            loss -= 2 * alpha[j] * L(train.next_state(j), data_.next_state(i));
            for (int k = 0; k < train.size(); ++k)
              loss += alpha[j] * alpha[k] * L(train.next_state(j), train.next_state(k));
          }
          naive(g, l) += loss / data_.size();
        }
      }
      EXPECT_NEAR(grid.losses(g, l), naive(g, l), 1e-7 * std::max(1.0, std::abs(naive(g, l))))
          << "σ " << grid.bandwidths[g] << " λ " << grid.lambdas[l];
    }
  }
  Eigen::Index g1, l1, g2, l2;
  grid.losses.minCoeff(&g1, &l1);
  naive.minCoeff(&g2, &l2);
  EXPECT_EQ(g1, g2);
  EXPECT_EQ(l1, l2);
}

TEST_P(CmeTest, SchurGrowthEqualsAFromScratchSolve) {
  // CME-Schur: CV at fit 1 only, then two extensions of 100 rows each.
  CmeOptions o = options_;
  o.incremental = true;
  o.relearn.at = {1};
  o.cv.bandwidth_count = 3;
  o.cv.lambda_count = 4;
  CmeModel grown(mdp_, "cme_schur", o);
  Rng rng(3);
  Dataset data(2);
  FitSummary s;
  std::string error;
  for (int fit = 0; fit < 3; ++fit) {
    Rollout(mdp_, ConstantPolicy(fit), 0.5, 100, 0.99, rng, &data);
    ASSERT_TRUE(grown.Fit(data, rng, &s, &error)) << error;
    EXPECT_EQ(s.cross_validated, fit == 0);
  }
  // The same σ_SA and κ, solved from scratch on all 300 points.
  CmeOptions fixed = options_;
  fixed.bandwidth = grown.bandwidth();
  fixed.regulariser = grown.ridge() / data.size();
  CmeModel scratch(mdp_, "cme", fixed);
  ASSERT_TRUE(scratch.Fit(data, rng, &s, &error));
  EXPECT_NEAR(scratch.ridge(), grown.ridge(), 1e-12 * grown.ridge());
  RowMatrix q(3, 2);
  q << 3.0, 0.0, 0.5, -1.0, -2.0, 4.0;
  for (int a = 0; a < 3; ++a) {
    const Eigen::MatrixXd x1 = grown.RawWeights(q, a), x2 = scratch.RawWeights(q, a);
    EXPECT_LT((x1 - x2).norm() / x2.norm(), 1e-8) << ToString(GetParam());
  }
}

INSTANTIATE_TEST_SUITE_P(AllBackends, CmeTest,
                         ::testing::Values(KernelSystemType::kEigen, KernelSystemType::kLapack,
                                           KernelSystemType::kSchur),
                         [](const auto& info) { return ToString(info.param); });

}  // namespace
}  // namespace cmerl
