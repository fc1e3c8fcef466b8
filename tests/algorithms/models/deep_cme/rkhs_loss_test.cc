// The deep CMEs' last-layer loss against its definition computed by hand (α, then the RKHS
// distance in feature space), and its gradient against central differences.
#include "algorithms/models/deep_cme/rkhs_loss.h"

#include <gtest/gtest.h>

#include "algorithms/models/deep_cme/top_n_max.h"
#include "backends/base/random.h"

namespace cmerl {
namespace {

struct Problem {
  RowMatrix psi, W, L_cs;
  Eigen::MatrixXd L_CC;
};

// C and the successors as points, so L_CC and L_cs come from one kernel and the loss is a
// true squared RKHS distance.
Problem MakeProblem(int B, int d, int m, Rng& rng) {
  Problem p;
  auto random = [&](int r, int c, double s) {
    RowMatrix x(r, c);
    for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = s * StandardNormal(rng);
    return x;
  };
  p.psi = random(B, d, 1.0).cwiseAbs();  // ReLU features are non-negative
  p.W = random(m, d + 1, 0.8);
  const RowMatrix C = random(m, 2, 1.0), S = random(B, 2, 1.0);
  const GaussianKernel L{Eigen::VectorXd::Ones(2), 0.9};
  RowMatrix g;
  GramMatrix(L, C, C, &g);
  p.L_CC = g;
  GramMatrix(L, S, C, &p.L_cs);
  return p;
}

double ReferenceLoss(const Problem& p, int kept) {
  const Eigen::Index B = p.psi.rows(), d = p.psi.cols(), m = p.W.rows();
  double loss = 0.0;
  for (Eigen::Index b = 0; b < B; ++b) {
    const Eigen::VectorXd h = p.W.leftCols(d) * p.psi.row(b).transpose() + p.W.col(d);
    const TopNMaxResult t = TopNMax(h, kept);
    Eigen::VectorXd a = Eigen::VectorXd::Zero(m);
    a(t.index) = t.probability;
    loss += 0.5 * (a.dot(p.L_CC * a) - 2.0 * a.dot(p.L_cs.row(b).transpose()) + 1.0);
  }
  return loss / static_cast<double>(B);
}

void ExpectGradientMatches(int kept) {
  Rng rng(7);
  Problem p = MakeProblem(3, 4, 9, rng);
  const RkhsLossGradient g = ComputeRkhsLoss(p.psi, p.W, p.L_CC, p.L_cs, kept);
  EXPECT_NEAR(g.loss, ReferenceLoss(p, kept), 1e-14);
  RowMatrix dense_W = RowMatrix::Zero(p.W.rows(), p.W.cols());
  dense_W(g.active, Eigen::all) = g.W;
  const double h = 1e-6;
  for (Eigen::Index i = 0; i < p.W.size(); ++i) {
    Problem plus = p, minus = p;
    plus.W.data()[i] += h;
    minus.W.data()[i] -= h;
    const double fd = (ReferenceLoss(plus, kept) - ReferenceLoss(minus, kept)) / (2 * h);
    EXPECT_NEAR(dense_W.data()[i], fd, 1e-8) << "W entry " << i;
  }
  for (Eigen::Index i = 0; i < p.psi.size(); ++i) {
    Problem plus = p, minus = p;
    plus.psi.data()[i] += h;
    minus.psi.data()[i] -= h;
    const double fd = (ReferenceLoss(plus, kept) - ReferenceLoss(minus, kept)) / (2 * h);
    EXPECT_NEAR(g.psi.data()[i], fd, 1e-8) << "psi entry " << i;
  }
}

TEST(RkhsLossTest, SoftmaxLossAndGradientMatchTheDefinition) { ExpectGradientMatches(100); }

// With a kernel whose feature map is explicit, L(x, y) = xᵀy on unit vectors of R³ (so that
// L(s′, s′) = 1, as the loss assumes), the loss is the mean of ½‖Σ_j α_j c_j − s′_b‖²,
// computed here as a distance between vectors rather than as a quadratic form in L.
TEST(RkhsLossTest, IsTheSquaredDistanceInAnExplicitFeatureSpace) {
  Rng rng(11);
  Problem p = MakeProblem(4, 3, 7, rng);
  auto unit_rows = [&](int rows) {
    RowMatrix x(rows, 3);
    for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = StandardNormal(rng);
    x.rowwise().normalize();
    return x;
  };
  const RowMatrix C = unit_rows(7), S = unit_rows(4);
  p.L_CC = C * C.transpose();
  p.L_cs = S * C.transpose();
  for (const int kept : {100, 3}) {
    const RkhsLossGradient g = ComputeRkhsLoss(p.psi, p.W, p.L_CC, p.L_cs, kept);
    double distance = 0.0;
    for (Eigen::Index b = 0; b < 4; ++b) {
      const Eigen::VectorXd h = p.W.leftCols(3) * p.psi.row(b).transpose() + p.W.col(3);
      const TopNMaxResult t = TopNMax(h, kept);
      Eigen::Vector3d embedded = Eigen::Vector3d::Zero();
      for (size_t j = 0; j < t.index.size(); ++j)
        embedded += t.probability[j] * C.row(t.index[j]).transpose();
      distance += 0.5 * (embedded - S.row(b).transpose()).squaredNorm();
    }
    EXPECT_NEAR(g.loss, distance / 4, 1e-14) << "N = " << kept;
  }
}

TEST(RkhsLossTest, TopNMaxLossAndGradientMatchTheDefinition) { ExpectGradientMatches(3); }

// Only rows some sample kept are active, and with N = 1 each sample activates one row.
TEST(RkhsLossTest, ActiveRowsAreTheUnionOfTheKeptOnes) {
  Rng rng(9);
  Problem p = MakeProblem(5, 4, 30, rng);
  const RkhsLossGradient g = ComputeRkhsLoss(p.psi, p.W, p.L_CC, p.L_cs, 1);
  EXPECT_GE(g.active.size(), 1u);
  EXPECT_LE(g.active.size(), 5u);
  EXPECT_TRUE(std::is_sorted(g.active.begin(), g.active.end()));
  // α = e_j for the one kept row: its softmax has no slope, so no gradient flows at all.
  EXPECT_EQ(g.W.lpNorm<Eigen::Infinity>(), 0.0);
}

}  // namespace
}  // namespace cmerl
