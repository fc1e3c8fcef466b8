#include "backends/kernel_system.h"

#include <gtest/gtest.h>

#include "backends/base/random.h"
#include "backends/incomplete_cholesky.h"
#include "backends/tapered_kernel.h"

namespace cmerl {
namespace {

// A random symmetric positive semi-definite K with eigenvalues 1 .. 1e-4: Q diag(logspace) Qᵀ.
Eigen::MatrixXd RandomSpd(int n, std::uint64_t seed) {
  Rng rng(seed);
  Eigen::MatrixXd g(n, n);
  for (int i = 0; i < n * n; ++i) g.data()[i] = StandardNormal(rng);
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(g);
  const Eigen::MatrixXd q = qr.householderQ();
  Eigen::VectorXd d(n);
  for (int i = 0; i < n; ++i) d[i] = std::pow(10.0, -4.0 * i / (n - 1));
  return q * d.asDiagonal() * q.transpose();
}

Eigen::MatrixXd RandomMatrix(int r, int c, std::uint64_t seed) {
  Rng rng(seed);
  Eigen::MatrixXd m(r, c);
  for (int i = 0; i < r * c; ++i) m.data()[i] = StandardNormal(rng);
  return m;
}

// Points uniform in [−1.5, 1.5]³.
RowMatrix RandomPoints(int n, std::uint64_t seed) {
  Rng rng(seed);
  RowMatrix x(n, 3);
  for (int i = 0; i < x.size(); ++i) x.data()[i] = Uniform(rng, -1.5, 1.5);
  return x;
}

// The Gaussian Gram entry by entry: independent of the blocked builder.
Eigen::MatrixXd NaiveGram(const GaussianKernel& k, const RowMatrix& X, const RowMatrix& Y) {
  Eigen::MatrixXd g(X.rows(), Y.rows());
  for (Eigen::Index i = 0; i < X.rows(); ++i)
    for (Eigen::Index j = 0; j < Y.rows(); ++j)
      g(i, j) = std::exp(-((X.row(i) - Y.row(j)).array().square() * k.scaling.transpose().array()).sum() /
                         (2 * k.bandwidth * k.bandwidth));
  return g;
}

Eigen::MatrixXd Shifted(Eigen::MatrixXd K, double ridge) {
  K.diagonal().array() += ridge;
  return K;
}

// tr(K − GGᵀ)/κ · ‖X̂‖: the incomplete Cholesky's a-priori bound on ‖X̂ − X‖ (its header).
double LowRankBound(const KernelSystem& s, const Eigen::MatrixXd& K, double ridge,
                    const Eigen::MatrixXd& x_hat) {
  const auto& g = dynamic_cast<const IncompleteCholeskySystem&>(s).factor();
  const double trace = K.trace() - g.squaredNorm();
  return std::max(trace, 0.0) / ridge * x_hat.norm();
}

constexpr double kRidge = 1e-3;

class KernelSystemTest : public ::testing::TestWithParam<KernelSystemType> {
 protected:
  std::unique_ptr<KernelSystem> Make() const {
    KernelSystemOptions o;
    o.type = GetParam();
    return CreateKernelSystem(o);
  }
  bool LowRank() const { return GetParam() == KernelSystemType::kIncompleteCholesky; }
  // Allowed ‖X̂ − X‖_F: 1e-10 relative for the exact solves (the matrix path is exact for
  // cholmod too), the computed bound for the low-rank one.
  double Allowed(const KernelSystem& s, const Eigen::MatrixXd& K, const Eigen::MatrixXd& x_hat,
                 const Eigen::MatrixXd& ref) const {
    const double exact = 1e-10 * ref.norm();
    return LowRank() ? exact + LowRankBound(s, K, kRidge, x_hat) : exact;
  }
};

TEST_P(KernelSystemTest, SolvesLikeADenseReference) {
  const Eigen::MatrixXd K = RandomSpd(120, 1);
  const Eigen::MatrixXd B = RandomMatrix(120, 7, 2);
  const Eigen::MatrixXd ref = Shifted(K, kRidge).fullPivLu().solve(B);
  auto system = Make();
  std::string error;
  ASSERT_TRUE(system->Factor(K, kRidge, &error)) << error;
  EXPECT_EQ(system->size(), 120);
  Eigen::MatrixXd X;
  system->Solve(B, &X);
  // Condition ~1e3: a backward-stable solve is accurate to ~1e3 · 1e-16.
  EXPECT_LT((X - ref).norm(), Allowed(*system, K, X, ref)) << ToString(GetParam());
}

TEST_P(KernelSystemTest, AppendingRowsEqualsRefactorising) {
  const Eigen::MatrixXd K = RandomSpd(150, 3);
  const Eigen::MatrixXd B = RandomMatrix(150, 5, 4);
  auto grown = Make();
  std::string error;
  ASSERT_TRUE(grown->Factor(K.topLeftCorner(100, 100), kRidge, &error));
  ASSERT_TRUE(grown->Append(K.block(0, 100, 100, 30), K.block(100, 100, 30, 30), &error)) << error;
  ASSERT_TRUE(grown->Append(K.block(0, 130, 130, 20), K.block(130, 130, 20, 20), &error)) << error;
  EXPECT_EQ(grown->size(), 150);
  auto scratch = Make();
  ASSERT_TRUE(scratch->Factor(K, kRidge, &error));
  Eigen::MatrixXd x1, x2;
  grown->Solve(B, &x1);
  scratch->Solve(B, &x2);
  const Eigen::MatrixXd ref = Shifted(K, kRidge).fullPivLu().solve(B);
  if (!LowRank()) {
    EXPECT_LT((x1 - x2).norm() / x2.norm(), 1e-8) << ToString(GetParam());
  }
  // The low-rank factor's pivots may differ after appending: both must meet their bound, which
  // is rigorous, so without slack; the exact ones within 1e-8 relative after two appends.
  const double slack = LowRank() ? 1.0 : 1e2;
  EXPECT_LT((x1 - ref).norm(), slack * Allowed(*grown, K, x1, ref));
  EXPECT_LT((x2 - ref).norm(), slack * Allowed(*scratch, K, x2, ref));
}

TEST_P(KernelSystemTest, NotPositiveDefiniteIsAnError) {
  Eigen::MatrixXd K = RandomSpd(20, 5);
  K(3, 3) = -1.0;
  auto system = Make();
  std::string error;
  EXPECT_FALSE(system->Factor(K, kRidge, &error));
  EXPECT_NE(error.find("not positive definite"), std::string::npos) << error;
  // Appending a block that breaks definiteness fails too.
  const Eigen::MatrixXd good = RandomSpd(20, 6);
  ASSERT_TRUE(system->Factor(good.topLeftCorner(15, 15), kRidge, &error));
  Eigen::MatrixXd D = good.bottomRightCorner(5, 5);
  D(0, 0) = -5.0;
  EXPECT_FALSE(system->Append(good.block(0, 15, 15, 5), D, &error));
}

// The points path on a Gaussian kernel (what the CME uses). Exact backends: 1e-10 against the
// entry-by-entry dense solve. cholmod: 1e-10 against the dense solve of the *tapered* system,
// and within the perturbation bound of the untapered one (A_T = K_T + κI, b_T the tapered RHS):
//   ‖x_T − x‖ ≤ (‖b_T − b‖ + ‖K_T − K‖₂ ‖x_T‖) / κ   (‖A⁻¹‖₂ ≤ 1/κ).
// incomplete_cholesky: within tr(K − GGᵀ) ‖x̂‖ / κ.
class KernelPathTest : public KernelSystemTest {
 protected:
  const GaussianKernel kernel_{Eigen::Vector3d(1.0, 0.5, 2.0), 0.4};
  const double ridge_ = 1e-2;

