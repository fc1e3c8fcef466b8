#include "algorithms/models/flam/flam_admm.h"

#include <algorithm>
#include <cmath>

#include "backends/base/stopwatch.h"
#include "backends/base/team_threshold.h"
#include "backends/kernel.h"
#include "backends/l1_projection.h"
#include "backends/symmetric_eigen.h"

namespace cmerl {

namespace {

// Step (ii) for X = Z − U: F = argmin ½‖FΨᵀ − I‖² + μ/2 ‖FΦ_c − X‖² + ridge/2 ‖F‖², returned as
// F Φ_c, which is all steps (i) and (iii) need; F itself once, after the last iteration.
class FStep {
 public:
  virtual ~FStep() = default;
  virtual bool Setup(const RowMatrix& K, Eigen::MatrixXd phi, double mu, double ridge,
                     std::string* error) = 0;
  virtual bool Apply(const Eigen::MatrixXd& X, Eigen::MatrixXd* FPhi, std::string* error) = 0;
  virtual void F(const Eigen::MatrixXd& X, Eigen::MatrixXd* F) const = 0;  // X: the last Apply's
  virtual Eigen::Index Rank() const { return 0; }
};

// The normal equations F G = K + μ X Φ_cᵀ with G = K² + μ Φ_c Φ_cᵀ + ridge·I = LLᵀ, factored
// once per fit. With R = L⁻¹Φ_c and C₀ = K L⁻ᵀ, F = (C₀ + μ X Rᵀ) L⁻¹, so
//   F Φ_c = C₀R + μ (X Rᵀ) R:
// 12n³ flop per iteration on cart-pole (|A| = 3), where forming [I, √μX][K; √μΦ_cᵀ] and solving
// for F, then F Φ_c, took 16n³. The same algebra as the `eigen` least squares, grouped
// differently, so only the last bits differ from it.
//
// μRRᵀ = Q diag(λ) Qᵀ has λ in [0, 1) (μΦ_cΦ_cᵀ ⪯ G) and, for Gaussian features, mostly tiny
// λ: on mountain car 359 of 1500 exceed 1e-14. With B = RᵀQ_k for the k directions above the
// tolerance, RᵀR ≈ B Bᵀ, so an iteration costs 12n²k flop; the dropped part of μ X RᵀR is at
// most the tolerance times ‖X‖. F itself needs X Rᵀ, whose dropped part is only below
// √(tolerance/μ)‖X‖, so it is formed once with the whole R. Setting up costs about 10n³ once
// per fit (μRRᵀ and its eigendecomposition), against 50 iterations of 12n³.
class FactoredFStep final : public FStep {
 public:
  explicit FactoredFStep(double rank_tolerance) : rank_tolerance_(rank_tolerance) {}
  bool Setup(const RowMatrix& K, Eigen::MatrixXd phi, double mu, double ridge,
             std::string* error) override {
    mu_ = mu;
    const Eigen::Index d = K.rows();
    Eigen::MatrixXd G = Eigen::MatrixXd::Zero(d, d);
    G.selfadjointView<Eigen::Lower>().rankUpdate(K);
    G.selfadjointView<Eigen::Lower>().rankUpdate(phi, mu);
    G.diagonal().array() += ridge;
    llt_.compute(G);
    if (llt_.info() != Eigen::Success) {
      *error = "flam_admm: the F step's normal equations are not positive definite (ridge too small)";
      return false;
    }
    R_ = std::move(phi);
    llt_.matrixL().solveInPlace(R_);
    Eigen::MatrixXd c0t = K;  // K is symmetric: C₀ᵀ = L⁻¹K
    llt_.matrixL().solveInPlace(c0t);
    C0_ = c0t.transpose();
    C_.noalias() = C0_ * R_;
    B_.resize(0, 0);
    if (rank_tolerance_ > 0.0) {
      Eigen::MatrixXd S = Eigen::MatrixXd::Zero(d, d);
      S.selfadjointView<Eigen::Lower>().rankUpdate(R_, mu);
      Eigen::VectorXd lambda;
      if (!SymmetricEigen(&S, &lambda)) {
        *error = "flam_admm: the F step's eigendecomposition failed";
        return false;
      }
      const Eigen::Index k = (lambda.array() > rank_tolerance_).count();  // ascending: the last k
      if (k < d) B_.noalias() = R_.transpose() * S.rightCols(k);
    }
    return true;
  }
  bool Apply(const Eigen::MatrixXd& X, Eigen::MatrixXd* FPhi, std::string*) override {
    *FPhi = C_;
    if (B_.size() == 0) {
      W_.noalias() = X * R_.transpose();
      FPhi->noalias() += mu_ * (W_ * R_);
    } else {
      W_.noalias() = X * B_;
      FPhi->noalias() += mu_ * (W_ * B_.transpose());
    }
    return true;
  }
  void F(const Eigen::MatrixXd& X, Eigen::MatrixXd* F) const override {
    // F L = C₀ + μW  ⇔  Lᵀ Fᵀ = (C₀ + μW)ᵀ.
    Eigen::MatrixXd W;
    if (B_.size() != 0) W.noalias() = X * R_.transpose();
    Eigen::MatrixXd Ft = (C0_ + mu_ * (B_.size() == 0 ? W_ : W)).transpose();
    llt_.matrixU().solveInPlace(Ft);
    *F = Ft.transpose();
  }
  Eigen::Index Rank() const override { return B_.size() == 0 ? R_.rows() : B_.cols(); }

