// The `coordinate_descent` lasso (backends/lasso.h): glmnet's cyclic coordinate descent on the
// penalised problem (Friedman, Hastie & Tibshirani 2010, §2.1–2.6) by "covariance updates":
// the gradient g = Xᵀy − Gb with G = XᵀX formed once in Setup, so reading a coordinate is O(1)
// and only a changed one costs O(m) (glmnet's choice when the columns are few; the residual form
// cost O(p) per coordinate read and ran 337 sweeps of 200 × |C| per LassoSparse solve), and the constrained problem by the penalised path: ‖b(λ)‖₁ is non-increasing
// in λ and piecewise linear, so walking λ down from λ_max brackets the radius, regula falsi
// narrows the bracket until both ends share a support and signs, and there b(λ) is exactly
// linear in λ: the solution is the interpolation meeting ‖b‖₁ = radius.
// The same class is the `homotopy` lasso: each column by the lasso path first
// (SolveLassoByHomotopy), and by the coordinate-descent path only where the homotopy does not
// certify an optimum (a constraint that does not bind, dependent atoms on the path).
#include <algorithm>
#include <cmath>

#include "backends/base/team_threshold.h"
#include "backends/lasso.h"
#include "backends/lasso_exact_finish.h"

namespace cmerl {

namespace {

double SoftThreshold(double x, double t) {
  return x > t ? x - t : (x < -t ? x + t : 0.0);
}

// One cyclic pass over `coords` (all, or the active set); returns the largest objective
// decrease of one coordinate update, ½G_jjΔ² (glmnet's convergence measure).
double Sweep(const Eigen::MatrixXd& G, double lambda, const std::vector<int>& coords,
             Eigen::VectorXd* b, Eigen::VectorXd* g) {
  double largest = 0.0;
  for (int j : coords) {
    const double diag = G(j, j);
    if (diag <= 0.0) continue;
    const double old = (*b)[j];
    const double now = SoftThreshold((*g)[j] + diag * old, lambda) / diag;
    if (now == old) continue;
    g->noalias() -= (now - old) * G.col(j);
    (*b)[j] = now;
    largest = std::max(largest, 0.5 * diag * (now - old) * (now - old));
  }
  return largest;
}

// Penalised solve from *b with g = Xᵀy − Gb kept in step. Returns the sweeps run.
int Penalised(const Eigen::MatrixXd& G, double y_sq, double lambda, double tolerance,
              int max_sweeps, Eigen::VectorXd* b, Eigen::VectorXd* g) {
  const double stop = tolerance * 0.5 * y_sq;
  std::vector<int> all(G.cols()), active;
  for (int j = 0; j < G.cols(); ++j) all[j] = j;
  int sweeps = 0;
  while (sweeps < max_sweeps) {
    ++sweeps;
    if (Sweep(G, lambda, all, b, g) <= stop) break;  // a full pass changed nothing
    // Iterate on the active set until it settles, then check everything again (glmnet §2.6).
    active.clear();
    for (int j = 0; j < G.cols(); ++j)
      if ((*b)[j] != 0.0) active.push_back(j);
    while (sweeps < max_sweeps) {
      ++sweeps;
      if (Sweep(G, lambda, active, b, g) <= stop) break;
    }
  }
  return sweeps;
}

bool SameSigns(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  for (Eigen::Index j = 0; j < a.size(); ++j)
    if ((a[j] > 0) != (b[j] > 0) || (a[j] < 0) != (b[j] < 0)) return false;
  return true;
}

class CoordinateDescentLasso final : public ConstrainedLasso {
 public:
  explicit CoordinateDescentLasso(const LassoOptions& options) : options_(options) {}
  LassoType type() const override { return options_.type; }

  bool Setup(const Eigen::MatrixXd& X, std::string* error) override {
    if (!X.allFinite()) {
      *error = "lasso: the design matrix holds NaN or infinite entries";
      return false;
    }
    X_ = X;
    gram_ = Eigen::MatrixXd::Zero(X.cols(), X.cols());
    gram_.selfadjointView<Eigen::Lower>().rankUpdate(X.transpose());
    gram_ = gram_.selfadjointView<Eigen::Lower>();
    return true;
  }

