#include "backends/kernel_system.h"

#include <gtest/gtest.h>

#include "backends/random.h"

namespace cmerl {
namespace {

// A random SPD matrix with condition number about 1e4: Q diag(logspace) Qᵀ.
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

double RelativeError(const Eigen::MatrixXd& x, const Eigen::MatrixXd& ref) {
  return (x - ref).norm() / ref.norm();
}

class KernelSystemTest : public ::testing::TestWithParam<KernelSystemType> {};

TEST_P(KernelSystemTest, SolvesLikeADenseReference) {
  const Eigen::MatrixXd A = RandomSpd(120, 1);
  const Eigen::MatrixXd B = RandomMatrix(120, 7, 2);
  const Eigen::MatrixXd ref = A.fullPivLu().solve(B);
  auto system = CreateKernelSystem(GetParam());
  std::string error;
  ASSERT_TRUE(system->Factor(A, &error)) << error;
  EXPECT_EQ(system->size(), 120);
  Eigen::MatrixXd X;
  system->Solve(B, &X);
  // Condition 1e4: a backward-stable solve is accurate to ~1e4 · 1e-16.
  EXPECT_LT(RelativeError(X, ref), 1e-10) << ToString(GetParam());
}

TEST_P(KernelSystemTest, AppendingRowsEqualsRefactorising) {
  const Eigen::MatrixXd A = RandomSpd(150, 3);
  const Eigen::MatrixXd B = RandomMatrix(150, 5, 4);
  auto grown = CreateKernelSystem(GetParam());
  std::string error;
  ASSERT_TRUE(grown->Factor(A.topLeftCorner(100, 100), &error));
  ASSERT_TRUE(grown->Append(A.block(0, 100, 100, 30), A.block(100, 100, 30, 30), &error)) << error;
  ASSERT_TRUE(grown->Append(A.block(0, 130, 130, 20), A.block(130, 130, 20, 20), &error)) << error;
  EXPECT_EQ(grown->size(), 150);
  auto scratch = CreateKernelSystem(GetParam());
  ASSERT_TRUE(scratch->Factor(A, &error));
  Eigen::MatrixXd x1, x2;
  grown->Solve(B, &x1);
  scratch->Solve(B, &x2);
  EXPECT_LT(RelativeError(x1, x2), 1e-8) << ToString(GetParam());
  EXPECT_LT(RelativeError(x1, A.fullPivLu().solve(B)), 1e-8);
}

TEST_P(KernelSystemTest, NotPositiveDefiniteIsAnError) {
  Eigen::MatrixXd A = RandomSpd(20, 5);
  A(3, 3) = -1.0;
  auto system = CreateKernelSystem(GetParam());
  std::string error;
  EXPECT_FALSE(system->Factor(A, &error));
  EXPECT_NE(error.find("not positive definite"), std::string::npos);
  // Appending a block that breaks definiteness fails too.
  const Eigen::MatrixXd good = RandomSpd(20, 6);
  ASSERT_TRUE(system->Factor(good.topLeftCorner(15, 15), &error));
  Eigen::MatrixXd D = good.bottomRightCorner(5, 5);
  D(0, 0) = -5.0;
  EXPECT_FALSE(system->Append(good.block(0, 15, 15, 5), D, &error));
}

INSTANTIATE_TEST_SUITE_P(AllBackends, KernelSystemTest,
                         ::testing::Values(KernelSystemType::kEigen, KernelSystemType::kLapack,
                                           KernelSystemType::kSchur),
                         [](const auto& info) { return ToString(info.param); });

TEST(KernelSystemNames, RoundTrip) {
  for (const auto& name : KernelSystemNames()) {
    KernelSystemType t;
    ASSERT_TRUE(FromString(name, &t));
    EXPECT_EQ(ToString(t), name);
  }
  KernelSystemType t;
  EXPECT_FALSE(FromString("cholmod9", &t));
}

}  // namespace
}  // namespace cmerl