 private:
  double rank_tolerance_;
  double mu_ = 0.0;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::MatrixXd R_, C0_, C_, W_, B_;  // B_ = RᵀQ_k when compressed, else empty
};

// Any `least_squares` backend (ceres): the design [Ψᵀ, √μ Φ_c] and targets [I, √μ X] make the
// step one ridge least squares, then F Φ_c.
class LeastSquaresFStep final : public FStep {
 public:
  explicit LeastSquaresFStep(RidgeLeastSquares& solver) : solver_(solver) {}
  bool Setup(const RowMatrix& K, Eigen::MatrixXd phi, double mu, double ridge,
             std::string* error) override {
    const Eigen::Index n = K.rows();
    root_mu_ = std::sqrt(mu);
    Eigen::MatrixXd design(n, n + phi.cols());
    design.leftCols(n) = K;
    design.rightCols(phi.cols()) = root_mu_ * phi;
    phi_ = std::move(phi);
    targets_.resize(n, design.cols());
    targets_.leftCols(n).setIdentity();
    return solver_.Setup(design, ridge, error);
  }
  bool Apply(const Eigen::MatrixXd& X, Eigen::MatrixXd* FPhi, std::string* error) override {
    targets_.rightCols(phi_.cols()) = root_mu_ * X;
    if (!solver_.Solve(targets_, &F_, error)) return false;
    FPhi->noalias() = F_ * phi_;
    return true;
  }
  void F(const Eigen::MatrixXd&, Eigen::MatrixXd* F) const override { *F = F_; }

 private:
  RidgeLeastSquares& solver_;
  double root_mu_ = 0.0;
  Eigen::MatrixXd phi_, targets_, F_;
};

}  // namespace

bool FlamAdmmOptions::IsValid(std::string* error) const {
  if (!(mu > 0.0) || !(ridge >= 0.0) || max_iterations < 1 || !(tolerance > 0.0) ||
      !(f_step_rank_tolerance >= 0.0)) {
    *error = "flam_admm: need mu > 0, ridge >= 0, max_iterations >= 1, tolerance > 0, "
             "f_step_rank_tolerance >= 0";
    return false;
  }
  return true;
}

FlamAdmmModel::FlamAdmmModel(const Mdp& mdp, const FlamAdmmOptions& options)
    : mdp_(mdp), options_(options) {
  std::string ignored;  // `eigen` factors its own normal equations (FactoredFStep)
  if (options.least_squares != LeastSquaresType::kEigen)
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
  std::unique_ptr<FStep> step;
  if (options_.least_squares == LeastSquaresType::kEigen)
    step = std::make_unique<FactoredFStep>(options_.f_step_rank_tolerance);
  else
    step = std::make_unique<LeastSquaresFStep>(*solver_);
  if (!step->Setup(k, std::move(phi), options_.mu, options_.ridge, error)) return false;
  k.resize(0, 0);

  const Eigen::Index columns = static_cast<Eigen::Index>(n) * A;
  Eigen::MatrixXd Z = Eigen::MatrixXd::Zero(n, columns), U = Z, FPhi = Z, X(n, columns);
  double residual = INFINITY;
  int it = 0;
  while (it < options_.max_iterations && residual > options_.tolerance) {
    ++it;
    Z = FPhi + U;  // (i)
#pragma omp parallel for schedule(static)
    for (Eigen::Index c = 0; c < Z.cols(); ++c) ProjectOntoL1Ball(1.0, Z.col(c));
    X = Z - U;  // (ii), into buffers that live across iterations
    if (!step->Apply(X, &FPhi, error)) return false;
    U += FPhi - Z;  // (iii)
    residual = (FPhi - Z).norm() / std::sqrt(static_cast<double>(FPhi.size()));
  }
  step->F(X, &F_);
  f_step_rank_ = step->Rank();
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
#pragma omp parallel for schedule(static) if (WorthATeam(alpha.cols()))
  for (Eigen::Index i = 0; i < alpha.cols(); ++i) ProjectOntoL1Ball(1.0, alpha.col(i));
  return WeightMatrix(RowMatrix(alpha.transpose()));
}

ParamSpecs FlamAdmmParamSpecs() {
  const FlamAdmmOptions d;
  ParamSpecs s = {{.name = "bandwidth",
                   .kind = ParamKind::kNumber,
                   .lower = 0,
                   .lower_open = true,
                   .doc = "σ_SA; absent: the CME's cross-validation picks it (at relearn_at)"},
                  {.name = "mu",
                   .kind = ParamKind::kNumber,
                   .fallback = {d.mu},
                   .lower = 0,
                   .lower_open = true,
                   .doc = "ADMM penalty μ"},
                  {.name = "ridge",
                   .kind = ParamKind::kNumber,
                   .fallback = {d.ridge},
                   .lower = 0,
                   .doc = "ridge of the F step"},
                  {.name = "max_iterations",
                   .kind = ParamKind::kInteger,
                   .fallback = {double(d.max_iterations)},
                   .lower = 1,
                   .doc = "ADMM iterations at most"},
                  {.name = "tolerance",
                   .kind = ParamKind::kNumber,
                   .fallback = {d.tolerance},
                   .lower = 0,
                   .lower_open = true,
                   .doc = "stop at this primal residual (RMS of F Φ_c − Z)"}};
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
