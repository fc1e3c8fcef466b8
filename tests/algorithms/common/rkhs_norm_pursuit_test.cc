// Alg 24 (App. A.1.4) against the thesis's objective computed directly: each greedy choice
// must be the centre (with its best weight) whose addition leaves the smallest ‖h − f‖²_H,
// found by trying every remaining centre and minimising over w in closed form from the Gram
// matrix alone.
#include <gtest/gtest.h>

#include <random>

#include "algorithms/common/rkhs_norm_pursuit.h"
#include "backends/kernel.h"

namespace cmerl {
namespace {

struct Problem {
  Eigen::MatrixXd K, W;
};

Problem RandomProblem(int d, int p, unsigned seed) {
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> normal;
  RowMatrix X(d, 2);
  for (Eigen::Index i = 0; i < X.size(); ++i) X.data()[i] = normal(gen);
  RowMatrix K;
  GramMatrix({Eigen::Vector2d(1.0, 1.0), 0.8}, X, X, &K);
  Problem out{K, Eigen::MatrixXd(d, p)};
  for (Eigen::Index i = 0; i < out.W.size(); ++i) out.W.data()[i] = normal(gen);
  return out;
}

// ‖Σ_j c_j K(b_j, ·)‖²_H = tr(cᵀ K c).
double Norm2(const Eigen::MatrixXd& K, const Eigen::MatrixXd& c) {
  return (c.transpose() * K * c).trace();
}

TEST(RkhsNormPursuit, EveryChoiceIsTheBruteForceArgminOfTheRkhsResidual) {
  const Problem pr = RandomProblem(12, 3, 7);
  const RkhsNormPursuit fit = RkhsNormMatchingPursuit(pr.K, pr.W, 6);
  ASSERT_EQ(fit.basis.size(), 6u);
  Eigen::MatrixXd c = pr.W;  // h − f over the centres
  std::vector<bool> taken(12, false);
  for (size_t l = 0; l < fit.basis.size(); ++l) {
    // Brute force: for each remaining centre j, the best w minimises ‖(c − e_j w)‖²_H,
    // i.e. w = (K c)_j / K_jj; keep the j with the smallest norm after.
    int best = -1;
    double best_norm = 1e300;
    for (int j = 0; j < 12; ++j) {
      if (taken[j]) continue;
      const Eigen::RowVectorXd w = (pr.K.row(j) * c) / pr.K(j, j);
      Eigen::MatrixXd trial = c;
      trial.row(j) -= w;
      const double n = Norm2(pr.K, trial);
      if (n < best_norm) {
        best_norm = n;
        best = j;
      }
    }
    EXPECT_EQ(fit.basis[l], best) << "choice " << l;
    const Eigen::RowVectorXd w = (pr.K.row(best) * c) / pr.K(best, best);
    EXPECT_LT((fit.weights.row(static_cast<Eigen::Index>(l)) - w).norm(), 1e-10);
    c.row(best) -= w;
    taken[best] = true;
    EXPECT_NEAR(fit.residual[l], Norm2(pr.K, c), 1e-9 * Norm2(pr.K, pr.W));
    if (l > 0) {
      EXPECT_LE(fit.residual[l], fit.residual[l - 1] + 1e-12);
    }
  }
}

TEST(RkhsNormPursuit, ASparseFunctionIsRecoveredFromItsOwnCentres) {
  // h uses only centres 2 and 5 of an orthonormal dictionary (K = I): two steps make f = h.
  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(8, 2);
  W.row(2) << 1.0, -2.0;
  W.row(5) << 0.5, 0.25;
  const RkhsNormPursuit fit = RkhsNormMatchingPursuit(Eigen::MatrixXd::Identity(8, 8), W, 8);
  ASSERT_EQ(fit.basis, (std::vector<int>{2, 5}));  // then nothing lowers the residue: stop
  EXPECT_NEAR(fit.residual.back(), 0.0, 1e-14);
  EXPECT_LT((fit.weights.row(0) - W.row(2)).norm(), 1e-14);
}

}  // namespace
}  // namespace cmerl
