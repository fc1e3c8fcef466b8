#include "algorithms/models/ccme/ccme.h"

#include <algorithm>
#include <cmath>

#include "algorithms/common/kernel_basis.h"
#include "algorithms/models/ccme/primal_weights.h"
#include "algorithms/planning/sparse_rows.h"
#include "backends/base/backend_names.h"
#include "backends/base/blas_threads.h"
#include "backends/base/stopwatch.h"
#include "backends/base/team_threshold.h"
#include "backends/column_major_gram.h"
#include "backends/incomplete_cholesky.h"
#include "backends/l1_projection.h"

namespace cmerl {

bool CcmeOptions::IsValid(int state_dim, int action_dim, std::string* error) const {
  if (!kernel.IsValid(state_dim, action_dim, error) || !cv.IsValid(error) ||
      !lasso.IsValid(error))
    return false;
  if (!(delta > 0.0) || max_basis < 1 || cholesky_rank < 1 || eval_samples < cv.folds) {
    *error = "ccme: delta must be > 0, max_basis and cholesky_rank >= 1, eval_samples >= folds";
    return false;
  }
  return true;
}

CcmeModel::CcmeModel(const Mdp& mdp, std::string name, const CcmeOptions& options)
    : mdp_(mdp), name_(std::move(name)), options_(options),
      compression_({options.kernel.state_scaling, options.kernel.state_bandwidth}, options.delta,
                   options.lasso) {}

bool CcmeModel::LearnBasis(const Dataset& data, const RowMatrix& X, int n_old, bool full,
                           Rng& rng, std::string* error) {
  const int n = data.size();
  const std::vector<int> eval = EvaluationSubset(n, options_.eval_samples, rng);
  KernelBasisProblem p;
  p.previous = basis_;
  p.fresh = X.bottomRows(n - n_old);
  p.points = X(eval, Eigen::all);
  if (W_.size() == 0) {  // Alg 20 lines 19–20: the reward is the first fit's proxy residual
    p.targets.resize(static_cast<Eigen::Index>(eval.size()), 1);
    for (size_t i = 0; i < eval.size(); ++i) p.targets(i, 0) = data.rewards()[eval[i]];
  } else if (!IncompleteCholeskyFeatures(
                 {options_.kernel.state_scaling, options_.kernel.state_bandwidth},
                 data.NextStates()(eval, Eigen::all), options_.cholesky_rank, &p.targets, nullptr,
                 error)) {
    return false;
  }
  p.scaling = options_.kernel.state_action_scaling;
  p.bandwidths = full ? options_.cv.Bandwidths() : Eigen::VectorXd::Constant(1, bandwidth_);
  p.folds = options_.cv.folds;
  MatchingPursuitOptions mp;
  mp.max_basis = options_.max_basis;
  KernelBasis basis;
  if (!LearnKernelBasis(p, mp, rng, &basis, error)) {
    *error = name_ + ": " + *error;
    return false;
  }
  basis_ = std::move(basis.centres);
  bandwidth_ = basis.bandwidth;
  return true;
}

bool CcmeModel::Fit(const Dataset& data, Rng& rng, FitSummary* summary, std::string* error) {
  const int n = data.size();
  if (n < options_.cv.folds) {
    *error = name_ + ": need at least " + std::to_string(options_.cv.folds) + " transitions";
    return false;
  }
  if (n < n_seen_) {  // a different dataset: start over
    compression_ = CompressionSet({options_.kernel.state_scaling, options_.kernel.state_bandwidth},
                                  options_.delta, options_.lasso);
    basis_.resize(0, 0);
    W_.resize(0, 0);
    fits_ = n_seen_ = 0;
  }
  const ScopedBlasThreads blas(1);  // OpenMP parallelises the lassos and Gram tiles
  ++fits_;
  *summary = FitSummary{};
  const RowMatrix S1 = data.NextStates();
  const RowMatrix X = data.StateActions(mdp_);
  int added = 0;
  if (!compression_.Augment(S1.bottomRows(n - n_seen_), &added, error)) return false;
  const bool full = fits_ == 1 || options_.full_updates.RelearnsAt(fits_);
  Stopwatch cv_clock;
  if (!LearnBasis(data, X, n_seen_, full, rng, error)) return false;
  // Lemma 6 with λ by Alg 21's cross-validation.
  const GaussianKernel L{options_.kernel.state_scaling, options_.kernel.state_bandwidth};
  const GaussianKernel K{options_.kernel.state_action_scaling, bandwidth_};
  PrimalProblem p;
  p.factor = compression_.factor();
  p.cross = ColumnMajorGram(L, compression_.states(), S1);
  p.projected = p.factor.triangularView<Eigen::Lower>().solve(p.cross);
  p.factor.triangularView<Eigen::Lower>().transpose().solveInPlace(p.projected);
  p.features = ColumnMajorGram(K, X, basis_);
  p.basis_gram = ColumnMajorGram(K, basis_, basis_);
  // Near-duplicate centres (consecutive states of one trajectory) leave K_BB numerically
  // singular: the ridge Lemma 6 puts on L_CC goes on K_BB too.
  p.basis_gram.diagonal().array() += CompressionSet::kRidge;
  Eigen::VectorXd losses;
  const Eigen::VectorXd lambdas = options_.cv.Lambdas();
  if (!CrossValidatePrimalLambda(p, lambdas, AssignFolds(n, options_.cv.folds, rng),
                                 options_.cv.folds, &losses, error))
    return false;
  Eigen::Index l;
  summary->cv_loss = losses.minCoeff(&l);
  lambda_ = lambdas[l];
  summary->cv_seconds = cv_clock.Seconds();
  if (!SolvePrimalWeights(p, lambda_, {}, &W_, error)) return false;
  if (!W_.allFinite()) {
    *error = name_ + ": the primal weights are not finite";
    return false;
  }
  if (!SetUpContraction(error)) return false;
  n_seen_ = n;
  summary->bandwidth = bandwidth_;
  summary->ridge = n * lambda_;
  summary->cross_validated = full;
  return true;
}

bool CcmeModel::SetUpContraction(std::string* error) {
  if (options_.contraction != CcmeContraction::kLassoSparse) return true;
  Eigen::MatrixXd P;
  if (!IncompleteCholeskyFeatures({options_.kernel.state_scaling, options_.kernel.state_bandwidth},
                                  compression_.states(), options_.cholesky_rank, &P, nullptr,
                                  error))
    return false;
  contraction_design_ = P.transpose();  // column j: the features of c_j
  if (!contraction_lasso_) contraction_lasso_ = CreateConstrainedLasso(options_.lasso, error);
  return contraction_lasso_ && contraction_lasso_->Setup(contraction_design_, error);
}

Eigen::MatrixXd CcmeModel::RawWeights(const RowMatrix& states, int a) const {
  const GaussianKernel K{options_.kernel.state_action_scaling, bandwidth_};
  return W_ * ColumnMajorGram(K, StateActionRows(mdp_, states, a), basis_).transpose();
}

WeightMatrix CcmeModel::ComputeWeights(const RowMatrix& states, int a, RowNorms* raw) const {
  const ScopedBlasThreads blas(1);  // the lassos run under OpenMP
  Eigen::MatrixXd alpha = RawWeights(states, a);  // m × q
  const Eigen::Index q = alpha.cols();
  RowNorms::Record(alpha, raw);
  if (options_.contraction == CcmeContraction::kL1Projection) {
#pragma omp parallel for schedule(static) if (WorthATeam(q))
    for (Eigen::Index i = 0; i < q; ++i) ProjectOrNormaliseL1(alpha.col(i));
  } else if (options_.contraction == CcmeContraction::kClip) {
    for (Eigen::Index i = 0; i < q; ++i) {
      auto col = alpha.col(i);
      col = col.cwiseMax(0.0);
      const double mass = col.sum();
      if (mass > 0.0) col /= mass;
    }
  } else {
    // eq. C.5 where ‖α‖₁ > 1 (inside the ball α is its own projection), then normalise.
    std::vector<int> outside;
    for (Eigen::Index i = 0; i < q; ++i)
      if (alpha.col(i).lpNorm<1>() > 1.0) outside.push_back(static_cast<int>(i));
    if (!outside.empty()) {
      const Eigen::MatrixXd targets = contraction_design_ * alpha(Eigen::all, outside);
      Eigen::MatrixXd beta;
      std::string error;
      // Setup checked the design and α is finite (W is), so the solve cannot fail.
      contraction_lasso_->Solve(targets, 1.0, &beta, nullptr, &error);
      alpha(Eigen::all, outside) = beta;
    }
    for (Eigen::Index i = 0; i < q; ++i) {
      const double norm = alpha.col(i).lpNorm<1>();
      if (norm > 0.0) alpha.col(i) /= norm;
    }
  }
  const auto as_is = [](const Eigen::Ref<const Eigen::VectorXd>&) {
    return [](double v) { return v; };
  };
  return WeightMatrix(SparseRowsOfColumns(alpha, as_is));  // contracted above, in place
}

ParamSpecs CcmeParamSpecs() {
  const CcmeOptions d;
  ParamSpecs s = {
      {.name = "delta",
       .kind = ParamKind::kNumber,
       .fallback = {d.delta},
       .lower = 0,
       .lower_open = true,
       .doc = "delta_lossy: a successor joins C when its best |b|_1 <= 1 combination of C misses it by "
              "more than this (RKHS distance, Alg 26)"},
      {.name = "max_basis",
       .kind = ParamKind::kInteger,
       .fallback = {double(d.max_basis)},
       .lower = 1,
       .doc = "d_max: state-action basis functions |B| at most"},
      {.name = "cholesky_rank",
       .kind = ParamKind::kInteger,
       .fallback = {double(d.cholesky_rank)},
       .lower = 1,
       .doc = "m_chol: rank of the incomplete Cholesky features (matching pursuit targets, LassoSparse)"},
      {.name = "eval_samples",
       .kind = ParamKind::kInteger,
       .fallback = {double(d.eval_samples)},
       .lower = 2,
       .doc = "|D_eval|: transitions matching pursuit fits (a seeded subset when there are more)"}};
  // Alg 20's bandwidths {0.01, ..., 5} (8 log-spaced: the thesis gives no count) and Alg 21's
  // λ ∈ {1e-7, ..., 1} (one per decade).
  for (auto cv : CrossValidationParamSpecs(true)) {
    if (cv.name == "cv_bandwidth_max") cv.fallback = {5.0};
    if (cv.name == "cv_bandwidth_count") cv.fallback = {8};
    if (cv.name == "cv_lambda_max") cv.fallback = {1.0};
    if (cv.name == "cv_lambda_count") cv.fallback = {8};
    s.push_back(cv);
  }
  ParamSpec full = RelearnParamSpec();
  full.doc = "fits (from 1) that cross-validate the basis bandwidth (Alg 19's full updates)";
  s.push_back(full);
  return s;
}

std::unique_ptr<TransitionModel> MakeCcme(CcmeContraction contraction, const ModelInputs& in,
                                          std::string* error) {
  CcmeOptions o;
  o.contraction = contraction;
  if (!ParseBackendName(in.backend, in.name, "lassos", LassoNames(), &o.lasso.type, error))
    return nullptr;
  *in.effective_backend = ToString(o.lasso.type);
  const int action_dim = static_cast<int>(in.mdp.ActionValue(0).size());
  if (!ValidateParams(LassoParamSpecs(o.lasso.type), in.backend_options, "backend",
                      "backend " + *in.effective_backend, in.effective_backend_options, error) ||
      !ReadLassoOptions(*in.effective_backend_options, &o.lasso, error) ||
      !ReadKernelConfig(in.kernel, in.mdp.StateDim(), action_dim, &o.kernel, error) ||
      !in.model.Get("delta", &o.delta, error) || !in.model.Get("max_basis", &o.max_basis, error) ||
      !in.model.Get("cholesky_rank", &o.cholesky_rank, error) ||
      !in.model.Get("eval_samples", &o.eval_samples, error) ||
      !ReadCrossValidationOptions(in.model, true, &o.cv, error) ||
      !ReadRelearnSchedule(in.model, &o.full_updates, error) ||
      !o.IsValid(in.mdp.StateDim(), action_dim, error))
    return nullptr;
  return std::make_unique<CcmeModel>(in.mdp, in.name, o);
}

}  // namespace cmerl
