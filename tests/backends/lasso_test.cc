// The constrained lasso backends (backends/lasso.h) against independent references: brute force
// over the faces of the L1 ball on tiny problems, the KKT conditions, the penalised problem at
// the constrained solution's multiplier, and each other. Every backend runs every fixture.
#include "backends/lasso.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "backends/kernel.h"

namespace cmerl {
namespace {

double Objective(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::VectorXd& b) {
  return 0.5 * (X * b - y).squaredNorm();
}

Eigen::MatrixXd Gaussian(int rows, int cols, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = n(rng);
  return m;
}

// The optimum lies in the relative interior of one face of the ball (or inside it). On a face
// with sign pattern s (support S) it minimises the objective over the face's affine hull
// sᵀb_S = radius, a linear KKT system; a candidate counts when it lies on its face. The best
// counted candidate is the optimum. 3^m patterns: tiny m only.
double BruteForceOptimum(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, double radius) {
  const int m = static_cast<int>(X.cols());
  double best = std::numeric_limits<double>::infinity();
  const Eigen::VectorXd ls = X.colPivHouseholderQr().solve(y);
  if (ls.lpNorm<1>() <= radius) best = Objective(X, y, ls);
  int patterns = 1;
  for (int j = 0; j < m; ++j) patterns *= 3;
  for (int code = 1; code < patterns; ++code) {
    std::vector<int> support;
    Eigen::VectorXd sign = Eigen::VectorXd::Zero(m);
    for (int j = 0, c = code; j < m; ++j, c /= 3)
      if (c % 3) sign[j] = c % 3 == 1 ? 1.0 : -1.0, support.push_back(j);
    const int k = static_cast<int>(support.size());
    Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(k + 1, k + 1);
    Eigen::VectorXd rhs(k + 1);
    const Eigen::MatrixXd Xs = X(Eigen::all, support);
    kkt.topLeftCorner(k, k) = Xs.transpose() * Xs;
    for (int i = 0; i < k; ++i) kkt(i, k) = kkt(k, i) = sign[support[i]];
    rhs.head(k) = Xs.transpose() * y;
    rhs[k] = radius;
    const Eigen::VectorXd sol = kkt.fullPivLu().solve(rhs);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(m);
    bool on_face = true;
    for (int i = 0; i < k; ++i) {
      b[support[i]] = sol[i];
      on_face &= sol[i] * sign[support[i]] >= -1e-12;
    }
    if (on_face) best = std::min(best, Objective(X, y, b));
  }
  return best;
}

std::vector<LassoType> Types() {
  std::vector<LassoType> types;
  for (const auto& name : LassoNames()) {
    LassoType t;
    EXPECT_TRUE(FromString(name, &t));
    types.push_back(t);
  }
  return types;
}

Eigen::MatrixXd SolveWith(LassoType type, const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y,
                          double radius, LassoStats* stats = nullptr) {
  LassoOptions o;
  o.type = type;
  o.tolerance = type == LassoType::kCoordinateDescent ? 1e-14 : 1e-8;
  o.max_iterations = 1000000;
  std::string error;
  auto lasso = CreateConstrainedLasso(o, &error);
  EXPECT_TRUE(lasso) << error;
  EXPECT_TRUE(lasso->Setup(X, &error)) << error;
  Eigen::MatrixXd B;
  LassoStats local;
  EXPECT_TRUE(lasso->Solve(Y, radius, &B, stats ? stats : &local, &error)) << error;
  EXPECT_EQ((stats ? stats : &local)->not_converged, 0);
  return B;
}

// Kernel features of points on a line: strongly correlated atoms, like CCME's.
Eigen::MatrixXd KernelAtoms(int p, int m) {
  RowMatrix centres(p, 1), atoms(m, 1);
  for (int i = 0; i < p; ++i) centres(i, 0) = -1.0 + 2.0 * i / (p - 1);
  for (int j = 0; j < m; ++j) atoms(j, 0) = -1.2 + 2.4 * j / (m - 1);
  RowMatrix g;
  GramMatrix({Eigen::VectorXd::Ones(1), 0.3}, centres, atoms, &g);
  return g;
}

TEST(LassoTest, EveryBackendMatchesBruteForceOverTheBallsFaces) {
  for (LassoType type : Types()) {
    for (unsigned seed = 1; seed <= 6; ++seed) {
      const Eigen::MatrixXd X = Gaussian(7, 4, seed);
      const Eigen::MatrixXd Y = 2.0 * Gaussian(7, 2, 100 + seed);
      for (double radius : {0.3, 1.0, 2.5}) {
        const Eigen::MatrixXd B = SolveWith(type, X, Y, radius);
        for (Eigen::Index i = 0; i < Y.cols(); ++i) {
          const double reference = BruteForceOptimum(X, Y.col(i), radius);
          EXPECT_LE(B.col(i).lpNorm<1>(), radius * (1 + 1e-12));
          EXPECT_NEAR(Objective(X, Y.col(i), B.col(i)), reference, 1e-7 * (1 + reference))
              << ToString(type) << " seed " << seed << " radius " << radius;
        }
      }
    }
  }
}

// KKT of the constrained problem: with g = Xᵀ(y − Xb) and λ* = ‖g‖∞, every nonzero bⱼ has
// gⱼ = λ* sign(bⱼ), and ‖b‖₁ = radius whenever λ* > 0 (the constraint binds).
TEST(LassoTest, CoordinateDescentMeetsTheKktConditionsOnKernelAtoms) {
  const Eigen::MatrixXd X = KernelAtoms(30, 60);  // more atoms than rows: rank-deficient
  Eigen::MatrixXd Y = Gaussian(30, 8, 7);
  const Eigen::MatrixXd B = SolveWith(LassoType::kCoordinateDescent, X, Y, 1.0);
  for (Eigen::Index i = 0; i < Y.cols(); ++i) {
    const Eigen::VectorXd g = X.transpose() * (Y.col(i) - X * B.col(i));
    const double lambda = g.cwiseAbs().maxCoeff();
    ASSERT_GT(lambda, 1e-3);
    EXPECT_NEAR(B.col(i).lpNorm<1>(), 1.0, 1e-9);
    int nonzero = 0;
    for (Eigen::Index j = 0; j < B.rows(); ++j) {
      if (B(j, i) == 0.0) continue;
      ++nonzero;
      EXPECT_NEAR(g[j], lambda * (B(j, i) > 0 ? 1.0 : -1.0), 1e-4 * lambda) << "atom " << j;
    }
    EXPECT_GT(nonzero, 0);
    EXPECT_LT(nonzero, 30);  // sparse: the point of the lasso
  }
}

// The constrained solution at radius t solves the penalised problem at its multiplier λ*, and
// the penalised solution at λ solves the constrained problem at radius ‖b(λ)‖₁.
TEST(LassoTest, ConstrainedAndPenalisedFormsCorrespond) {
  const Eigen::MatrixXd X = KernelAtoms(15, 25);
  const Eigen::VectorXd y = Gaussian(15, 1, 11);
  const Eigen::MatrixXd B = SolveWith(LassoType::kCoordinateDescent, X, y, 0.8);
  const double lambda = (X.transpose() * (y - X * B.col(0))).cwiseAbs().maxCoeff();
  Eigen::VectorXd pen = Eigen::VectorXd::Zero(X.cols());
  ASSERT_LT(PenalisedLassoCoordinateDescent(X, y, lambda, 1e-14, 100000, &pen), 100000);
  EXPECT_NEAR(pen.lpNorm<1>(), 0.8, 1e-5);
  // λ* comes from the gradient of an inexact solution: both agree to about 1e-7 here.
  EXPECT_NEAR(Objective(X, y, pen), Objective(X, y, B.col(0)), 1e-6);

  Eigen::VectorXd b_lambda = Eigen::VectorXd::Zero(X.cols());
  PenalisedLassoCoordinateDescent(X, y, 0.05, 1e-14, 100000, &b_lambda);
  for (LassoType type : Types()) {
    const Eigen::MatrixXd C = SolveWith(type, X, y, b_lambda.lpNorm<1>());
    EXPECT_NEAR(Objective(X, y, C.col(0)), Objective(X, y, b_lambda), 1e-6) << ToString(type);
  }
}

// Small: admm_ceres runs one Ceres solve per column and iteration (about 0.5 ms each).
TEST(LassoTest, BackendsAgreeOnKernelAtoms) {
  const Eigen::MatrixXd X = KernelAtoms(15, 20);
  const Eigen::MatrixXd Y = Gaussian(15, 3, 3);
  const Eigen::MatrixXd reference = SolveWith(LassoType::kCoordinateDescent, X, Y, 1.0);
  for (LassoType type : Types())
    for (Eigen::Index i = 0; i < Y.cols(); ++i)
      EXPECT_NEAR(Objective(X, Y.col(i), SolveWith(type, X, Y, 1.0).col(i)),
                  Objective(X, Y.col(i), reference.col(i)), 1e-6)
          << ToString(type);
}

// A target inside the ball's image: b₀ with ‖b₀‖₁ < radius fits exactly.
TEST(LassoTest, AnInactiveConstraintFitsTheTarget) {
  const Eigen::MatrixXd X = Gaussian(10, 4, 5);
  Eigen::VectorXd b0(4);
  b0 << 0.2, -0.1, 0.0, 0.15;
  for (LassoType type : Types()) {
    const Eigen::MatrixXd B = SolveWith(type, X, X * b0, 1.0);
    EXPECT_LT((B.col(0) - b0).cwiseAbs().maxCoeff(), 1e-4) << ToString(type);
  }
  const Eigen::MatrixXd zero = SolveWith(LassoType::kCoordinateDescent, X, X * b0, 0.0);
  EXPECT_EQ(zero.cwiseAbs().maxCoeff(), 0.0);
}

TEST(LassoTest, BadInputsFailWithOneLine) {
  std::string error;
  LassoOptions bad;
  bad.tolerance = 0.0;
  EXPECT_FALSE(CreateConstrainedLasso(bad, &error));
  EXPECT_NE(error.find("tolerance"), std::string::npos);
  for (LassoType type : Types()) {
    LassoOptions o;
    o.type = type;
    auto lasso = CreateConstrainedLasso(o, &error);
    ASSERT_TRUE(lasso) << error;
    Eigen::MatrixXd X = Gaussian(5, 3, 1);
    X(2, 1) = std::nan("");
    error.clear();
    EXPECT_FALSE(lasso->Setup(X, &error));
    EXPECT_NE(error.find("NaN"), std::string::npos);
    ASSERT_TRUE(lasso->Setup(Gaussian(5, 3, 1), &error));
    Eigen::MatrixXd B;
    EXPECT_FALSE(lasso->Solve(Gaussian(4, 1, 2), 1.0, &B, nullptr, &error));
    EXPECT_NE(error.find("rows"), std::string::npos);
  }
  LassoType t;
  EXPECT_FALSE(FromString("lars", &t));
}

}  // namespace
}  // namespace cmerl
