// The `admm` and `admm_ceres` lassos (backends/lasso.h): the constrained problem
//   minimise ½‖Xb − y‖² + I(‖z‖₁ ≤ radius)  subject to  b = z
// by scaled ADMM (Boyd et al. 2011, §3.1.1; the ℓ1-ball indicator's prox is the projection):
//   b ← argmin ½‖Xb − y‖² + ρ/2‖b − (z − u)‖²,   z ← Π_ball(b + u),   u ← u + b − z.
// The b-step with b = v + δ, v = z − u, is the ridge least squares min ½‖Xδ − (y − Xv)‖² + ρ/2‖δ‖²:
// backends/least_squares.h with A = Xᵀ and one row of F per target, so all targets advance
// together through one solve per iteration. It stops when every column's primal ‖b − z‖ and
// dual ρ‖z − z_prev‖ residuals meet Boyd et al.'s relative criteria (§3.3.1). z is returned:
// it lies in the ball exactly.
#include <cmath>

#include "backends/l1_projection.h"
#include "backends/lasso.h"
#include "backends/lasso_exact_finish.h"

namespace cmerl {

namespace {

class AdmmLasso final : public ConstrainedLasso {
 public:
  AdmmLasso(const LassoOptions& options, std::unique_ptr<RidgeLeastSquares> ls)
      : options_(options), ls_(std::move(ls)) {}
  LassoType type() const override { return options_.type; }

  bool Setup(const Eigen::MatrixXd& X, std::string* error) override {
    if (!X.allFinite()) {
      *error = "lasso: the design matrix holds NaN or infinite entries";
      return false;
    }
    X_ = X;
    const double mean_sq = X.cols() > 0 ? X.squaredNorm() / X.cols() : 1.0;
    rho_ = options_.admm_rho * (mean_sq > 0.0 ? mean_sq : 1.0);
    if (options_.exact_finish) gram_ = X.transpose() * X;  // only the finish reads it
    return ls_->Setup(X.transpose(), rho_, error);
  }

  bool Solve(const Eigen::MatrixXd& Y, double radius, Eigen::MatrixXd* B, LassoStats* stats,
             std::string* error) const override {
    if (Y.rows() != X_.rows() || !Y.allFinite() || !(radius >= 0.0)) {
      *error = "lasso: targets must be finite with " + std::to_string(X_.rows()) +
               " rows, and the radius >= 0";
      return false;
    }
    const Eigen::Index m = X_.cols();
    const double eps = options_.tolerance, root_m = std::sqrt(static_cast<double>(m));
    B->setZero(m, Y.cols());
    // Converged columns leave the batch, so the work follows each column's own iterations.
    std::vector<int> active(Y.cols());
    for (int i = 0; i < static_cast<int>(Y.cols()); ++i) active[i] = i;
    Eigen::MatrixXd y = Y, z = Eigen::MatrixXd::Zero(m, Y.cols()), u = z, b, z_prev, F;
    for (int it = 1; !active.empty() && it <= options_.max_iterations; ++it) {
      const Eigen::MatrixXd v = z - u;
      if (!ls_->Solve((y - X_ * v).transpose(), &F, error)) return false;
      b = v + F.transpose();
      z_prev = z;
      z = b + u;
      for (Eigen::Index i = 0; i < z.cols(); ++i) ProjectOntoL1Ball(radius, z.col(i));
      u += b - z;
      std::vector<int> keep;
      for (Eigen::Index i = 0; i < z.cols(); ++i) {
        const double primal = (b.col(i) - z.col(i)).norm();
        const double dual = rho_ * (z.col(i) - z_prev.col(i)).norm();
        if (primal <= eps * (root_m + std::max(b.col(i).norm(), z.col(i).norm())) &&
            dual <= eps * (root_m + rho_ * u.col(i).norm())) {
          B->col(active[i]) = z.col(i);
          if (stats) stats->iterations += it;
        } else {
          keep.push_back(static_cast<int>(i));
        }
      }
      if (keep.size() == active.size()) continue;
      std::vector<int> still;
      for (int i : keep) still.push_back(active[i]);
      active = std::move(still);
      y = y(Eigen::all, keep).eval();
      z = z(Eigen::all, keep).eval();
      u = u(Eigen::all, keep).eval();
    }
    for (size_t i = 0; i < active.size(); ++i) B->col(active[i]) = z.col(i);  // unconverged
    if (stats) {
      stats->iterations += static_cast<long long>(active.size()) * options_.max_iterations;
      stats->not_converged += static_cast<int>(active.size());
    }
    if (!options_.exact_finish) return true;
    // Where the solution lies on the ball's surface, the constraint binds.
    const Eigen::MatrixXd C = X_.transpose() * Y;
    for (Eigen::Index i = 0; i < Y.cols(); ++i) {
      Eigen::VectorXd b_i = B->col(i);
      if (b_i.lpNorm<1>() < radius * (1.0 - 1e-9)) continue;
      if (FinishLassoExactly(gram_, C.col(i), radius, &b_i))
        B->col(i) = b_i;
      else if (stats)
        ++stats->not_exact;
    }
    return true;
  }

 private:
  LassoOptions options_;
  std::unique_ptr<RidgeLeastSquares> ls_;
  Eigen::MatrixXd X_;
  Eigen::MatrixXd gram_;  // XᵀX, for the exact finish
  double rho_ = 1.0;
};

}  // namespace

std::unique_ptr<ConstrainedLasso> MakeAdmmLasso(const LassoOptions& options, std::string* error) {
  auto ls = CreateRidgeLeastSquares(
      options.type == LassoType::kAdmmCeres ? LeastSquaresType::kCeres : LeastSquaresType::kEigen,
      error);
  if (!ls) return nullptr;
  return std::make_unique<AdmmLasso>(options, std::move(ls));
}

}  // namespace cmerl
