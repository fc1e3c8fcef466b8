#include "algorithms/models/cme/cme.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "algorithms/common/kernel_setting_checks.h"
#include "algorithms/planning/sparse_rows.h"
#include "backends/base/backend_names.h"
#include "backends/base/stopwatch.h"
#include "backends/base/team_threshold.h"
#include "backends/column_major_gram.h"
#include "backends/kernel.h"
#include "backends/l1_projection.h"
#include "backends/pivoted_cholesky.h"
#include "backends/symmetric_eigen.h"

namespace cmerl {

bool CmeOptions::IsValid(int state_dim, int action_dim, std::string* error) const {
  if (!kernel.IsValid(state_dim, action_dim, error)) return false;
  if ((bandwidth > 0.0) != (regulariser > 0.0)) {
    *error = "set both bandwidth and regulariser (> 0) to skip cross-validation, or neither";
    return false;
  }
  if (bandwidth < 0.0 || regulariser < 0.0) {
    *error = "bandwidth and regulariser must be > 0";
    return false;
  }
  return cv.IsValid(error);
}

CmeModel::CmeModel(const Mdp& mdp, std::string name, const CmeOptions& options)
    : mdp_(mdp), name_(std::move(name)), options_(options),
      system_(CreateKernelSystem(options.system)),
      use_growing_(options.incremental && options.incremental_weights &&
                   IsExact(options.system.type)),
      growing_(options.max_cached_doubles) {}

bool CmeModel::CrossValidate(const Dataset& data, const std::vector<int>& fold_of,
                             CmeCvGrid* grid, std::string* error) const {
  const int n = data.size();
  const RowMatrix X = data.StateActions(mdp_);
  const RowMatrix S1 = data.NextStates();
  const GaussianKernel L{options_.kernel.state_scaling, options_.kernel.state_bandwidth};
  grid->bandwidths = options_.cv.Bandwidths();
  grid->lambdas = options_.cv.Lambdas();
  grid->losses = Eigen::MatrixXd::Zero(grid->bandwidths.size(), grid->lambdas.size());
  // The next-state Gram as L ≈ W Wᵀ (n × r), once for every fold and σ: then Uᵀ L_tr U = G Gᵀ
  // with G = Uᵀ W_tr, 3m²r flop instead of 4m³. r is a few percent of n on mountain car (138 at
  // n = 2000) and 0.4–0.8n on cart-pole (docs/performance.md).
  Eigen::MatrixXd W;
  if (!PivotedCholesky(ColumnMajorGram(L, S1, S1), kCvNextStateGramTolerance, &W)) {
    *error = "cross-validation: the next-state Gram's pivoted Cholesky failed";
    return false;
  }
  for (int f = 0; f < options_.cv.folds; ++f) {
    std::vector<int> tr, te;
    for (int i = 0; i < n; ++i) (fold_of[i] == f ? te : tr).push_back(i);
    if (te.empty() || tr.empty()) continue;
    const RowMatrix Xtr = X(tr, Eigen::all), Xte = X(te, Eigen::all);
    const Eigen::MatrixXd Wtr = W(tr, Eigen::all), Wte = W(te, Eigen::all);
    const double ntr = static_cast<double>(tr.size());
    for (Eigen::Index g = 0; g < grid->bandwidths.size(); ++g) {
      const GaussianKernel k{options_.kernel.state_action_scaling, grid->bandwidths[g]};
      Eigen::MatrixXd U = ColumnMajorGram(k, Xtr, Xtr);
      Eigen::VectorXd eig;
      if (!SymmetricEigen(&U, &eig)) {
        *error = "cross-validation: eigendecomposition failed";
        return false;
      }
      const Eigen::MatrixXd B = U.transpose() * ColumnMajorGram(k, Xtr, Xte);  // tr × te
      const Eigen::MatrixXd G = U.transpose() * Wtr;
      const Eigen::MatrixXd C = G * Wte.transpose();  // Uᵀ L_te
      Eigen::MatrixXd H = Eigen::MatrixXd::Zero(B.rows(), B.rows()), M = H;
      H.selfadjointView<Eigen::Lower>().rankUpdate(B);  // B Bᵀ
      M.selfadjointView<Eigen::Lower>().rankUpdate(G);  // Uᵀ L_tr U
      H = H.cwiseProduct(M);
      H = H.selfadjointView<Eigen::Lower>();
      const Eigen::VectorXd c = B.cwiseProduct(C).rowwise().sum();
      for (Eigen::Index l = 0; l < grid->lambdas.size(); ++l) {
        const Eigen::VectorXd d = (eig.array() + ntr * grid->lambdas[l]).inverse().matrix();
        grid->losses(g, l) += static_cast<double>(te.size()) - 2.0 * d.dot(c) + d.dot(H * d);
      }
    }
  }
  grid->losses /= n;
  return true;
}

bool CmeModel::Fit(const Dataset& data, Rng& rng, FitSummary* summary, std::string* error) {
  const int n = data.size();
  if (n < options_.cv.folds) {
    *error = name_ + ": need at least " + std::to_string(options_.cv.folds) + " transitions";
    return false;
  }
  ++fits_;
  *summary = FitSummary{};
  const int n_old = static_cast<int>(train_.rows());
  const bool relearn = !options_.incremental || system_->size() == 0 || n < n_old ||
                       options_.relearn.RelearnsAt(fits_);
  const RowMatrix X = data.StateActions(mdp_);
  // factored_ still describes the last fit's system, the same backend as this one.
  block_update_ = use_growing_ &&
                  !(n_old > 0 && n > n_old && FreshSupportWeightsAreCheaper(n, n - n_old));
  factored_.Clear();  // it reads the system's A⁻¹, which changes now
  if (relearn) {
    if (options_.bandwidth > 0.0) {
      bandwidth_ = options_.bandwidth;
      lambda_ = options_.regulariser;
      if (!CheckBandwidthResolvesData(X, {options_.kernel.state_action_scaling, bandwidth_},
                                      "model.bandwidth", error) ||
          !CheckRegulariserLeavesKernel(n, lambda_, "model.regulariser", error))
        return false;
    } else {
      Stopwatch start;
      CmeCvGrid grid;
      if (!CrossValidate(data, AssignFolds(n, options_.cv.folds, rng), &grid, error)) return false;
      Eigen::Index g, l;
      summary->cv_loss = grid.losses.minCoeff(&g, &l);
      bandwidth_ = grid.bandwidths[g];
      lambda_ = grid.lambdas[l];
      summary->cross_validated = true;
      summary->cv_seconds = start.Seconds();
    }
    ridge_ = n * lambda_;
    growing_.Clear();
    if (!system_->FactorKernel({options_.kernel.state_action_scaling, bandwidth_}, X, ridge_, error))
      return false;
  } else {
    const RowMatrix X_new = X.bottomRows(n - n_old);
    if (!block_update_) growing_.Clear();
    if (!growing_.Append(system_.get(), {options_.kernel.state_action_scaling, bandwidth_},
                         train_, X_new, ridge_, error))
      return false;
  }
  train_ = X;
  support_ = data.NextStates();
  if (options_.action_factored_weights)
    factored_.Prepare(mdp_, *system_, {options_.kernel.state_action_scaling, bandwidth_},
                      RowMatrix(X.leftCols(mdp_.StateDim())), data.actions());
  summary->bandwidth = bandwidth_;
  summary->ridge = ridge_;
  return true;
}

void CmeModel::Reserve(int samples) {
  system_->Reserve(samples);
  if (use_growing_) growing_.Reserve(samples, samples, mdp_.NumActions());
}

bool CmeModel::Replay(const Dataset& data, Rng& rng, const FitSummary&, std::string* error) {
  FitSummary summary;
  if (!Fit(data, rng, &summary, error)) return false;
  if (block_update_) RefreshSupportWeights(mdp_.NumActions());
  return true;
}

bool CmeModel::FreshSupportWeightsAreCheaper(Eigen::Index n, Eigen::Index m) const {
  // After m rows join, the support's n weights under every action cost about 2n·m·n(|A| + 2)
  // flop by the block update (growing_weights.h) and 2n³ + 2n²|A|² solved afresh by the factored
  // path (action_factored_weights.h, at most |A| actions in the data). The quadrocopter's 81
  // actions make the fresh solve the cheaper below n ≈ 10⁴ (navigation at n = 1800: the block
  // update 5.3 s, the fresh solve 2.7 s); cart-pole's 3 only below n ≈ 990. Switching
  // changes the weights' last bits, so it is only done where the update costs over 10¹⁰ flop:
  // never on the 3-action tasks.
  if (!factored_.ready()) return false;
  const double a = mdp_.NumActions(), nn = static_cast<double>(n) * n;
  const double block = 2.0 * nn * m * (a + 2), fresh = 2.0 * nn * n + 2.0 * nn * a * a;
  return fresh < block && block > 1e10;
}

bool CmeModel::RefreshSupportWeights(int num_actions) const {
  std::vector<RowMatrix> queries;
  for (int a = 0; a < num_actions; ++a) queries.push_back(StateActionRows(mdp_, support_, a));
  const bool all_actions = factored_.ready() && num_actions == mdp_.NumActions();
  return growing_.Refresh(*system_, queries, all_actions ? &factored_ : nullptr, &support_);
}

Eigen::MatrixXd CmeModel::RawWeights(const RowMatrix& states, int a) const {
  Eigen::MatrixXd alpha;
  system_->SolveKernel(StateActionRows(mdp_, states, a), &alpha);
  return alpha;
}

WeightMatrix CmeModel::ComputeWeights(const RowMatrix& states, int a, RowNorms* raw) const {
  Eigen::MatrixXd alpha = RawWeights(states, a);  // n × q, one column per query
  return Contract(alpha, raw);
}

std::vector<WeightMatrix> CmeModel::WeightsAllActions(const RowMatrix& states, int num_actions,
                                                      RowNorms* raw) const {
  // Several actions' kernel columns side by side: one solve reads the system once per chunk of
  // actions, whose right-hand side (n × q per action) stays under options_.max_rhs_doubles.
  std::vector<WeightMatrix> out;
  if (block_update_ && states.rows() == support_.rows() && states == support_) {
    if (RefreshSupportWeights(num_actions)) {
      for (int a = 0; a < num_actions; ++a) {
        if (options_.contraction == Contraction::kL1Projection) {
          out.push_back(ProjectedWeights(growing_.Weights(a), raw));  // reads the cache as it is
          continue;
        }
        auto alpha = growing_.Scratch();  // the cache must survive the in-place contraction
        alpha = growing_.Weights(a);
        out.push_back(Contract(alpha, raw));
      }
      return out;
    }
  }
  const Eigen::Index q = states.rows(), n = std::max<Eigen::Index>(1, train_.rows());
  const Eigen::Index max_rhs = options_.max_rhs_doubles;
  if (factored_.ready() && num_actions == mdp_.NumActions() && q > 0) {
    // Chunks of query states whose weights under every action (and the products behind them,
    // twice that) stay under the budget, and of at most kFactoredChunkStates. The two buffers
    // grow with the chunk, and their first touch costs ~2.8 s/GiB here: navigation's support at
    // n = 2000 took 8.6 s in chunks of 828 states (2 GB of buffers) and 3.2 s in chunks of 25,
    // cold. Each chunk rereads A⁻¹: 8n² bytes against 2n² flop per state.
    const Eigen::Index per = std::clamp<Eigen::Index>(max_rhs / (2 * n * num_actions), 1,
                                                      std::min(q, kFactoredChunkStates));
    std::vector<std::vector<WeightMatrix>> parts(num_actions);
    for (Eigen::Index first = 0; first < q; first += per) {
      const Eigen::Index count = std::min(per, q - first);
      auto alpha = factored_.Solve(states.middleRows(first, count));
      for (int a = 0; a < num_actions; ++a)
        parts[a].push_back(Contract(alpha.middleCols(a * count, count), raw));
    }
    for (auto& p : parts) out.push_back(StackRows(std::move(p)));
    return out;
  }
  const int per_chunk = static_cast<int>(std::clamp<Eigen::Index>(
      max_rhs / std::max<Eigen::Index>(1, n * q), 1, num_actions));
  for (int first = 0; first < num_actions; first += per_chunk) {
    const int count = std::min(per_chunk, num_actions - first);
    RowMatrix queries(q * count, train_.cols());
    for (int c = 0; c < count; ++c)
      queries.middleRows(c * q, q) = StateActionRows(mdp_, states, first + c);
    Eigen::MatrixXd alpha;
    system_->SolveKernel(queries, &alpha);
    for (int c = 0; c < count; ++c) out.push_back(Contract(alpha.middleCols(c * q, q), raw));
  }
  return out;
}

WeightMatrix CmeModel::Contract(Eigen::Ref<Eigen::MatrixXd> alpha, RowNorms* raw) const {
  if (options_.contraction == Contraction::kL1Projection) return ProjectedWeights(alpha, raw);
  const Eigen::Index q = alpha.cols();
  RowNorms::Record(alpha, raw);
#pragma omp parallel for schedule(static) if (WorthATeam(q))
  for (Eigen::Index i = 0; i < q; ++i) {
    auto col = alpha.col(i);
    if (options_.contraction == Contraction::kNormalise) {
      const double norm = col.lpNorm<1>();
      if (norm > 0.0) col /= norm;
    } else {  // kClip
      col = col.cwiseMax(0.0);
      const double mass = col.sum();
      if (mass > 0.0) col /= mass;
    }
    // Subnormal weights slow the planner's dense LU and products by an order of magnitude.
    for (Eigen::Index j = 0; j < col.size(); ++j)
      if (std::abs(col[j]) < std::numeric_limits<double>::min()) col[j] = 0.0;
  }
  return WeightMatrix(RowMatrix(alpha.transpose()));
}

WeightMatrix CmeModel::ProjectedWeights(const Eigen::Ref<const Eigen::MatrixXd>& alpha,
                                        RowNorms* raw) const {
  RowNorms::Record(alpha, raw);
  const auto contraction = [](const Eigen::Ref<const Eigen::VectorXd>& column) {
    return L1Contraction(column);
  };
  return WeightMatrix(SparseRowsOfColumns(alpha, contraction));
}

ParamSpecs CmeParamSpecs() {
  ParamSpecs s = {{.name = "bandwidth",
                   .kind = ParamKind::kNumber,
                   .lower = 0,
                   .lower_open = true,
                   .doc = "σ_SA; with regulariser, fixes both and skips cross-validation"},
                  {.name = "regulariser",
                   .kind = ParamKind::kNumber,
                   .lower = 0,
                   .lower_open = true,
                   .doc = "λ (the ridge is κ = nλ); with bandwidth, fixes both"}};
  for (auto& cv : CrossValidationParamSpecs(true)) s.push_back(cv);
  s.push_back(RelearnParamSpec());
  s.push_back({.name = "incremental_weights",
               .kind = ParamKind::kFlag,
               .fallback = {1},
               .lower = 0,
               .upper = 1,
               .doc = "CME-Schur, exact backends: between relearns update the support's weights by the "
                      "block inverse (O(n²m) for m new rows) instead of solving them again (O(n³))"});
  s.push_back({.name = "action_factored_weights",
               .kind = ParamKind::kFlag,
               .fallback = {1},
               .lower = 0,
               .upper = 1,
               .doc = "schur backend: every action's weights at once from A⁻¹ and the product kernel "
                      "(about |A| times less arithmetic; other backends solve each action)"});
  return s;
}

bool MakeCmeOptions(const Mdp& mdp, const Params& kernel, const Params& model, CmeOptions* o,
                    std::string* error) {
  const int action_dim = static_cast<int>(mdp.ActionValue(0).size());
  return ReadKernelConfig(kernel, mdp.StateDim(), action_dim, &o->kernel, error) &&
         model.Get("bandwidth", &o->bandwidth, error) &&
         model.Get("regulariser", &o->regulariser, error) &&
         ReadCrossValidationOptions(model, true, &o->cv, error) &&
         ReadRelearnSchedule(model, &o->relearn, error) &&
         model.Get("incremental_weights", &o->incremental_weights, error) &&
         model.Get("action_factored_weights", &o->action_factored_weights, error) &&
         o->IsValid(mdp.StateDim(), action_dim, error);
}

std::unique_ptr<TransitionModel> MakeCme(bool incremental, Contraction contraction,
                                         KernelSystemType default_system, const ModelInputs& in,
                                         std::string* error) {
  CmeOptions o;
  o.incremental = incremental;
  o.contraction = contraction;
  o.system.type = default_system;
  if (!ParseBackendName(in.backend, in.name, "compiled in", KernelSystemNames(),
                        &o.system.type, error))
    return nullptr;
  if (!IsCompiledIn(o.system.type)) {
    *error = "backend '" + in.backend + "' is not compiled in (configure with -DWITH_CHOLMOD=ON)";
    return nullptr;
  }
  *in.effective_backend = ToString(o.system.type);
  if (!ValidateParams(KernelSystemParamSpecs(o.system.type), in.backend_options, "backend",
                      "backend " + *in.effective_backend, in.effective_backend_options, error) ||
      !ReadKernelSystemOptions(*in.effective_backend_options, &o.system, error) ||
      !MakeCmeOptions(in.mdp, in.kernel, in.model, &o, error))
    return nullptr;
  return std::make_unique<CmeModel>(in.mdp, in.name, o);
}

}  // namespace cmerl
