// Model-based LSTD and BRM (eq. 4.12, 4.13) against closed forms: on tabular features with an
// exact model both are the policy's value (I − γP)⁻¹ r; when the value lies in the features'
// span both recover its weights; BRM's residual is the least possible; LSTD's projected
// residual vanishes; and the CV's held-out losses equal fits on each fold done directly.
#include "algorithms/learners/pcme/value_fitting.h"

#include <gtest/gtest.h>

#include <random>

namespace cmerl {
namespace {

Eigen::MatrixXd Random(int rows, int cols, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXd x(rows, cols);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = g(rng);
  return x;
}

TEST(ValueFitting, TabularFeaturesWithAnExactModelGiveThePolicysValue) {
  const int N = 6;
  Eigen::MatrixXd P = Random(N, N, 1).cwiseAbs();  // a random stochastic matrix
  for (int i = 0; i < N; ++i) P.row(i) /= P.row(i).sum();
  ValueProblem p;
  p.features = Eigen::MatrixXd::Identity(N, N);  // one-hot φ, one sample per state
  p.next_features = P;                           // E[φ(s′)] = P's row
  p.rewards = Random(N, 1, 2);
  p.gamma = 0.9;
  const Eigen::VectorXd v =
      (Eigen::MatrixXd::Identity(N, N) - p.gamma * P).partialPivLu().solve(p.rewards);
  for (ValueFit method : {ValueFit::kLstd, ValueFit::kBrm}) {
    Eigen::VectorXd w;
    std::string error;
    ASSERT_TRUE(FitValueWeights(method, p, 1e-12, &w, &error)) << error;
    EXPECT_LT((w - v).lpNorm<Eigen::Infinity>(), 1e-9);
  }
}

TEST(ValueFitting, AValueInTheFeatureSpanIsRecoveredByBoth) {
  ValueProblem p;
  p.features = Random(40, 5, 3);
  p.next_features = Random(40, 5, 4);
  p.gamma = 0.96;
  const Eigen::VectorXd w_true = Random(5, 1, 5);
  p.rewards = p.features * w_true - p.gamma * p.next_features * w_true;  // r = Φw − γPw
  for (ValueFit method : {ValueFit::kLstd, ValueFit::kBrm}) {
    Eigen::VectorXd w;
    std::string error;
    ASSERT_TRUE(FitValueWeights(method, p, 1e-12, &w, &error)) << error;
    EXPECT_LT((w - w_true).norm(), 1e-8);
  }
}

TEST(ValueFitting, BrmMinimisesTheResidualAndLstdZeroesItsProjection) {
  ValueProblem p;
  p.features = Random(50, 4, 6);
  p.next_features = Random(50, 4, 7);
  p.rewards = Random(50, 1, 8);  // no exact solution
  p.gamma = 0.9;
  const Eigen::MatrixXd C = p.features - p.gamma * p.next_features;
  Eigen::VectorXd brm, lstd;
  std::string error;
  ASSERT_TRUE(FitValueWeights(ValueFit::kBrm, p, 0.0, &brm, &error)) << error;
  ASSERT_TRUE(FitValueWeights(ValueFit::kLstd, p, 0.0, &lstd, &error)) << error;
  // BRM is the least-squares solution of C w ≈ r (QR, an independent solver).
  EXPECT_LT((brm - C.colPivHouseholderQr().solve(p.rewards)).norm(), 1e-10);
  EXPECT_LE((p.rewards - C * brm).norm(), (p.rewards - C * lstd).norm());
  EXPECT_LT((p.features.transpose() * (p.rewards - C * lstd)).norm(), 1e-10);
  EXPECT_GT((brm - lstd).norm(), 1e-3);  // the two differ off the span
}

TEST(ValueFitting, CrossValidationEqualsFoldFitsDoneDirectly) {
  ValueProblem p;
  p.features = Random(60, 6, 9);
  p.next_features = Random(60, 6, 10);
  p.rewards = Random(60, 1, 11);
  p.gamma = 0.96;
  std::vector<int> fold_of(60);
  for (int i = 0; i < 60; ++i) fold_of[i] = (i * 7) % 5;
  const Eigen::VectorXd lambdas = Eigen::Vector3d(1e-3, 0.1, 10.0);
  for (ValueFit method : {ValueFit::kLstd, ValueFit::kBrm}) {
    Eigen::VectorXd losses;
    std::string error;
    ASSERT_TRUE(CrossValidateValueLambda(method, p, lambdas, fold_of, 5, &losses, &error)) << error;
    for (int l = 0; l < 3; ++l) {
      double expected = 0.0;
      for (int f = 0; f < 5; ++f) {
        std::vector<int> train, test;
        for (int i = 0; i < 60; ++i) (fold_of[i] == f ? test : train).push_back(i);
        ValueProblem t{p.features(train, Eigen::all), p.next_features(train, Eigen::all),
                       p.rewards(train), p.gamma};
        Eigen::VectorXd w;
        ASSERT_TRUE(FitValueWeights(method, t, lambdas[l], &w, &error)) << error;
        const Eigen::VectorXd miss = p.rewards(test) + p.gamma * p.next_features(test, Eigen::all) * w -
                                     p.features(test, Eigen::all) * w;
        expected += miss.squaredNorm() / test.size() / 5.0;
      }
      EXPECT_NEAR(losses[l], expected, 1e-10 * expected) << l;
    }
  }
}

TEST(ValueFitting, ASingularSystemIsOneLineNotNaN) {
  ValueProblem p;
  p.features = Eigen::MatrixXd::Zero(10, 3);  // rank 0
  p.next_features = Eigen::MatrixXd::Zero(10, 3);
  p.rewards = Eigen::VectorXd::Ones(10);
  Eigen::VectorXd w;
  std::string error;
  EXPECT_FALSE(FitValueWeights(ValueFit::kLstd, p, 0.0, &w, &error));
  EXPECT_NE(error.find("singular"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos);
}

}  // namespace
}  // namespace cmerl
