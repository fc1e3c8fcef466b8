#include "algorithms/models/flam/flam_admm.h"

#include <gtest/gtest.h>

#include "backends/kernel.h"
#include "data/mdps/cart_pole.h"
#include "data/mdps/mountain_car.h"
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

// F is optimal, not only feasible: on a tiny instance (n = 3 transitions, 3 actions: F is 3 × 3
// under 9 constraint columns) the same problem,
//   minimise ½‖F K − I‖² + ½ ridge ‖F‖²  s.t.  ‖F φ_c‖₁ ≤ 1 for every constraint column c,
// is solved independently: ‖z‖₁ ≤ 1 is the 2³ linear constraints sᵀz ≤ 1 (s ∈ {±1}³), and the
// QP's dual, a concave quadratic over y ≥ 0, is maximised by accelerated projected gradient;
// F = −H⁻¹(g + Aᵀy). ADMM must match it to 1e-5 (relative, Frobenius).
TEST(FlamAdmm, FIsTheConstrainedOptimumOfATinyInstance) {
  CartPole mdp{CartPoleOptions{}};
  Dataset data(2);
  Rng rng(3);
  Rollout(mdp, ConstantPolicy(2), 1.0, 3, 0.99, rng, &data);  // random actions
  ASSERT_EQ(data.size(), 3);
  FlamAdmmOptions o = Options(LeastSquaresType::kEigen);
  o.cme.bandwidth = 2.0;  // smooth: K⁻¹ψ oscillates, so the L1 constraint binds
  o.max_iterations = 200000;
  o.tolerance = 1e-11;
  FlamAdmmModel model(mdp, o);
  FitSummary s;
  std::string error;
  ASSERT_TRUE(model.Fit(data, rng, &s, &error)) << error;
  ASSERT_LE(s.solver_residual, 1e-11);

  const int n = 3, A = 3;
  const GaussianKernel k{o.cme.kernel.state_action_scaling, o.cme.bandwidth};
  RowMatrix K, phi_a;
  GramMatrix(k, data.StateActions(mdp), data.StateActions(mdp), &K);
  Eigen::MatrixXd phi(n, n * A);  // constraint features ψ(s'ᵢ, a), columns
  for (int a = 0; a < A; ++a) {
    GramMatrix(k, data.StateActions(mdp), StateActionRows(mdp, data.NextStates(), a), &phi_a);
    phi.middleCols(a * n, n) = phi_a;
  }
  // x = vec(F) row by row: objective ½ xᵀ(I ⊗ G)x + gᵀx with G = KKᵀ + ridge I, g_r = −K e_r.
  const Eigen::MatrixXd G = K * K.transpose() + o.ridge * Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd g(n * n);
  for (int r = 0; r < n; ++r) g.segment(r * n, n) = -K.col(r);
  std::vector<Eigen::VectorXd> rows;  // a_j with a_jᵀx = Σ_r s_r f_rᵀ φ_c
  for (int c = 0; c < n * A; ++c)
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::VectorXd a(n * n);
      for (int r = 0; r < n; ++r) a.segment(r * n, n) = ((signs >> r) & 1 ? 1.0 : -1.0) * phi.col(c);
      rows.push_back(a);
    }
  Eigen::MatrixXd Acon(rows.size(), n * n);
  for (size_t j = 0; j < rows.size(); ++j) Acon.row(j) = rows[j].transpose();
  Eigen::MatrixXd Hinv = Eigen::MatrixXd::Zero(n * n, n * n);
  for (int r = 0; r < n; ++r) Hinv.block(r * n, r * n, n, n) = G.inverse();
  auto primal = [&](const Eigen::VectorXd& y) -> Eigen::VectorXd {
    return -Hinv * (g + Acon.transpose() * y);
  };
  // The constraint binds: the unconstrained optimum violates it.
  EXPECT_GT((Acon * primal(Eigen::VectorXd::Zero(Acon.rows()))).maxCoeff(), 1.05);
  const double L = (Acon * Hinv * Acon.transpose()).eigenvalues().real().maxCoeff();
  Eigen::VectorXd y = Eigen::VectorXd::Zero(Acon.rows()), z = y;
  double t = 1.0;
  for (int it = 0; it < 400000; ++it) {  // FISTA on the dual
    const Eigen::VectorXd grad = Acon * primal(z) - Eigen::VectorXd::Ones(Acon.rows());
    const Eigen::VectorXd next = (z + grad / L).cwiseMax(0.0);
    const double t_next = (1.0 + std::sqrt(1.0 + 4.0 * t * t)) / 2.0;
    z = next + ((t - 1.0) / t_next) * (next - y);
    y = next;
    t = t_next;
  }
  const Eigen::VectorXd x = primal(y);
  Eigen::MatrixXd F_ref(n, n);
  for (int r = 0; r < n; ++r) F_ref.row(r) = x.segment(r * n, n).transpose();
  EXPECT_LE((Acon * x).maxCoeff(), 1.0 + 1e-6);  // the reference is feasible
  EXPECT_LT((model.F() - F_ref).norm() / F_ref.norm(), 1e-5)
      << "ADMM\n" << model.F() << "\nreference\n" << F_ref;
}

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

// The F step restricted to μRRᵀ's directions above 1e-14 against all n of them, through 50
// ADMM iterations, on mountain car data at its scalings with a wide σ_SA, where the Gaussian
// features are of low numerical rank (59 of 200 directions kept). Measured: the weights
// 8.6e-13 apart, F 2.0e-14; asserted at 1e-10.
TEST(FlamAdmm, CompressedFStepEqualsTheFullOne) {
  MountainCar mdp{MountainCarOptions{}};
  Dataset data(2);
  Rng rng(5);
  for (int e = 0; e < 2; ++e) Rollout(mdp, ConstantPolicy(1), 1.0, 100, 0.99, rng, &data);
  FlamAdmmOptions full = Options(LeastSquaresType::kEigen);
  full.cme.kernel.state_action_scaling = Eigen::VectorXd{{1, 100, 0.04}};
  full.cme.kernel.state_scaling = Eigen::VectorXd{{1, 100}};
  full.cme.bandwidth = 2.0;
  full.max_iterations = 50;
  FlamAdmmOptions compressed = full;
  full.f_step_rank_tolerance = 0.0;
  FlamAdmmModel a(mdp, full), b(mdp, compressed);
  Rng r1(1), r2(1);
  FitSummary sa, sb;
  std::string error;
  ASSERT_TRUE(a.Fit(data, r1, &sa, &error)) << error;
  ASSERT_TRUE(b.Fit(data, r2, &sb, &error)) << error;
  EXPECT_EQ(a.FStepRank(), data.size());
  EXPECT_LT(b.FStepRank(), data.size() / 2);
  double worst = 0.0;
  for (int act = 0; act < 3; ++act) {
    const Eigen::MatrixXd wa = a.Weights(data.NextStates(), act).dense();
    const Eigen::MatrixXd wb = b.Weights(data.NextStates(), act).dense();
    worst = std::max(worst, (wa - wb).cwiseAbs().maxCoeff() / wa.cwiseAbs().maxCoeff());
  }
  const double f_error = (a.F() - b.F()).norm() / a.F().norm();
  std::printf("F step rank %ld of %d; weights' worst relative difference %.3g, F's %.3g\n",
              long(b.FStepRank()), data.size(), worst, f_error);
  EXPECT_LT(worst, 1e-10);
  EXPECT_LT(f_error, 1e-10);
  EXPECT_NEAR(sa.solver_residual, sb.solver_residual, 1e-9 * sa.solver_residual);
}

#ifdef CMERL_WITH_CERES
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
#endif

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
