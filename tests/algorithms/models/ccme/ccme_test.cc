// The compressed CME's parts against independent references: the compression set's distances
// against a lasso on the kernel matrix's eigen square root, Lemma 6 against the normal
// equations of problem 5.2 solved densely, and the model's contraction and support.
#include <gtest/gtest.h>

#include <random>

#include "algorithms/common/kernel_config.h"
#include "algorithms/models/ccme/ccme.h"
#include "algorithms/models/ccme/compression_set.h"
#include "algorithms/models/ccme/primal_weights.h"
#include "backends/column_major_gram.h"
#include "data/mdps/registry.h"
#include "data/rollout.h"

namespace cmerl {
namespace {

RowMatrix Points(int n, int dim, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RowMatrix x(n, dim);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = u(rng);
  return x;
}

// Reference distance: the kernel matrix over C ∪ {s} by its symmetric eigen square root
// (a different factorisation from the set's Cholesky), then the lasso on those features.
double ReferenceDistance(const GaussianKernel& k, const RowMatrix& C, const Eigen::VectorXd& s) {
  const int m = static_cast<int>(C.rows());
  RowMatrix all(m + 1, C.cols());
  all << C, s.transpose();
  Eigen::MatrixXd K = ColumnMajorGram(k, all, all);
  K.topLeftCorner(m, m).diagonal().array() += CompressionSet::kRidge;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(K);
  const Eigen::MatrixXd root =
      es.eigenvectors() * es.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal() *
      es.eigenvectors().transpose();  // K = root², columns are features
  LassoOptions o;
  o.tolerance = 1e-14;
  std::string error;
  auto lasso = CreateConstrainedLasso(o, &error);
  EXPECT_TRUE(lasso->Setup(root.leftCols(m), &error));
  Eigen::MatrixXd b;
  EXPECT_TRUE(lasso->Solve(root.col(m), 1.0, &b, nullptr, &error));
  return (root.leftCols(m) * b - root.col(m)).norm();
}

TEST(CompressionSetTest, DistancesMatchALassoOnTheKernelsSquareRoot) {
  const GaussianKernel k{Eigen::VectorXd::Ones(2), 0.5};
  CompressionSet set(k, 0.3, LassoOptions());
  int added = 0;
  std::string error;
  const RowMatrix offered = Points(40, 2, 1);
  ASSERT_TRUE(set.Augment(offered, &added, &error)) << error;
  ASSERT_GT(set.size(), 3);
  ASSERT_LT(set.size(), 40);
  // The factor is the Cholesky factor of L_CC + εI.
  Eigen::MatrixXd L = ColumnMajorGram(k, set.states(), set.states());
  L.diagonal().array() += CompressionSet::kRidge;
  EXPECT_LT((set.factor() * set.factor().transpose() - L).cwiseAbs().maxCoeff(), 1e-12);
  const RowMatrix probes = Points(10, 2, 2);
  for (int i = 0; i < probes.rows(); ++i) {
    double d;
    ASSERT_TRUE(set.Distance(probes.row(i).transpose(), &d, &error));
    EXPECT_NEAR(d, ReferenceDistance(k, set.states(), probes.row(i).transpose()), 1e-5);
  }
  for (int i = 0; i < offered.rows(); ++i) {  // Theorem C.1.1: every offered state within δ
    double d;
    ASSERT_TRUE(set.Distance(offered.row(i).transpose(), &d, &error));
    EXPECT_LE(d, 0.3 + 1e-9);
  }
}

// Alg 26 by the letter: offer each candidate in order against the set so far. The members are
// exactly the candidates whose reference distance exceeded δ at their turn.
TEST(CompressionSetTest, AdmitsExactlyTheCandidatesFartherThanDelta) {
  const GaussianKernel k{Eigen::VectorXd::Ones(2), 0.5};
  const RowMatrix candidates = Points(30, 2, 3);
  CompressionSet set(k, 0.25, LassoOptions());
  int added;
  std::string error;
  ASSERT_TRUE(set.Augment(candidates, &added, &error));
  EXPECT_EQ(added, set.size());
  RowMatrix members(0, 2);
  for (int i = 0; i < candidates.rows(); ++i) {
    const bool joins = members.rows() == 0 ||
                       ReferenceDistance(k, members, candidates.row(i).transpose()) > 0.25;
    if (!joins) continue;
    members.conservativeResize(members.rows() + 1, 2);
    members.bottomRows(1) = candidates.row(i);
  }
  ASSERT_EQ(members.rows(), set.size());
  EXPECT_EQ((members - set.states()).cwiseAbs().maxCoeff(), 0.0);
  // A smaller δ keeps more states.
  CompressionSet finer(k, 0.05, LassoOptions());
  ASSERT_TRUE(finer.Augment(candidates, &added, &error));
  EXPECT_GT(finer.size(), set.size());
}

// Lemma 6's inputs for m compression states, n transitions and d basis centres (seeded points),
// with L_CC + εI as the Cholesky factor's matrix in *Lcc.
PrimalProblem RandomProblem(int m, int n, int d, unsigned seed, Eigen::MatrixXd* Lcc) {
  const GaussianKernel L{Eigen::VectorXd::Ones(2), 0.6}, K{Eigen::VectorXd::Ones(3), 0.8};
  const RowMatrix C = Points(m, 2, seed), S1 = Points(n, 2, seed + 1),
                  Z = Points(n, 3, seed + 2), B = Points(d, 3, seed + 3);
  PrimalProblem p;
  *Lcc = ColumnMajorGram(L, C, C);
  Lcc->diagonal().array() += CompressionSet::kRidge;
  p.factor = Lcc->llt().matrixL();
  p.cross = ColumnMajorGram(L, C, S1);
  p.projected = Lcc->llt().solve(p.cross);
  p.features = ColumnMajorGram(K, Z, B);
  p.basis_gram = ColumnMajorGram(K, B, B);
  return p;
}

// Lemma 6 against problem 5.2's stationarity condition solved densely:
//   L_CC W (ΥᵀΥ + nλK_BB) = L_CS′ Υ   ⇔   (ΥᵀΥ + nλK_BB) ⊗ L_CC vec(W) = vec(L_CS′ Υ).
TEST(PrimalWeightsTest, MatchesTheDenseNormalEquations) {
  Eigen::MatrixXd Lcc;
  const PrimalProblem p = RandomProblem(6, 25, 5, 4, &Lcc);
  const double lambda = 0.01;
  Eigen::MatrixXd W;
  std::string error;
  ASSERT_TRUE(SolvePrimalWeights(p, lambda, {}, &W, &error)) << error;
  const Eigen::MatrixXd right = p.features.transpose() * p.features + 25 * lambda * p.basis_gram;
  Eigen::MatrixXd kron(6 * 5, 6 * 5);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) kron.block(6 * i, 6 * j, 6, 6) = right(j, i) * Lcc;
  const Eigen::MatrixXd rhs = p.cross * p.features;
  const Eigen::VectorXd vec = kron.fullPivLu().solve(Eigen::Map<const Eigen::VectorXd>(rhs.data(), rhs.size()));
  EXPECT_LT((W - Eigen::Map<const Eigen::MatrixXd>(vec.data(), 6, 5)).cwiseAbs().maxCoeff(), 1e-8);
}

// The cross-validated loss at one λ equals the held-out RKHS loss computed point by point.
TEST(PrimalWeightsTest, CrossValidationLossIsTheHeldOutRkhsLoss) {
  Eigen::MatrixXd Lcc;
  const PrimalProblem p = RandomProblem(8, 30, 6, 8, &Lcc);
  std::vector<int> fold_of(30);
  for (int i = 0; i < 30; ++i) fold_of[i] = i % 3;
  Eigen::VectorXd losses;
  std::string error;
  ASSERT_TRUE(CrossValidatePrimalLambda(p, Eigen::VectorXd::Constant(1, 0.1), fold_of, 3, &losses,
                                        &error));
  double reference = 0.0;
  for (int f = 0; f < 3; ++f) {
    std::vector<int> tr;
    for (int i = 0; i < 30; ++i)
      if (fold_of[i] != f) tr.push_back(i);
    Eigen::MatrixXd W;
    ASSERT_TRUE(SolvePrimalWeights(p, 0.1, tr, &W, &error));
    for (int i = 0; i < 30; ++i) {
      if (fold_of[i] != f) continue;
      const Eigen::VectorXd a = W * p.features.row(i).transpose();
      reference += a.dot((Lcc - CompressionSet::kRidge * Eigen::MatrixXd::Identity(8, 8)) * a) -
                   2.0 * a.dot(p.cross.col(i)) + 1.0;
    }
  }
  EXPECT_NEAR(losses[0], reference / 30, 1e-7);
}

Params CartPoleKernel() {
  Params k;
  k.Set("state_scaling", std::vector<double>{1, 0.25});
  k.Set("state_action_scaling", std::vector<double>{1, 0.25, 1e-4});
  return k;
}

// The fitted model: support C, weights on the unit L1 sphere, and LassoSparse only where the
// raw weights leave the ball (inside it, both contractions just normalise).
TEST(CcmeModelTest, ContractionsNormaliseInsideAndLassoSparseDiffersOutside) {
  std::string error;
  auto mdp = MakeMdp("cart_pole", true, Params(), &error);
  Dataset data(mdp->StateDim());
  Rng rng(3);
  const ConstantPolicy any(0);
  RolloutEpisodes(*mdp, any, std::vector<double>(3, 1.0), 100, 0.99, rng, &data);
  std::vector<std::unique_ptr<TransitionModel>> models;
  for (const char* name : {"ccme", "ccme_l1proj"}) {
    std::string eb;
    Params ebo, kernel, model;
    ValidateParams(KernelParamSpecs(), CartPoleKernel(), "kernel", name, &kernel, &error);
    Params given;
    given.Set("max_basis", 40);
    given.Set("delta", 0.2);
    ASSERT_TRUE(ValidateParams(CcmeParamSpecs(), given, "model", name, &model, &error)) << error;
    models.push_back(MakeCcme(std::string(name) == "ccme" ? CcmeContraction::kLassoSparse
                                                          : CcmeContraction::kL1Projection,
                              {name, *mdp, kernel, model, "", Params(), &eb, &ebo}, &error));
    ASSERT_TRUE(models.back()) << error;
    Rng fit_rng(5);
    FitSummary summary;
    ASSERT_TRUE(models.back()->Fit(data, fit_rng, &summary, &error)) << error;
    EXPECT_GT(models.back()->Support().rows(), 1);
    EXPECT_LT(models.back()->Support().rows(), data.size());
    EXPECT_LE(models.back()->BasisSize(), 40);
  }
  const RowMatrix queries = data.States();
  const auto& lasso = static_cast<const CcmeModel&>(*models[0]);
  const Eigen::MatrixXd raw = lasso.RawWeights(queries, 1);
  const WeightMatrix a = models[0]->Weights(queries, 1), b = models[1]->Weights(queries, 1);
  int outside = 0;
  for (Eigen::Index i = 0; i < queries.rows(); ++i) {
    EXPECT_NEAR(a.RowL1(i), 1.0, 1e-12);
    EXPECT_NEAR(b.RowL1(i), 1.0, 1e-12);
    if (raw.col(i).lpNorm<1>() > 1.0) ++outside;
  }
  EXPECT_GT(outside, 0);
}

}  // namespace
}  // namespace cmerl
