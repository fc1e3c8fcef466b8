// Vector-valued matching pursuit (algorithms/common/matching_pursuit.h) against independent
// references: an exhaustive least-squares search for each greedy pick, ridge and kernel
// interpolation solved directly, and per-component fits.
#include "algorithms/common/matching_pursuit.h"

#include <gtest/gtest.h>

#include <random>

#include "algorithms/common/cross_validation.h"
#include "backends/base/random.h"
#include "backends/kernel.h"

namespace cmerl {
namespace {

struct Problem {
  RowMatrix x;
  Eigen::MatrixXd y;
};

// f(t) = [sin t, cos t, t/3] plus noise at n points of [−3, 3] (thesis Fig 4.1's target).
Problem Curve(int n, double noise, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  std::normal_distribution<double> e(0.0, noise);
  Problem p{RowMatrix(n, 1), Eigen::MatrixXd(n, 3)};
  for (int i = 0; i < n; ++i) {
    const double t = u(rng);
    p.x(i, 0) = t;
    p.y.row(i) << std::sin(t) + e(rng), std::cos(t) + e(rng), t / 3 + e(rng);
  }
  return p;
}

Eigen::MatrixXd Dictionary(const RowMatrix& x, const RowMatrix& centres, double sigma) {
  RowMatrix g;
  GramMatrix({Eigen::VectorXd::Ones(1), sigma}, x, centres, &g);
  return g;
}

// Each pick, by brute force: the candidate whose least-squares weight leaves the smallest
// residue, min_w ‖R − g wᵀ‖², computed directly for every remaining candidate.
// Run with 40 points (the pursuit forms GᵀG once) and with 10 points, where 25 candidates are
// more than twice the points and Gᵀg comes from G at each element.
class GreedyPick : public ::testing::TestWithParam<int> {};

TEST_P(GreedyPick, EachGreedyPickIsTheExhaustiveArgmin) {
  const Problem p = Curve(GetParam(), 0.1, 1);
  const Eigen::MatrixXd G = Dictionary(p.x, Curve(25, 0.1, 7).x, 0.7);
  MatchingPursuitOptions o;
  o.max_basis = 8;
  const MatchingPursuitFit fit = VectorMatchingPursuit(G, p.y, o);
  ASSERT_EQ(fit.basis.size(), 8u);
  Eigen::MatrixXd R = p.y;
  std::vector<bool> taken(G.cols(), false);
  for (int step = 0; step < 8; ++step) {
    int best = -1;
    double best_loss = std::numeric_limits<double>::infinity();
    Eigen::RowVectorXd best_w;
    for (int j = 0; j < G.cols(); ++j) {
      if (taken[j]) continue;
      const Eigen::VectorXd g = G.col(j);
      const Eigen::RowVectorXd w = g.colPivHouseholderQr().solve(R);  // 1 × p
      const double loss = (R - g * w).squaredNorm();
      if (loss < best_loss) best = j, best_loss = loss, best_w = w;
    }
    EXPECT_EQ(fit.basis[step], best) << "step " << step;
    EXPECT_LT((fit.weights.row(step) - best_w).cwiseAbs().maxCoeff(), 1e-10);
    taken[best] = true;
    R -= G.col(best) * best_w;
  }
  EXPECT_NEAR(fit.loss, 0.5 * R.squaredNorm(), 1e-10);
}
INSTANTIATE_TEST_SUITE_P(MatchingPursuitTest, GreedyPick, ::testing::Values(40, 10));

// With the whole dictionary and backfitting, the fit is ridge regression on every column,
// W = (GᵀG + λI)⁻¹GᵀY, whatever order the basis was found in; with G the training Gram matrix
// and λ → 0 it interpolates, as kernel ridge regression (K + μI)⁻¹Y does as μ → 0.
TEST(MatchingPursuitTest, WholeDictionaryWithBackfittingIsRidgeAndKernelRegression) {
  const Problem p = Curve(30, 0.05, 2);
  const Eigen::MatrixXd K = Dictionary(p.x, p.x, 0.15);  // narrow: K well conditioned
  MatchingPursuitOptions o;
  o.max_basis = 30;
  o.backfit_every = 7;
  o.backfit_ridge = 1e-3;
  const MatchingPursuitFit fit = VectorMatchingPursuit(K, p.y, o);
  ASSERT_EQ(fit.basis.size(), 30u);
  Eigen::MatrixXd normal = K.transpose() * K;
  normal.diagonal().array() += 1e-3;
  const Eigen::MatrixXd ridge = normal.ldlt().solve(K.transpose() * p.y);
  const Problem test = Curve(50, 0.0, 3);
  const Eigen::MatrixXd Gt = Dictionary(test.x, p.x, 0.15);
  EXPECT_LT((PredictMatchingPursuit(fit, Gt) - Gt * ridge).cwiseAbs().maxCoeff(), 1e-9);

  // Interpolation: equispaced centres 0.21 apart at σ = 0.1 keep K (and K²) well conditioned.
  Problem grid = Curve(30, 0.05, 2);
  for (int i = 0; i < 30; ++i) grid.x(i, 0) = -3.0 + 6.0 * i / 29;
  const Eigen::MatrixXd Kg = Dictionary(grid.x, grid.x, 0.1);
  o.backfit_ridge = 1e-12;
  const MatchingPursuitFit interp = VectorMatchingPursuit(Kg, grid.y, o);
  Eigen::MatrixXd Km = Kg;
  Km.diagonal().array() += 1e-12;
  const Eigen::MatrixXd Gg = Dictionary(test.x, grid.x, 0.1);
  const Eigen::MatrixXd krr = Gg * Km.ldlt().solve(grid.y);
  EXPECT_LT((PredictMatchingPursuit(interp, Gg) - krr).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT(interp.loss, 1e-12);
}

// On one basis, the vector-valued backfit equals each component fitted by itself.
TEST(MatchingPursuitTest, VectorTargetFitsAsWellAsItsComponentsSeparately) {
  const Problem p = Curve(200, 0.1, 4);
  const Eigen::MatrixXd G = Dictionary(p.x, p.x.topRows(100), 0.5);
  MatchingPursuitOptions o;
  o.max_basis = 12;
  o.backfit_every = 12;
  const MatchingPursuitFit joint = VectorMatchingPursuit(G, p.y, o);
  const Eigen::MatrixXd psi = G(Eigen::all, joint.basis);
  double separate = 0.0;
  for (int c = 0; c < 3; ++c) {
    Eigen::MatrixXd normal = psi.transpose() * psi;
    normal.diagonal().array() += o.backfit_ridge;
    const Eigen::VectorXd w = normal.ldlt().solve(psi.transpose() * p.y.col(c));
    separate += 0.5 * (psi * w - p.y.col(c)).squaredNorm();
  }
  EXPECT_NEAR(joint.loss, separate, 1e-9 * separate);
}

TEST(MatchingPursuitTest, StopsAtTheToleranceAndWhenNothingHelps) {
  const Problem p = Curve(60, 0.1, 5);
  const Eigen::MatrixXd G = Dictionary(p.x, p.x, 0.5);
  MatchingPursuitOptions o;
  o.max_basis = 60;
  o.tolerance = 0.05 * 0.5 * p.y.squaredNorm();
  const MatchingPursuitFit fit = VectorMatchingPursuit(G, p.y, o);
  EXPECT_LE(fit.loss, o.tolerance);
  EXPECT_LT(fit.basis.size(), 60u);
  const MatchingPursuitFit none = VectorMatchingPursuit(G, Eigen::MatrixXd::Zero(60, 3), o);
  EXPECT_TRUE(none.basis.empty());
}

// Data drawn from a kernel expansion at σ = 0.5: CV prefers that dictionary to far narrower
// or wider ones.
TEST(MatchingPursuitTest, CrossValidationPicksTheGeneratingBandwidth) {
  std::mt19937_64 gen(6);
  std::normal_distribution<double> e(0.0, 1.0);
  Problem p = Curve(300, 0.0, 6);
  RowMatrix centres(8, 1);
  for (int i = 0; i < 8; ++i) centres(i, 0) = -3.0 + 6.0 * i / 7;
  Eigen::MatrixXd coef(8, 2);
  for (int i = 0; i < 8; ++i) coef.row(i) << e(gen), e(gen);
  Eigen::MatrixXd y = Dictionary(p.x, centres, 0.5) * coef;
  for (Eigen::Index i = 0; i < y.size(); ++i) y.data()[i] += 0.05 * e(gen);
  std::vector<Eigen::MatrixXd> dictionaries;
  for (double s : {0.05, 0.5, 5.0}) dictionaries.push_back(Dictionary(p.x, p.x.topRows(150), s));
  Rng rng(7);
  MatchingPursuitOptions o;
  o.max_basis = 20;
  const Eigen::VectorXd err = CrossValidateDictionaries(dictionaries, y, AssignFolds(300, 5, rng), 5, o);
  Eigen::Index best;
  err.minCoeff(&best);
  EXPECT_EQ(best, 1) << err.transpose();
}


// The (dictionary, ridge) CV against the plain CV run once per ridge: with the only backfit at
// the end, one pursuit and one eigendecomposition per fold must give every ridge's error as a
// whole pursuit backfitted at that ridge does (the plain CV solves it by LDLᵀ); with backfits
// along the way, the fallback is that loop itself. Tolerance 1e-9 relative (ridges ≥ 1e-3).
TEST(MatchingPursuitTest, RidgeCrossValidationIsThePlainOnePerRidge) {
  const Problem p = Curve(240, 0.1, 11);
  std::vector<Eigen::MatrixXd> dictionaries;
  for (double s : {0.1, 0.4, 2.0}) dictionaries.push_back(Dictionary(p.x, p.x.topRows(120), s));
  Rng rng(12);
  const std::vector<int> folds = AssignFolds(240, 5, rng);
  const Eigen::VectorXd ridges{{1e-3, 1e-1, 10.0}};
  for (int backfit_every : {30, 10}) {
    MatchingPursuitOptions o;
    o.max_basis = 30;
    o.backfit_every = backfit_every;
    const Eigen::MatrixXd joint =
        CrossValidateDictionariesAndRidges(dictionaries, p.y, folds, 5, o, ridges);
    ASSERT_EQ(joint.rows(), 3);
    ASSERT_EQ(joint.cols(), 3);
    for (Eigen::Index l = 0; l < ridges.size(); ++l) {
      o.backfit_ridge = ridges[l];
      const Eigen::VectorXd plain = CrossValidateDictionaries(dictionaries, p.y, folds, 5, o);
      for (Eigen::Index k = 0; k < 3; ++k)
        EXPECT_NEAR(joint(k, l), plain[k], 1e-9 * plain[k])
            << "backfit_every " << backfit_every << ", dictionary " << k << ", ridge " << ridges[l];
    }
  }
}

}  // namespace
}  // namespace cmerl
