// Every constrained lasso backend (backends/lasso.h), at its default options, against an exact
// reference: the optimum certified by the KKT conditions on the support and signs the backend
// returned, on Gaussian-kernel designs of 50 and more strongly correlated atoms (the condition
// number of XᵀX is 1e17 to 1e19). Coefficients to 1e-8.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <random>

#include "backends/kernel.h"
#include "backends/lasso.h"

namespace cmerl {
namespace {

// The exact optimum that certifies b, or nothing. On b's support S and signs s the optimum
// solves the KKT system [G_SS s; sᵀ 0][b_S; λ] = [c_S; radius] (solved here by full-pivot LU,
// independently of the backends' Cholesky); it is the unique optimum when G_SS is positive
// definite, its signs are s, λ > 0 and |c_j − (Gb)_j| < λ off S strictly (convexity).
std::optional<Eigen::VectorXd> CertifiedOptimum(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                                                double radius, const Eigen::VectorXd& b) {
  const Eigen::MatrixXd G = X.transpose() * X;
  const Eigen::VectorXd c = X.transpose() * y;
  std::vector<int> S;
  for (Eigen::Index j = 0; j < b.size(); ++j)
    if (b[j] != 0.0) S.push_back(static_cast<int>(j));
  const int k = static_cast<int>(S.size());
  if (k == 0) return std::nullopt;
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(k + 1, k + 1);
  Eigen::VectorXd rhs(k + 1);
  kkt.topLeftCorner(k, k) = G(S, S);
  for (int i = 0; i < k; ++i) kkt(i, k) = kkt(k, i) = b[S[i]] > 0 ? 1.0 : -1.0;
  rhs << c(S), radius;
  const Eigen::VectorXd solution = kkt.fullPivLu().solve(rhs);
  const double lambda = solution[k];
  if (Eigen::LLT<Eigen::MatrixXd>(G(S, S)).info() != Eigen::Success || !(lambda > 0.0))
    return std::nullopt;
  Eigen::VectorXd optimum = Eigen::VectorXd::Zero(b.size());
  for (int i = 0; i < k; ++i) {
    if (!(solution[i] * kkt(i, k) > 0.0)) return std::nullopt;
    optimum[S[i]] = solution[i];
  }
  const Eigen::VectorXd gradient = c - G * optimum;
  for (Eigen::Index j = 0; j < b.size(); ++j)
    if (optimum[j] == 0.0 && !(std::abs(gradient[j]) < lambda)) return std::nullopt;
  return optimum;
}

// p kernel features of m atoms on a line (correlated, as CCME's), and smooth targets.
Eigen::MatrixXd KernelDesign(int p, int m, double bandwidth) {
  RowMatrix centres(p, 1), atoms(m, 1);
  for (int i = 0; i < p; ++i) centres(i, 0) = -1.0 + 2.0 * i / (p - 1);
  for (int j = 0; j < m; ++j) atoms(j, 0) = -1.1 + 2.2 * j / (m - 1);
  RowMatrix g;
  GramMatrix({Eigen::VectorXd::Ones(1), bandwidth}, centres, atoms, &g);
  return g;
}

Eigen::MatrixXd Targets(const Eigen::MatrixXd& X, int q, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::MatrixXd Y(X.rows(), q);
  for (int i = 0; i < q; ++i) {
    Eigen::VectorXd w(X.cols());
    for (auto& x : w) x = n(rng);
    Y.col(i) = X * w;  // ‖w‖₁ ≈ 0.8 m: every radius below binds
    for (Eigen::Index r = 0; r < Y.rows(); ++r) Y(r, i) += 0.05 * n(rng);
  }
  return Y;
}

double LargestError(LassoType type, bool exact_finish, const Eigen::MatrixXd& X,
                    const Eigen::MatrixXd& Y, double radius) {
  LassoOptions o;  // the defaults, as a run uses them
  o.type = type;
  o.exact_finish = exact_finish;
  std::string error;
  auto lasso = CreateConstrainedLasso(o, &error);
  EXPECT_TRUE(lasso && lasso->Setup(X, &error)) << error;
  Eigen::MatrixXd B;
  LassoStats stats;
  EXPECT_TRUE(lasso->Solve(Y, radius, &B, &stats, &error)) << error;
  EXPECT_EQ(stats.not_exact, 0) << ToString(type);
  double largest = 0.0;
  for (Eigen::Index i = 0; i < Y.cols(); ++i) {
    const auto optimum = CertifiedOptimum(X, Y.col(i), radius, B.col(i));
    largest = std::max(largest, optimum ? (B.col(i) - *optimum).cwiseAbs().maxCoeff()
                                        : std::numeric_limits<double>::infinity());
  }
  return largest;
}

struct Design {
  int p, m;
  double bandwidth;
};

TEST(LassoExactTest, EveryBackendMatchesTheCertifiedOptimumOnKernelDesigns) {
  for (const auto& name : LassoNames()) {
    LassoType type;
    ASSERT_TRUE(FromString(name, &type));
    // admm_ceres solves with Ceres per column and iteration: one design for it.
    const std::vector<Design> designs =
        type == LassoType::kAdmmCeres
            ? std::vector<Design>{{60, 50, 0.3}}
            : std::vector<Design>{{60, 50, 0.3}, {120, 60, 0.2}, {200, 50, 0.4}};
    for (const Design& d : designs) {
      const Eigen::MatrixXd X = KernelDesign(d.p, d.m, d.bandwidth);
      const Eigen::MatrixXd Y = Targets(X, type == LassoType::kAdmmCeres ? 2 : 6, d.p + d.m);
      for (double radius : {0.5, 1.0, 3.0})
        EXPECT_LE(LargestError(type, true, X, Y, radius), 1e-8)
            << name << " on " << d.p << " x " << d.m << ", radius " << radius;
    }
  }
}

// Without the finish, coordinate descent at its default tolerance stops short of the optimum
// on these designs (with the wrong support, or far from its optimum): the finish, not the
// fixture, makes the test above pass.
TEST(LassoExactTest, CoordinateDescentAloneIsNotExact) {
  const Eigen::MatrixXd X = KernelDesign(200, 50, 0.4);
  const Eigen::MatrixXd Y = Targets(X, 6, 250);
  double largest = 0.0;
  for (double radius : {0.5, 1.0, 3.0})
    largest = std::max(largest, LargestError(LassoType::kCoordinateDescent, false, X, Y, radius));
  EXPECT_GT(largest, 1e-6);  // infinite when b's own support certifies no optimum
}

// The homotopy solves these binding problems itself (no coordinate sweep is spent on a fallback),
// and where it reaches the support coordinate descent's own iterations found, the finish makes
// the same KKT solve: the same bits. (Where coordinate descent's support fails the conditions,
// its finish takes the path's support in the path's order: both exact, as the test above
// shows, but not always the same last bits.)
TEST(LassoExactTest, HomotopySolvesAloneAndGivesCoordinateDescentsBitsOnItsSupport) {
  int shared = 0, columns = 0;
  for (const Design& d : std::vector<Design>{{60, 50, 0.3}, {120, 60, 0.2}, {200, 50, 0.4}}) {
    const Eigen::MatrixXd X = KernelDesign(d.p, d.m, d.bandwidth);
    const Eigen::MatrixXd Y = Targets(X, 6, d.p + d.m);
    for (double radius : {0.5, 1.0, 3.0}) {
      // Coordinate descent finished, coordinate descent's own iterate, the homotopy.
      Eigen::MatrixXd B[3];
      LassoStats stats[3];
      const LassoType types[3] = {LassoType::kCoordinateDescent, LassoType::kCoordinateDescent,
                                  LassoType::kHomotopy};
      for (int k = 0; k < 3; ++k) {
        LassoOptions o;
        o.type = types[k];
        o.exact_finish = k != 1;
        std::string error;
        auto lasso = CreateConstrainedLasso(o, &error);
        ASSERT_TRUE(lasso && lasso->Setup(X, &error)) << error;
        ASSERT_TRUE(lasso->Solve(Y, radius, &B[k], &stats[k], &error)) << error;
      }
      EXPECT_EQ(stats[2].iterations, 0) << "radius " << radius;
      for (Eigen::Index i = 0; i < Y.cols(); ++i, ++columns) {
        if (((B[1].col(i).array() != 0.0) != (B[2].col(i).array() != 0.0)).any()) continue;
        ++shared;
        EXPECT_TRUE((B[0].col(i).array() == B[2].col(i).array()).all())
            << d.p << " x " << d.m << ", radius " << radius << ", column " << i;
      }
    }
  }
  EXPECT_GE(2 * shared, columns);  // 50 of 54 here
}

}  // namespace
}  // namespace cmerl
