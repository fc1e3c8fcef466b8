// LearnKernelBasis (algorithms/common/kernel_basis.h): the (σ, ridge) pair it keeps is the
// argmin of the joint cross-validation run directly, and its weights are the ridge solve on
// the chosen centres at that ridge (eq. 4.8) computed here by LLT.
#include "algorithms/common/kernel_basis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "algorithms/common/cross_validation.h"

namespace cmerl {
namespace {

KernelBasisProblem Curve(int n) {
  std::mt19937_64 gen(31);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  std::normal_distribution<double> e(0.0, 0.1);
  KernelBasisProblem p;
  p.points.resize(n, 1);
  p.targets.resize(n, 2);
  for (int i = 0; i < n; ++i) {
    const double t = u(gen);
    p.points(i, 0) = t;
    p.targets.row(i) << std::sin(t) + e(gen), std::cos(2 * t) + e(gen);
  }
  p.fresh = p.points;
  p.scaling = Eigen::VectorXd::Ones(1);
  p.bandwidths = Eigen::VectorXd{{0.3, 3.0}};
  return p;
}

TEST(KernelBasisTest, CrossValidatesTheRidgeWithTheBandwidthAndBackfitsAtIt) {
  KernelBasisProblem p = Curve(300);
  p.ridges = Eigen::VectorXd{{1e-8, 1e-2, 1.0}};
  MatchingPursuitOptions o;
  o.max_basis = 120;
  o.backfit_every = 120;
  Rng rng(41);
  KernelBasis basis;
  std::string error;
  ASSERT_TRUE(LearnKernelBasis(p, o, rng, &basis, &error)) << error;

  Rng again(41);
  std::vector<Eigen::MatrixXd> dictionaries;
  for (double s : p.bandwidths) {
    RowMatrix g;
    GramMatrix({p.scaling, s}, p.points, p.fresh, &g);
    dictionaries.emplace_back(g);
  }
  Eigen::Index k, l;
  CrossValidateDictionariesAndRidges(dictionaries, p.targets, AssignFolds(300, 5, again), 5, o,
                                     p.ridges)
      .minCoeff(&k, &l);
  EXPECT_EQ(basis.bandwidth, p.bandwidths[k]);
  EXPECT_EQ(basis.ridge, p.ridges[l]);

  RowMatrix psi;
  GramMatrix({p.scaling, basis.bandwidth}, p.points, basis.centres, &psi);
  Eigen::MatrixXd normal = psi.transpose() * psi;
  normal.diagonal().array() += basis.ridge;
  const Eigen::MatrixXd direct = normal.llt().solve(psi.transpose() * p.targets);
  EXPECT_LT((basis.weights - direct).norm(), 1e-8 * direct.norm());
}

TEST(KernelBasisTest, WithoutRidgesTheOptionsRidgeStands) {
  KernelBasisProblem p = Curve(200);
  MatchingPursuitOptions o;
  o.max_basis = 40;
  o.backfit_every = 40;
  o.backfit_ridge = 1e-3;
  Rng rng(5);
  KernelBasis basis;
  std::string error;
  ASSERT_TRUE(LearnKernelBasis(p, o, rng, &basis, &error)) << error;
  EXPECT_EQ(basis.ridge, 1e-3);
  EXPECT_EQ(basis.centres.rows(), 40);
}

}  // namespace
}  // namespace cmerl
