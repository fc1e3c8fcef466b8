#include "backends/least_squares.h"

#include <gtest/gtest.h>

#include "backends/base/random.h"

namespace cmerl {
namespace {

Eigen::MatrixXd Random(int r, int c, std::uint64_t seed) {
  Rng rng(seed);
  Eigen::MatrixXd m(r, c);
  for (int i = 0; i < r * c; ++i) m.data()[i] = StandardNormal(rng);
  return m;
}

class LeastSquaresTest : public ::testing::TestWithParam<LeastSquaresType> {};

// Reference: the stacked problem [Aᵀ; √ridge I] fᵀ ≈ [tᵀ; 0] by column-pivoting QR.
TEST_P(LeastSquaresTest, MatchesAStackedQrSolve) {
  const int d = 12, N = 40, m = 5;
  const double ridge = 1e-3;
  const Eigen::MatrixXd A = Random(d, N, 1), T = Random(m, N, 2);
  std::string error;
  auto solver = CreateRidgeLeastSquares(GetParam(), &error);
  ASSERT_NE(solver, nullptr) << error;
  ASSERT_TRUE(solver->Setup(A, ridge, &error)) << error;
  Eigen::MatrixXd F;
  ASSERT_TRUE(solver->Solve(T, &F, &error)) << error;
  Eigen::MatrixXd stacked(N + d, d);
  stacked.topRows(N) = A.transpose();
  stacked.bottomRows(d) = std::sqrt(ridge) * Eigen::MatrixXd::Identity(d, d);
  for (int row = 0; row < m; ++row) {
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(N + d);
    rhs.head(N) = T.row(row).transpose();
    const Eigen::VectorXd ref = stacked.colPivHouseholderQr().solve(rhs);
    EXPECT_LT((F.row(row).transpose() - ref).norm() / ref.norm(), 1e-9) << ToString(GetParam());
  }
}

// Every backend compiled in (ceres only with -DWITH_CERES=ON): none fails for being absent.
std::vector<LeastSquaresType> CompiledIn() {
  std::vector<LeastSquaresType> out;
  for (const auto& name : LeastSquaresNames()) {
    LeastSquaresType t;
    if (FromString(name, &t)) out.push_back(t);
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(AllBackends, LeastSquaresTest, ::testing::ValuesIn(CompiledIn()),
                         [](const auto& info) { return ToString(info.param); });

}  // namespace
}  // namespace cmerl