  void Check(const KernelSystem& s, const RowMatrix& X, const RowMatrix& Q,
             const Eigen::MatrixXd& alpha) {
    const Eigen::MatrixXd K = NaiveGram(kernel_, X, X), b = NaiveGram(kernel_, X, Q);
    const Eigen::MatrixXd ref = Shifted(K, ridge_).fullPivLu().solve(b);
    const double err = (alpha - ref).norm();
    switch (GetParam()) {
      case KernelSystemType::kCholmod: {
        const double radius = KernelSystemOptions{}.taper_radius;
        const Eigen::MatrixXd Kt = TaperedGramDense(kernel_, radius, X, X);
        const Eigen::MatrixXd bt = TaperedGramDense(kernel_, radius, X, Q);
        const Eigen::MatrixXd ref_t = Shifted(Kt, ridge_).fullPivLu().solve(bt);
        EXPECT_LT((alpha - ref_t).norm(), 1e-10 * ref_t.norm());
        const double norm2 =
            Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Kt - K).eigenvalues().cwiseAbs().maxCoeff();
        const double bound = ((bt - b).norm() + norm2 * alpha.norm()) / ridge_;
        EXPECT_LT(err, bound);
        std::printf("cholmod: taper error %.3g, bound %.3g (relative to ‖x‖: %.3g, %.3g)\n", err,
                    bound, err / ref.norm(), bound / ref.norm());
        break;
      }
      case KernelSystemType::kIncompleteCholesky: {
        const double bound = LowRankBound(s, K, ridge_, alpha) + 1e-10 * ref.norm();
        EXPECT_LT(err, bound);
        std::printf("incomplete_cholesky (rank %d): error %.3g, bound %.3g (relative %.3g, %.3g)\n",
                    static_cast<int>(dynamic_cast<const IncompleteCholeskySystem&>(s).pivots().size()),
                    err, bound, err / ref.norm(), bound / ref.norm());
        break;
      }
      default:
        EXPECT_LT(err, 1e-10 * ref.norm()) << ToString(GetParam());
    }
  }
};

TEST_P(KernelPathTest, SolvesLikeADenseReference) {
  const RowMatrix X = RandomPoints(300, 7), Q = RandomPoints(20, 8);
  auto system = Make();
  std::string error;
  ASSERT_TRUE(system->FactorKernel(kernel_, X, ridge_, &error)) << error;
  Eigen::MatrixXd alpha;
  system->SolveKernel(Q, &alpha);
  ASSERT_EQ(alpha.rows(), 300);
  ASSERT_EQ(alpha.cols(), 20);
  Check(*system, X, Q, alpha);
}

TEST_P(KernelPathTest, AppendingRowsEqualsRefactorising) {
  const RowMatrix X = RandomPoints(350, 9), Q = RandomPoints(10, 10);
  auto grown = Make(), scratch = Make();
  std::string error;
  ASSERT_TRUE(grown->FactorKernel(kernel_, X.topRows(200), ridge_, &error)) << error;
  ASSERT_TRUE(grown->AppendKernel(X.middleRows(200, 100), &error)) << error;
  ASSERT_TRUE(grown->AppendKernel(X.bottomRows(50), &error)) << error;
  ASSERT_TRUE(scratch->FactorKernel(kernel_, X, ridge_, &error)) << error;
  EXPECT_EQ(grown->size(), 350);
  Eigen::MatrixXd a1, a2;
  grown->SolveKernel(Q, &a1);
  scratch->SolveKernel(Q, &a2);
  if (!LowRank()) {
    EXPECT_LT((a1 - a2).norm() / a2.norm(), 1e-8) << ToString(GetParam());
  }
  Check(*grown, X, Q, a1);
}

// AppendKernelSolving hands over A⁻¹B against the system before it grew: the same bits as
// SolveKernel(X_new) called before the append (the schur backend forms it once, in its append),
// and a system grown exactly as AppendKernel grows it.
TEST_P(KernelPathTest, AppendingWhileSolvingGivesTheSolveBeforeTheAppend) {
  const RowMatrix X = RandomPoints(260, 13), Q = RandomPoints(10, 14);
  auto solving = Make(), plain = Make();
  std::string error;
  ASSERT_TRUE(solving->FactorKernel(kernel_, X.topRows(200), ridge_, &error)) << error;
  ASSERT_TRUE(plain->FactorKernel(kernel_, X.topRows(200), ridge_, &error)) << error;
  Eigen::MatrixXd before, handed;
  plain->SolveKernel(X.bottomRows(60), &before);
  ASSERT_TRUE(plain->AppendKernel(X.bottomRows(60), &error)) << error;
  ASSERT_TRUE(solving->AppendKernelSolving(X.bottomRows(60), &handed, &error)) << error;
  ASSERT_EQ(handed.rows(), 200);
  ASSERT_EQ(handed.cols(), 60);
  EXPECT_TRUE(handed == before) << ToString(GetParam());
  Eigen::MatrixXd a1, a2;
  solving->SolveKernel(Q, &a1);
  plain->SolveKernel(Q, &a2);
  EXPECT_TRUE(a1 == a2) << ToString(GetParam());
}

// A hard rank cap: far from exact, and the computed bound still holds.
TEST(IncompleteCholesky, RankCapKeepsTheBound) {
  const GaussianKernel k{Eigen::Vector3d(1, 1, 1), 0.5};
  const RowMatrix X = RandomPoints(300, 11), Q = RandomPoints(5, 12);
  KernelSystemOptions o;
  o.type = KernelSystemType::kIncompleteCholesky;
  o.rank_cap = 40;
  IncompleteCholeskySystem s(o);
  std::string error;
  ASSERT_TRUE(s.FactorKernel(k, X, 0.1, &error)) << error;
  EXPECT_EQ(s.pivots().size(), 40u);
  Eigen::MatrixXd alpha;
  s.SolveKernel(Q, &alpha);
  const Eigen::MatrixXd K = NaiveGram(k, X, X);
  const Eigen::MatrixXd ref = Shifted(K, 0.1).fullPivLu().solve(NaiveGram(k, X, Q));
  EXPECT_LT((alpha - ref).norm(), LowRankBound(s, K, 0.1, alpha));
  EXPECT_GT((alpha - ref).norm(), 1e-6 * ref.norm());  // and it really is an approximation
}

std::vector<KernelSystemType> CompiledIn() {
  std::vector<KernelSystemType> out;
  for (const auto& name : KernelSystemNames()) {
    KernelSystemType t;
    FromString(name, &t);
    out.push_back(t);
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(AllBackends, KernelSystemTest, ::testing::ValuesIn(CompiledIn()),
                         [](const auto& info) { return ToString(info.param); });
INSTANTIATE_TEST_SUITE_P(AllBackends, KernelPathTest, ::testing::ValuesIn(CompiledIn()),
                         [](const auto& info) { return ToString(info.param); });

TEST(KernelSystemNames, RoundTrip) {
  for (const auto& name : KernelSystemNames()) {
    KernelSystemType t;
    ASSERT_TRUE(FromString(name, &t));
    EXPECT_EQ(ToString(t), name);
    EXPECT_TRUE(IsCompiledIn(t));
  }
  KernelSystemType t;
  EXPECT_FALSE(FromString("cholmod9", &t));
}

TEST(KernelSystemOptions, OptionsByNameAndRange) {
  // Each backend declares its own options: another's is an unknown key there.
  Params p, effective;
  p.Set("taper_radius", 2.0);
  std::string error;
  const ParamSpecs cholmod = KernelSystemParamSpecs(KernelSystemType::kCholmod);
  ASSERT_TRUE(ValidateParams(cholmod, p, "backend", "backend cholmod", &effective, &error)) << error;
  KernelSystemOptions o;
  o.type = KernelSystemType::kCholmod;
  ASSERT_TRUE(ReadKernelSystemOptions(effective, &o, &error)) << error;
  EXPECT_EQ(o.taper_radius, 2.0);
  p.Set("taper_radius", -1.0);
  EXPECT_FALSE(ValidateParams(cholmod, p, "backend", "backend cholmod", &effective, &error));
  EXPECT_EQ(error, "backend.taper_radius must be > 0, got -1");
  Params q;
  q.Set("rank_cap", 10.0);
  EXPECT_FALSE(ValidateParams(cholmod, q, "backend", "backend cholmod", &effective, &error));
  EXPECT_EQ(error, "unknown key 'backend.rank_cap' for backend cholmod (known: taper_radius)");
  EXPECT_TRUE(KernelSystemParamSpecs(KernelSystemType::kLapack).empty());
  // The defaults come from the declaration.
  ASSERT_TRUE(ValidateParams(KernelSystemParamSpecs(KernelSystemType::kIncompleteCholesky), Params(),
                             "backend", "backend incomplete_cholesky", &effective, &error));
  o = KernelSystemOptions{};
  o.type = KernelSystemType::kIncompleteCholesky;
  ASSERT_TRUE(ReadKernelSystemOptions(effective, &o, &error)) << error;
  EXPECT_EQ(o.rank_cap, 1000);
  EXPECT_EQ(o.tolerance, 1e-6);
  // An open upper bound: tolerance < 1.
  q = Params();
  q.Set("tolerance", 1.0);
  EXPECT_FALSE(ValidateParams(KernelSystemParamSpecs(KernelSystemType::kIncompleteCholesky), q,
                              "backend", "backend incomplete_cholesky", &effective, &error));
  EXPECT_EQ(error, "backend.tolerance must be in [0, 1), got 1");
}

}  // namespace
}  // namespace cmerl