  bool Solve(const Eigen::MatrixXd& Y, double radius, Eigen::MatrixXd* B, LassoStats* stats,
             std::string* error) const override {
    if (Y.rows() != X_.rows() || !Y.allFinite() || !(radius >= 0.0)) {
      *error = "lasso: targets must be finite with " + std::to_string(X_.rows()) +
               " rows, and the radius >= 0";
      return false;
    }
    B->setZero(X_.cols(), Y.cols());
    const Eigen::MatrixXd C = X_.transpose() * Y;
    long long iterations = 0;
    int not_converged = 0, not_exact = 0;
#pragma omp parallel for schedule(dynamic) if (WorthATeam(Y.cols())) \
    reduction(+ : iterations, not_converged, not_exact)
    for (Eigen::Index i = 0; i < Y.cols(); ++i) {
      Eigen::VectorXd b = Eigen::VectorXd::Zero(X_.cols());
      if (options_.type == LassoType::kHomotopy &&
          SolveLassoByHomotopy(gram_, C.col(i), radius, &b)) {
        B->col(i) = b;
        continue;
      }
      bool binds = false;
      const int sweeps = SolveOne(C.col(i), Y.col(i).squaredNorm(), radius, &b, &binds);
      iterations += std::abs(sweeps);
      not_converged += sweeps < 0;
      if (binds && options_.exact_finish)
        not_exact += !FinishLassoExactly(gram_, C.col(i), radius, &b);
      B->col(i) = b;
    }
    if (stats) {
      stats->iterations += iterations;
      stats->not_converged += not_converged;
      stats->not_exact += not_exact;
    }
    return true;
  }

 private:
  // Returns the sweeps run, negated when a solve hit max_iterations; *binds: the radius was met
  // on the path (the constraint binds). c = Xᵀy.
  int SolveOne(const Eigen::VectorXd& c, double y_sq, double radius, Eigen::VectorXd* b,
               bool* binds) const {
    b->setZero();
    const double lambda_max = c.cwiseAbs().maxCoeff();
    if (!(lambda_max > 0.0) || radius == 0.0) return 0;
    const int cap = options_.max_iterations;
    Eigen::VectorXd g = c;
    int sweeps = 0;
    bool capped = false;
    auto solve_at = [&](double lambda) {
      const int s = Penalised(gram_, y_sq, lambda, options_.tolerance, cap, b, &g);
      sweeps += s;
      capped |= s >= cap;
      return b->lpNorm<1>();
    };
    // Down the path until ‖b(λ)‖₁ ≥ radius: hi = inside the ball, lo = on or outside.
    double lambda_hi = lambda_max, norm_hi = 0.0;
    Eigen::VectorXd b_hi = *b;
    double lambda_lo = lambda_max, norm_lo = 0.0;
    for (;;) {
      lambda_lo = lambda_hi * options_.path_ratio;
      norm_lo = solve_at(lambda_lo);
      if (norm_lo >= radius) break;
      if (lambda_lo < lambda_max * options_.path_min_ratio) return capped ? -sweeps : sweeps;
      lambda_hi = lambda_lo;
      norm_hi = norm_lo;
      b_hi = *b;
    }
    *binds = true;
    Eigen::VectorXd b_lo = *b;
    // Regula falsi (Illinois) on f(λ) = ‖b(λ)‖₁ − radius until one linear piece holds both ends:
    // the secant's root, halving the f of an end kept twice in a row.
    double f_lo = norm_lo - radius, f_hi = norm_hi - radius;
    int kept = 0;  // +1: lo was kept last time, −1: hi was
    for (int it = 0; it < 100 && !SameSigns(b_lo, b_hi); ++it) {
      const double lambda = lambda_lo + (lambda_hi - lambda_lo) * f_lo / (f_lo - f_hi);
      if (!(lambda > lambda_lo && lambda < lambda_hi)) break;
      const double norm = solve_at(lambda);
      if (norm >= radius) {
        lambda_lo = lambda, norm_lo = norm, f_lo = norm - radius, b_lo = *b;
        if (kept == -1) f_hi *= 0.5;
        kept = -1;
      } else {
        lambda_hi = lambda, norm_hi = norm, f_hi = norm - radius, b_hi = *b;
        if (kept == 1) f_lo *= 0.5;
        kept = 1;
      }
    }
    // b(λ) is linear between two solutions with the same support and signs, and so is ‖b‖₁.
    const double t = norm_lo > norm_hi ? (radius - norm_hi) / (norm_lo - norm_hi) : 1.0;
    *b = b_hi + t * (b_lo - b_hi);
    const double norm = b->lpNorm<1>();
    if (norm > radius) *b *= radius / norm;  // different pieces (a bracket that never settled)
    return capped ? -sweeps : sweeps;
  }

  LassoOptions options_;
  Eigen::MatrixXd X_;
  Eigen::MatrixXd gram_;  // XᵀX
};

}  // namespace

std::unique_ptr<ConstrainedLasso> MakeCoordinateDescentLasso(const LassoOptions& options) {
  return std::make_unique<CoordinateDescentLasso>(options);
}

int PenalisedLassoCoordinateDescent(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                                    double lambda, double tolerance, int max_sweeps,
                                    Eigen::VectorXd* b) {
  const Eigen::MatrixXd G = X.transpose() * X;
  Eigen::VectorXd g = X.transpose() * (y - X * *b);
  return Penalised(G, y.squaredNorm(), lambda, tolerance, max_sweeps, b, &g);
}

}  // namespace cmerl
