#include "algorithms/flam_admm.h"

#include <algorithm>
#include <cmath>

#include "algorithms/kernel_smoothing.h"  // AssignFolds
#include "backends/kernel.h"
#include "backends/stopwatch.h"
#include "backends/l1_projection.h"

namespace cmerl {

bool FlamAdmmOptions::IsValid(std::string* error) const {
  if (!(mu > 0.0) || !(ridge >= 0.0) || max_iterations < 1 || !(tolerance > 0.0)) {
    *error = "flam_admm: need mu > 0, ridge >= 0, max_iterations >= 1, tolerance > 0";
    return false;
  }
  return true;
}

FlamAdmmModel::FlamAdmmModel(const Mdp& mdp, const FlamAdmmOptions& options)
    : mdp_(mdp), options_(options) {
  std::string ignored;
  solver_ = CreateRidgeLeastSquares(options.least_squares, &ignored);
}

Eigen::MatrixXd FlamAdmmModel::Features(const RowMatrix& states, int a) const {
  RowMatrix g;
  GramMatrix({options_.cme.kernel.state_action_scaling, bandwidth_}, train_,
             StateActionRows(mdp_, states, a), &g);
  return g;
}

bool FlamAdmmModel::Fit(const Dataset& data, Rng& rng, FitSummary* summary, std::string* error) {
  ++fits_;
  *summary = FitSummary{};
  const int n = data.size();
  const auto& relearn = options_.cme.relearn_at;
  if (options_.cme.bandwidth > 0.0) {
    bandwidth_ = options_.cme.bandwidth;
  } else if (bandwidth_ == 0.0 || std::find(relearn.begin(), relearn.end(), fits_) != relearn.end()) {
    // σ_SA from the CME's cross-validation on the same data (§3.1.3).
    const Stopwatch start;
    CmeModel cme(mdp_, "cme", options_.cme);
    CmeCvGrid grid;
    if (!cme.CrossValidate(data, AssignFolds(n, options_.cme.cv_folds, rng), &grid, error))
      return false;
    Eigen::Index g, l;
    summary->cv_loss = grid.losses.minCoeff(&g, &l);
    bandwidth_ = grid.bandwidths[g];
    summary->cross_validated = true;
    summary->cv_seconds = start.Seconds();
  }
  train_ = data.StateActions(mdp_);
  support_ = data.NextStates();
  const int A = mdp_.NumActions();

  // Φ_c: the constraint features ψ(s'ᵢ, a), all actions side by side (d × n|A|).
  Eigen::MatrixXd phi(n, static_cast<Eigen::Index>(n) * A);
  for (int a = 0; a < A; ++a) phi.middleCols(static_cast<Eigen::Index>(a) * n, n) = Features(support_, a);
  RowMatrix k;
  GramMatrix({options_.cme.kernel.state_action_scaling, bandwidth_}, train_, train_, &k);
  // Design [Ψᵀ, √μ Φ_c] and targets [I, √μ (Z − U)] make step (ii) one ridge least squares.
  const double root_mu = std::sqrt(options_.mu);
  Eigen::MatrixXd design(n, n + phi.cols());
  design.leftCols(n) = k;
  design.rightCols(phi.cols()) = root_mu * phi;
  if (!solver_->Setup(design, options_.ridge, error)) return false;

  Eigen::MatrixXd Z = Eigen::MatrixXd::Zero(n, phi.cols()), U = Z, FPhi = Z;
  Eigen::MatrixXd targets(n, design.cols());
  targets.leftCols(n).setIdentity();
  F_.setZero(n, n);
  double residual = INFINITY;
  int it = 0;
  while (it < options_.max_iterations && residual > options_.tolerance) {
    ++it;
    Z = FPhi + U;  // (i)
#pragma omp parallel for schedule(static)
    for (Eigen::Index c = 0; c < Z.cols(); ++c) ProjectOntoL1Ball(1.0, Z.col(c));
    targets.rightCols(phi.cols()) = root_mu * (Z - U);  // (ii)
    if (!solver_->Solve(targets, &F_, error)) return false;
    FPhi.noalias() = F_ * phi;
    U += FPhi - Z;  // (iii)
    residual = (FPhi - Z).norm() / std::sqrt(static_cast<double>(FPhi.size()));
  }
  max_constraint_norm_ = FPhi.colwise().lpNorm<1>().maxCoeff();
  summary->bandwidth = bandwidth_;
  summary->regulariser = options_.ridge;
  summary->solver_iterations = it;
  summary->solver_residual = residual;
  return true;
}

WeightMatrix FlamAdmmModel::Weights(const RowMatrix& states, int a, RowNorms* raw) const {
  Eigen::MatrixXd alpha = F_ * Features(states, a);  // m × q
  if (raw) {
    for (Eigen::Index i = 0; i < alpha.cols(); ++i) {
      raw->mass.push_back(alpha.col(i).sum());
      raw->l1.push_back(alpha.col(i).lpNorm<1>());
    }
  }
#pragma omp parallel for schedule(static)
  for (Eigen::Index i = 0; i < alpha.cols(); ++i) ProjectOntoL1Ball(1.0, alpha.col(i));
  return WeightMatrix(RowMatrix(alpha.transpose()));
}

bool MakeFlamAdmmOptions(const Mdp& mdp, const Params& p, FlamAdmmOptions* o,
                         std::string* error) {
  if (p.Has("regulariser")) {
    *error = "flam_admm has no regulariser λ (its F-step ridge is 'ridge')";
    return false;
  }
  if (!p.Get("mu", &o->mu, error) || !p.Get("ridge", &o->ridge, error) ||
      !p.Get("max_iterations", &o->max_iterations, error) ||
      !p.Get("tolerance", &o->tolerance, error))
    return false;
  // The CME options carry the kernel and the CV grid; a fixed bandwidth needs no λ here, so
  // give the CME's both-or-neither check a placeholder it never uses.
  Params cme = p;
  if (p.Has("bandwidth")) cme.Set("regulariser", 1.0);
  if (!MakeCmeOptions(mdp, cme, &o->cme, error)) return false;
  return CheckAllUsed(cme, "flam_admm", error) && o->IsValid(error);
}

}  // namespace cmerl
