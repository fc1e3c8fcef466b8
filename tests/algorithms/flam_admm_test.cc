#include "algorithms/flam_admm.h"

#include <gtest/gtest.h>

#include "data/mdps/cart_pole.h"
#include "data/rollout.h"

namespace cmerl {
namespace {

FlamAdmmOptions Options(LeastSquaresType ls) {
  FlamAdmmOptions o;
  o.cme.kernel.state_action_scaling = Eigen::VectorXd{{1, 0.25, 1e-4}};
  o.cme.kernel.state_scaling = Eigen::VectorXd{{1, 0.25}};
  o.cme.bandwidth = 0.5;
  o.cme.regulariser = 1.0;  // unused by FLAM; the CME options need both
  o.least_squares = ls;
  o.max_iterations = 2000;
  o.tolerance = 1e-5;
  return o;
}

Dataset Data() {
  CartPole mdp{CartPoleOptions{}};
  Dataset d(2);
  Rng rng(9);
  for (int e = 0; e < 2; ++e) Rollout(mdp, ConstantPolicy(e), 0.5, 20, 0.99, rng, &d);
  return d;
}

class FlamAdmmFit : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(model.Fit(data, rng, &s, &error)) << error; }
  CartPole mdp{CartPoleOptions{}};
  const Dataset data = Data();
  FlamAdmmModel model{mdp, Options(LeastSquaresType::kEigen)};
  Rng rng{1};
  FitSummary s;
  std::string error;
};

TEST_F(FlamAdmmFit, TheConstraintHoldsAtConvergence) {
  std::printf("ADMM: %d iterations, residual %.3g, max ||F psi||_1 = %.6f\n",
              s.solver_iterations, s.solver_residual, model.MaxConstraintNorm());
  EXPECT_LE(s.solver_residual, 1e-5);
  EXPECT_LT(s.solver_iterations, 2000);
  // ‖F ψ(s'ᵢ, a)‖₁ ≤ 1 up to the primal residual (each of n = 40 entries is off by ~1e-5).
  EXPECT_LE(model.MaxConstraintNorm(), 1.0 + 40 * 1e-4);
  // Without the constraint the unconstrained least squares F = Ψ⁻¹-like solution breaks it:
  // the constraint is active, so ADMM did something.
  FlamAdmmOptions loose = Options(LeastSquaresType::kEigen);
  loose.max_iterations = 1;
  FlamAdmmModel first(mdp, loose);
  ASSERT_TRUE(first.Fit(data, rng, &s, &error));
  EXPECT_GT(first.MaxConstraintNorm(), 1.05);
}

TEST(FlamAdmm, EigenAndCeresFStepsAgree) {
  CartPole mdp{CartPoleOptions{}};
  const Dataset data = Data();
  FlamAdmmOptions eo = Options(LeastSquaresType::kEigen), co = Options(LeastSquaresType::kCeres);
  eo.max_iterations = co.max_iterations = 20;
  FlamAdmmModel e(mdp, eo), c(mdp, co);
  Rng r1(1), r2(1);
  FitSummary s;
  std::string error;
  ASSERT_TRUE(e.Fit(data, r1, &s, &error)) << error;
  ASSERT_TRUE(c.Fit(data, r2, &s, &error)) << error;
  EXPECT_LT((e.F() - c.F()).norm() / e.F().norm(), 1e-6);
}

TEST_F(FlamAdmmFit, WeightsStayInTheL1Ball) {
  RowMatrix q(3, 2);
  q << 0.0, 0.0, 3.0, -2.0, -1.0, 6.0;
  for (int a = 0; a < 3; ++a) {
    const WeightMatrix w = model.Weights(q, a);
    for (int i = 0; i < 3; ++i) EXPECT_LE(w.RowL1(i), 1.0 + 1e-12);
  }
}

}  // namespace
}  // namespace cmerl
