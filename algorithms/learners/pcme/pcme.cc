#include "algorithms/learners/pcme/pcme.h"

#include <cmath>

#include "algorithms/common/kernel_basis.h"
#include "algorithms/planning/greedy_action.h"
#include "backends/base/stopwatch.h"
#include "backends/column_major_gram.h"
#include "backends/kernel.h"
#include "backends/symmetric_eigen.h"
#include "data/dataset.h"

namespace cmerl {

namespace {

// The tensor grid of `points` values per coordinate over [lower, upper], first coordinate
// slowest.
RowMatrix GridCentres(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, int points) {
  const int d = static_cast<int>(lower.size());
  long long total = 1;
  for (int k = 0; k < d; ++k) total *= points;
  RowMatrix centres(total, d);
  for (long long i = 0; i < total; ++i) {
    long long rest = i;
    for (int k = d - 1; k >= 0; --k) {
      const double t = static_cast<double>(rest % points) / (points - 1);
      centres(i, k) = lower[k] + t * (upper[k] - lower[k]);
      rest /= points;
    }
  }
  return centres;
}

// W (d × m) = argmin ‖Ψ W − T‖² + λ‖W‖², by the eigendecomposition of ΨᵀΨ, so each λ of the
// grid costs one d × d × m product (Alg 25).
Eigen::MatrixXd RidgeFromEigen(const Eigen::MatrixXd& V, const Eigen::VectorXd& values,
                               const Eigen::MatrixXd& projected, double lambda) {
  const Eigen::VectorXd inv = (values.array().max(0.0) + lambda).inverse();
  return V * (inv.asDiagonal() * projected);
}

}  // namespace

bool PcmeOptions::IsValid(int state_dim, int action_dim, std::string* error) const {
  if (!kernel.IsValid(state_dim, action_dim, error) || !cv.IsValid(error)) return false;
  if (grid_lower.size() != grid_upper.size() ||
      (grid_lower.size() != 0 && grid_lower.size() != state_dim) ||
      !(grid_lower.array() < grid_upper.array()).all()) {
    *error = "pcme: grid_lower and grid_upper need one value per state dimension, lower < upper";
    return false;
  }
  if (!learn_state_features && std::pow(grid_points, state_dim) > 10000) {
    *error = "pcme: a " + std::to_string(grid_points) + "-point grid in " +
             std::to_string(state_dim) +
             " state dimensions has more than 10000 features; set learn_state_features: true";
    return false;
  }
  if (value_lambdas.size() == 0 || !(value_lambdas.array() > 0.0).all()) {
    *error = "pcme: the value lambda grid must be positive";
    return false;
  }
  if (eval_samples < cv.folds) {
    *error = "pcme: eval_samples must be at least cv_folds";
    return false;
  }
  return true;
}

PcmeLearner::PcmeLearner(const Mdp& mdp, std::string name, const PcmeOptions& options,
                         double gamma)
    : mdp_(mdp), name_(std::move(name)), options_(options), gamma_(gamma),
      psi_state_centres_(0, mdp.StateDim()), psi_action_kernel_(mdp.NumActions(), 0),
      policy_(*this) {
  if (!options_.learn_state_features) {
    const Eigen::VectorXd lo = options_.grid_lower.size() ? options_.grid_lower : mdp.StateLower();
    const Eigen::VectorXd hi = options_.grid_upper.size() ? options_.grid_upper : mdp.StateUpper();
    phi_centres_ = GridCentres(lo, hi, options_.grid_points);
    phi_bandwidth_ = options_.kernel.state_bandwidth;
  }
}

Eigen::MatrixXd PcmeLearner::Psi(const RowMatrix& state_actions) const {
  return ColumnMajorGram({options_.kernel.state_action_scaling, psi_bandwidth_}, state_actions,
                         psi_centres_);
}

Eigen::MatrixXd PcmeLearner::StateFeatures(const RowMatrix& states) const {
  return ColumnMajorGram({options_.kernel.state_scaling, phi_bandwidth_}, states, phi_centres_);
}

Eigen::MatrixXd PcmeLearner::ExpectedNextFeatures(const RowMatrix& states,
                                                  const std::vector<int>& a) const {
  RowMatrix X(states.rows(), states.cols() + mdp_.ActionValue(0).size());
  for (Eigen::Index i = 0; i < states.rows(); ++i)
    X.row(i) = StateAction(mdp_, states.row(i).transpose(), a[i]).transpose();
  Eigen::MatrixXd next = Psi(X) * model_;
  if (options_.delta_model) next += StateFeatures(states);
  return next;
}

Eigen::MatrixXd PcmeLearner::ActionValues(const RowMatrix& states) const {
  const Eigen::Index q = states.rows(), ds = states.cols();
  const int actions = mdp_.NumActions();
  // E[φ(s′) | s, a]ᵀw = ψ(s, a)ᵀ(W w) (+ φ(s)ᵀw): one d-vector instead of a q × m product.
  const Eigen::VectorXd u = model_ * value_;
  // With ψ's product kernel every action's ψ(s, a)ᵀu is one product K_S (diag(u) K_Aᵀ): q·d
  // state-kernel values for all actions, where forming each action's Ψ took |A|·q·d (81
  // actions on the quadrocopter).
  const Eigen::MatrixXd state_kernel =
      ColumnMajorGram({options_.kernel.state_action_scaling.head(ds), psi_bandwidth_}, states,
                      psi_state_centres_);
  Eigen::MatrixXd Q = state_kernel * (u.asDiagonal() * psi_action_kernel_.transpose());
  if (options_.delta_model) Q.colwise() += StateFeatures(states) * value_;
  Q *= gamma_;
  for (int a = 0; a < actions; ++a)
    for (Eigen::Index i = 0; i < q; ++i) Q(i, a) += mdp_.Reward(states.row(i).transpose(), a);
  return Q;
}

std::vector<int> PcmeLearner::GreedyActions(const RowMatrix& states) const {
  const Eigen::MatrixXd Q = ActionValues(states);
  std::vector<int> out(states.rows());
  for (Eigen::Index i = 0; i < Q.rows(); ++i) out[i] = GreedyAction(Q.row(i));
  return out;
}

std::vector<int> PcmeLearner::Greedy::ActMany(const RowMatrix& states) const {
  return learner.GreedyActions(states);
}

bool PcmeLearner::LearnPsi(const Dataset& data, const std::vector<int>& eval, bool full,
                           Rng& rng, Eigen::MatrixXd* weights, std::string* error) {
  const int n = data.size();
  const RowMatrix X = data.StateActions(mdp_);
  KernelBasisProblem p;
  p.previous = psi_centres_;
  p.fresh = X.bottomRows(n - n_seen_);
  p.points = X(eval, Eigen::all);
  if (model_.size() == 0 || phi_centres_.rows() == 0) {
    // Alg 16 lines 18–19: the rewards are the first fit's proxy residue.
    p.targets.resize(static_cast<Eigen::Index>(eval.size()), 1);
    for (size_t i = 0; i < eval.size(); ++i) p.targets(i, 0) = data.rewards()[eval[i]];
  } else {
    p.targets = StateFeatures(data.NextStates()(eval, Eigen::all));
    if (options_.delta_model) p.targets -= StateFeatures(data.States()(eval, Eigen::all));
  }
  p.scaling = options_.kernel.state_action_scaling;
  p.bandwidths = full ? options_.cv.Bandwidths() : Eigen::VectorXd::Constant(1, psi_bandwidth_);
  // The backfit's λ (eq. 4.8) is cross-validated with σ over the model's λ grid: a fixed tiny
  // ridge made narrow σ's held-out error explode, so the CV chose the widest σ.
  p.ridges = full ? options_.cv.Lambdas() : Eigen::VectorXd::Constant(1, psi_ridge_);
  p.folds = options_.cv.folds;
  MatchingPursuitOptions mp;
  mp.max_basis = options_.max_basis;
  mp.backfit_every = options_.max_basis;  // one backfit at the end (§4.2.1)
  KernelBasis basis;
  if (!LearnKernelBasis(p, mp, rng, &basis, error)) {
    *error = name_ + " (psi): " + *error;
    return false;
  }
  psi_centres_ = std::move(basis.centres);
  psi_bandwidth_ = basis.bandwidth;
  psi_ridge_ = basis.ridge;
  *weights = std::move(basis.weights);
  // ψ's kernel is a product, ψ_j(s, a) = k_S(s, b_j^s)·k_A(a, b_j^a): its action factor for
  // every action, once per ψ (ActionValues).
  const Eigen::Index ds = mdp_.StateDim(), da = psi_centres_.cols() - ds;
  const Eigen::VectorXd& scaling = options_.kernel.state_action_scaling;
  psi_state_centres_ = psi_centres_.leftCols(ds);
  psi_action_kernel_ = ColumnMajorGram({scaling.tail(da), psi_bandwidth_}, ActionValueRows(mdp_),
                                       RowMatrix(psi_centres_.rightCols(da)));
  return true;
}

bool PcmeLearner::LearnPhi(const Dataset& data, const std::vector<int>& eval,
                           const std::vector<int>& actions, const Eigen::MatrixXd& psi_weights,
                           Rng& rng, std::string* error) {
  const int n = data.size();
  const RowMatrix S = data.States(), S_eval = S(eval, Eigen::all);
  KernelBasisProblem p;
  p.previous = phi_centres_;
  // Every successor since φ's last relearn (φ changes at full updates only).
  p.fresh = data.NextStates().bottomRows(n - n_phi_seen_);
  p.points = S_eval;
  p.targets.resize(static_cast<Eigen::Index>(eval.size()), 1);
  for (size_t i = 0; i < eval.size(); ++i)
    p.targets(i, 0) = mdp_.Reward(S.row(eval[i]).transpose(), actions[eval[i]]);
  if (value_.size() > 0 && psi_weights.cols() == value_.size()) {
    // Alg 17 lines 21–22: the backup r + γ_fit (W ψ(s, π(s)))ᵀ w of the previous value, with ψ
    // just learnt and W its pursuit's (backfitted) weights onto the previous φ.
    RowMatrix X(eval.size(), S.cols() + mdp_.ActionValue(0).size());
    for (size_t i = 0; i < eval.size(); ++i)
      X.row(i) = StateAction(mdp_, S.row(eval[i]).transpose(), actions[eval[i]]).transpose();
    Eigen::VectorXd next = Psi(X) * (psi_weights * value_);
    if (options_.delta_model) next += StateFeatures(S_eval) * value_;
    p.targets.col(0) += options_.fit_gamma * next;
  }
  p.scaling = options_.kernel.state_scaling;
  p.bandwidths = options_.cv.Bandwidths();
  p.folds = options_.cv.folds;
  MatchingPursuitOptions mp;
  mp.max_basis = options_.max_state_features;
  KernelBasis basis;
  if (!LearnKernelBasis(p, mp, rng, &basis, error)) {
    *error = name_ + " (phi): " + *error;
    return false;
  }
  phi_centres_ = std::move(basis.centres);
  phi_bandwidth_ = basis.bandwidth;
  n_phi_seen_ = n;
  value_.resize(0);  // the previous weights refer to the previous features
  return true;
}

bool PcmeLearner::FitModel(const Dataset& data, Rng& rng, FitSummary* summary,
                           std::string* error) {
  const int n = data.size();
  const Eigen::MatrixXd Psi_all = Psi(data.StateActions(mdp_));
  Eigen::MatrixXd T = StateFeatures(data.NextStates());
  if (options_.delta_model) T -= StateFeatures(data.States());
  const Eigen::MatrixXd gram = Psi_all.transpose() * Psi_all, cross = Psi_all.transpose() * T;
  // Alg 25: λ by 5-fold CV of the held-out squared error per point; training sums are the
  // whole data's minus the fold's.
  const Eigen::VectorXd lambdas = options_.cv.Lambdas();
  const std::vector<int> fold_of = AssignFolds(n, options_.cv.folds, rng);
  Eigen::VectorXd losses = Eigen::VectorXd::Zero(lambdas.size());
  for (int f = 0; f < options_.cv.folds; ++f) {
    std::vector<int> test;
    for (int i = 0; i < n; ++i)
      if (fold_of[i] == f) test.push_back(i);
    const Eigen::MatrixXd Psi_f = Psi_all(test, Eigen::all), T_f = T(test, Eigen::all);
    Eigen::MatrixXd V = gram - Psi_f.transpose() * Psi_f;
    Eigen::VectorXd values;
    if (!SymmetricEigen(&V, &values)) {
      *error = name_ + ": the model's cross-validation eigendecomposition failed";
      return false;
    }
    const Eigen::MatrixXd projected = V.transpose() * (cross - Psi_f.transpose() * T_f);
    const Eigen::MatrixXd Psi_f_V = Psi_f * V;
    for (Eigen::Index l = 0; l < lambdas.size(); ++l) {
      const Eigen::VectorXd inv = (values.array().max(0.0) + lambdas[l]).inverse();
      losses[l] += (Psi_f_V * (inv.asDiagonal() * projected) - T_f).squaredNorm() /
                   static_cast<double>(test.size());
    }
  }
  Eigen::Index best;
  summary->cv_loss = losses.minCoeff(&best) / options_.cv.folds;
  Eigen::MatrixXd V = gram;
  Eigen::VectorXd values;
  if (!SymmetricEigen(&V, &values)) {
    *error = name_ + ": the model's eigendecomposition failed";
    return false;
  }
  model_ = RidgeFromEigen(V, values, V.transpose() * cross, lambdas[best]);
  if (!model_.allFinite()) {
    *error = name_ + ": the model regression is not finite";
    return false;
  }
  summary->ridge = lambdas[best];
  return true;
}

bool PcmeLearner::Update(const Dataset& data, Rng& rng, LearnerRecord* record,
                         std::string* error) {
  const int n = data.size();
  if (n < options_.cv.folds) {
    *error = name_ + ": need at least " + std::to_string(options_.cv.folds) + " transitions";
    return false;
  }
  if (n < n_seen_) {
    *error = name_ + ": the data shrank between updates";
    return false;
  }
  const RowMatrix S = data.States();
  // π_{k−1} at the data's states (Alg 11 line 14), before any feature changes: π₀ is greedy in
  // the reward (Alg 11 line 3).
  std::vector<int> actions =
      fits_ == 0 ? RewardGreedyPolicy(mdp_).ActMany(S) : GreedyActions(S);
  ++fits_;
  const bool full = fits_ == 1 || options_.full_updates.RelearnsAt(fits_);
  Stopwatch clock;
  const std::vector<int> eval = EvaluationSubset(n, options_.eval_samples, rng);
  Eigen::MatrixXd psi_weights;
  if (!LearnPsi(data, eval, full, rng, &psi_weights, error)) return false;
  if (options_.learn_state_features && full &&
      !LearnPhi(data, eval, actions, psi_weights, rng, error))
    return false;
  record->fit = FitSummary{};
  if (!FitModel(data, rng, &record->fit, error)) return false;
  record->fit.bandwidth = psi_bandwidth_;
  record->fit.cross_validated = full;
  record->model_seconds = clock.Seconds();
  n_seen_ = n;

  // Planning (Alg 11 lines 13–21).
  clock = Stopwatch();
  ValueProblem problem;
  problem.features = StateFeatures(S);
  problem.gamma = options_.fit_gamma;
  const std::vector<int> fold_of = AssignFolds(n, options_.cv.folds, rng);
  bool stable = false;
  record->plan = PlanSummary{};
  for (int i = 0; i < options_.improvements; ++i) {
    Stopwatch stage;  // Table 7.1's columns: model evaluation, value fit, improvement
    problem.next_features = ExpectedNextFeatures(S, actions);
    record->plan.build_seconds += stage.Seconds();
    stage = Stopwatch();
    problem.rewards.resize(n);
    for (int j = 0; j < n; ++j) problem.rewards[j] = mdp_.Reward(S.row(j).transpose(), actions[j]);
    Eigen::VectorXd losses, w;
    if (!CrossValidateValueLambda(options_.value_fit, problem, options_.value_lambdas, fold_of,
                                  options_.cv.folds, &losses, error))
      return false;
    Eigen::Index best;
    losses.minCoeff(&best);
    if (!FitValueWeights(options_.value_fit, problem, options_.value_lambdas[best], &w, error)) {
      *error = name_ + ": " + *error;
      return false;
    }
    // Alg 11 line 17, with ω = 1 where the previous weights do not exist or mean nothing.
    if (value_.size() == w.size())
      value_ += options_.conservative * (w - value_);
    else
      value_ = w;
    record->plan.evaluation_seconds += stage.Seconds();
    stage = Stopwatch();
    const std::vector<int> improved = GreedyActions(S);
    record->plan.improvement_seconds += stage.Seconds();
    stable = improved == actions;
    actions = improved;
  }
  record->planning_seconds = clock.Seconds();
  record->plan.solve_seconds = record->plan.evaluation_seconds + record->plan.improvement_seconds;
  record->plan.improvements = options_.improvements;
  record->plan.stable = stable;
  record->basis_size = static_cast<int>(psi_centres_.rows());
  record->support_size = static_cast<int>(phi_centres_.rows());
  return true;
}

ParamSpecs PcmeParamSpecs() {
  const PcmeOptions d;
  ParamSpecs s = {
      {.name = "learn_state_features",
       .kind = ParamKind::kFlag,
       .fallback = {0},
       .lower = 0,
       .upper = 1,
       .doc = "phi by matching pursuit on the Bellman backup (Alg 17) instead of the fixed grid"},
      {.name = "grid_points",
       .kind = ParamKind::kInteger,
       .fallback = {double(d.grid_points)},
       .lower = 2,
       .doc = "fixed phi: Gaussian centres per state dimension (15 x 15, sigma_S, §4.2.1)"},
      {.name = "grid_lower",
       .kind = ParamKind::kList,
       .doc = "fixed phi: the grid's lower corner (absent: the MDP's state box)"},
      {.name = "grid_upper",
       .kind = ParamKind::kList,
       .doc = "fixed phi: the grid's upper corner (absent: the MDP's state box)"},
      {.name = "max_basis",
       .kind = ParamKind::kInteger,
       .fallback = {double(d.max_basis)},
       .lower = 1,
       .doc = "d_max: state-action features psi at most (Table 4.1)"},
      {.name = "max_state_features",
       .kind = ParamKind::kInteger,
       .fallback = {double(d.max_state_features)},
       .lower = 1,
       .doc = "m_max: learnt state features phi at most (Table 4.1)"},
      {.name = "eval_samples",
       .kind = ParamKind::kInteger,
       .fallback = {double(d.eval_samples)},
       .lower = 2,
       .doc = "|D_eval|: transitions the matching pursuits fit (a seeded subset when there are more)"},
      {.name = "delta_model",
       .kind = ParamKind::kFlag,
       .fallback = {0},
       .lower = 0,
       .upper = 1,
       .doc = "model the feature change phi(s') - phi(s) instead of phi(s') (the 'delta' model)"},
      {.name = "brm",
       .kind = ParamKind::kFlag,
       .fallback = {0},
       .lower = 0,
       .upper = 1,
       .doc = "fit the value weights by model-based BRM (eq. 4.12) instead of LSTD (eq. 4.13)"},
      {.name = "fit_gamma",
       .kind = ParamKind::kNumber,
       .fallback = {d.fit_gamma},
       .lower = 0,
       .lower_open = true,
       .upper = 1,
       .doc = "gamma_fit: the discount of the value fit (the MDP's gamma stays in q)"},
      {.name = "conservative",
       .kind = ParamKind::kNumber,
       .fallback = {d.conservative},
       .lower = 0,
       .lower_open = true,
       .upper = 1,
       .doc = "omega: w <- w + omega (w_fit - w) per improvement (1: greedy)"},
      {.name = "value_lambda_min",
       .kind = ParamKind::kNumber,
       .fallback = {1e-7},
       .lower = 0,
       .lower_open = true,
       .doc = "smallest lambda of the value fit's CV grid (Alg 12: 1e-7 ... 1)"},
      {.name = "value_lambda_max",
       .kind = ParamKind::kNumber,
       .fallback = {1.0},
       .lower = 0,
       .lower_open = true,
       .doc = "largest lambda of the value fit's CV grid"},
      {.name = "value_lambda_count",
       .kind = ParamKind::kInteger,
       .fallback = {8},
       .lower = 1,
       .doc = "lambdas in the value fit's CV grid (log-spaced)"}};
  // The pursuits' σ grid as CCME's (8 log-spaced in [0.01, 5]); W's λ grid the CME's
  // (20 log-spaced in [1e-7, 1000], §4.2.1).
  for (auto cv : CrossValidationParamSpecs(true)) {
    if (cv.name == "cv_bandwidth_max") cv.fallback = {5.0};
    if (cv.name == "cv_bandwidth_count") cv.fallback = {8};
    s.push_back(cv);
  }
  ParamSpec full = RelearnParamSpec();
  full.fallback = {1, 3, 5};
  full.doc = "fits (from 1) that cross-validate sigma and relearn a learnt phi (§4.2.1: 1, 3, 5)";
  s.push_back(full);
  return s;
}

std::unique_ptr<Learner> MakePcmeLearner(const LearnerInputs& in, std::string* error) {
  if (!in.backend.empty()) {
    *error = in.name + " solves no kernel system: remove backend: '" + in.backend + "'";
    return nullptr;
  }
  PcmeOptions o;
  const int action_dim = static_cast<int>(in.mdp.ActionValue(0).size());
  bool brm = false;
  double lambda_min = 0, lambda_max = 0;
  int lambda_count = 0;
  if (!ReadKernelConfig(in.kernel, in.mdp.StateDim(), action_dim, &o.kernel, error) ||
      !in.model.Get("learn_state_features", &o.learn_state_features, error) ||
      !in.model.Get("grid_points", &o.grid_points, error) ||
      !in.model.Get("grid_lower", &o.grid_lower, error) ||
      !in.model.Get("grid_upper", &o.grid_upper, error) ||
      !in.model.Get("max_basis", &o.max_basis, error) ||
      !in.model.Get("max_state_features", &o.max_state_features, error) ||
      !in.model.Get("eval_samples", &o.eval_samples, error) ||
      !in.model.Get("delta_model", &o.delta_model, error) || !in.model.Get("brm", &brm, error) ||
      !in.model.Get("fit_gamma", &o.fit_gamma, error) ||
      !in.model.Get("conservative", &o.conservative, error) ||
      !in.model.Get("value_lambda_min", &lambda_min, error) ||
      !in.model.Get("value_lambda_max", &lambda_max, error) ||
      !in.model.Get("value_lambda_count", &lambda_count, error) ||
      !ReadCrossValidationOptions(in.model, true, &o.cv, error) ||
      !ReadRelearnSchedule(in.model, &o.full_updates, error))
    return nullptr;
  o.value_fit = brm ? ValueFit::kBrm : ValueFit::kLstd;
  if (!(lambda_max >= lambda_min)) {
    *error = in.name + ": value_lambda_max must be >= value_lambda_min";
    return nullptr;
  }
  o.value_lambdas = LogSpaced(lambda_min, lambda_max, lambda_count);
  o.improvements = in.planner.max_improvements;
  if (!o.IsValid(in.mdp.StateDim(), action_dim, error)) return nullptr;
  return std::make_unique<PcmeLearner>(in.mdp, in.name, o, in.gamma);
}

}  // namespace cmerl
