#include "algorithms/models/flam/flam_admm.h"

#include <algorithm>
#include <cmath>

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
  if (options_.cme.bandwidth > 0.0) {
    bandwidth_ = options_.cme.bandwidth;
  } else if (bandwidth_ == 0.0 || options_.cme.relearn.RelearnsAt(fits_)) {
    // σ_SA from the CME's cross-validation on the same data (§3.1.3).
    const Stopwatch start;
    CmeModel cme(mdp_, "cme", options_.cme);
    CmeCvGrid grid;
    if (!cme.CrossValidate(data, AssignFolds(n, options_.cme.cv.folds, rng), &grid, error))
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
  summary->ridge = options_.ridge;
  summary->solver_iterations = it;
  summary->solver_residual = residual;
  return true;
}

bool FlamAdmmModel::Replay(const Dataset&, Rng&, const FitSummary& recorded, std::string*) {
  ++fits_;
  bandwidth_ = recorded.bandwidth;
  return true;
}

WeightMatrix FlamAdmmModel::ComputeWeights(const RowMatrix& states, int a, RowNorms* raw) const {
  Eigen::MatrixXd alpha = F_ * Features(states, a);  // m × q
  RowNorms::Record(alpha, raw);
#pragma omp parallel for schedule(static)
  for (Eigen::Index i = 0; i < alpha.cols(); ++i) ProjectOntoL1Ball(1.0, alpha.col(i));
  return WeightMatrix(RowMatrix(alpha.transpose()));
}

ParamSpecs FlamAdmmParamSpecs() {
  const FlamAdmmOptions d;
  ParamSpecs s = {{"bandwidth", ParamKind::kNumber, {}, 0, true, kNoBound,
                   "σ_SA; absent: the CME's cross-validation picks it (at relearn_at)"},
                  {"mu", ParamKind::kNumber, {d.mu}, 0, true, kNoBound, "ADMM penalty μ"},
                  {"ridge", ParamKind::kNumber, {d.ridge}, 0, false, kNoBound,
                   "ridge of the F step"},
                  {"max_iterations", ParamKind::kInteger, {double(d.max_iterations)}, 1, false,
                   kNoBound, "ADMM iterations at most"},
                  {"tolerance", ParamKind::kNumber, {d.tolerance}, 0, true, kNoBound,
                   "stop at this primal residual (RMS of F Φ_c − Z)"}};
  for (auto& cv : CrossValidationParamSpecs(true)) s.push_back(cv);
  s.push_back(RelearnParamSpec());
  return s;
}

bool MakeFlamAdmmOptions(const Mdp& mdp, const Params& kernel, const Params& model,
                         FlamAdmmOptions* o, std::string* error) {
  if (!model.Get("mu", &o->mu, error) || !model.Get("ridge", &o->ridge, error) ||
      !model.Get("max_iterations", &o->max_iterations, error) ||
      !model.Get("tolerance", &o->tolerance, error))
    return false;
  // The CME options carry the kernel and the CV grid; a fixed bandwidth needs no λ here, so
  // give the CME's both-or-neither check a placeholder it never uses.
  Params cme;
  for (const auto& [k, v] : model.values())
    if (k == "bandwidth" || k.rfind("cv_", 0) == 0 || k == "relearn_at") cme.Set(k, v);
  if (model.Has("bandwidth")) cme.Set("regulariser", 1.0);
  return MakeCmeOptions(mdp, kernel, cme, &o->cme, error) && o->IsValid(error);
}

std::unique_ptr<TransitionModel> MakeFlamAdmmModel(const ModelInputs& in, std::string* error) {
  FlamAdmmOptions o;
  if (!in.backend.empty() && !FromString(in.backend, &o.least_squares)) {
    *error = "unknown backend '" + in.backend + "' for flam_admm (its F step: eigen or ceres)";
    return nullptr;
  }
  std::string unavailable;
  if (!CreateRidgeLeastSquares(o.least_squares, &unavailable)) {
    *error = unavailable;
    return nullptr;
  }
  *in.effective_backend = ToString(o.least_squares);
  if (!ValidateParams({}, in.backend_options, "backend", "backend " + *in.effective_backend,
                      in.effective_backend_options, error) ||
      !MakeFlamAdmmOptions(in.mdp, in.kernel, in.model, &o, error))
    return nullptr;
  return std::make_unique<FlamAdmmModel>(in.mdp, o);
}

}  // namespace cmerl
