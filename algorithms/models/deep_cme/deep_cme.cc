#include "algorithms/models/deep_cme/deep_cme.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "algorithms/models/deep_cme/rkhs_loss.h"
#include "algorithms/models/deep_cme/top_n_max.h"
#include "backends/base/backend_names.h"
#include "backends/base/blas_threads.h"

namespace cmerl {

namespace {

RowMatrix Gram(const GaussianKernel& k, const RowMatrix& X, const RowMatrix& Y) {
  RowMatrix g;
  GramMatrix(k, X, Y, &g);
  return g;
}

const char* VariantName(DeepCmeVariant v) {
  switch (v) {
    case DeepCmeVariant::kSoftmax: return "dccme";
    case DeepCmeVariant::kTopNMax: return "dccme_topn";
    case DeepCmeVariant::kActive: return "accme";
    case DeepCmeVariant::kActiveReward: return "accme_r";
  }
  return "?";
}

}  // namespace

bool DeepCmeOptions::IsValid(std::string* error) const {
  if (!network.IsValid(error)) return false;
  if (!(w_init_std >= 0.0) || minibatches < 3 || minibatch_size < 1 || top_n < 1 ||
      !(delta > 0.0) || !(l2 >= 0.0) || !(group_shrinkage >= 0.0) || prune_window < 1) {
    *error = std::string(VariantName(variant)) +
             ": need w_init_std >= 0, minibatches >= 3, minibatch_size and top_n >= 1, "
             "delta > 0, l2 and group_shrinkage >= 0, prune_window >= 1";
    return false;
  }
  return true;
}

DeepCmeModel::DeepCmeModel(const Mdp& mdp, std::string name, const DeepCmeOptions& options)
    : mdp_(mdp), name_(std::move(name)), options_(options),
      compression_({options.kernel.state_scaling, options.kernel.state_bandwidth}, options.delta,
                   options.lasso) {
  const int ds = mdp.StateDim();
  const int da = static_cast<int>(mdp.ActionValue(0).size());
  Eigen::VectorXd lo(ds + da), hi(ds + da);
  lo.head(ds) = mdp.StateLower();
  hi.head(ds) = mdp.StateUpper();
  lo.tail(da) = hi.tail(da) = mdp.ActionValue(0);
  for (int a = 1; a < mdp.NumActions(); ++a) {
    lo.tail(da) = lo.tail(da).cwiseMin(mdp.ActionValue(a));
    hi.tail(da) = hi.tail(da).cwiseMax(mdp.ActionValue(a));
  }
  inputs_ = BoxScaling(lo, hi);
  options_.network.inputs = ds + da;
}

RowMatrix DeepCmeModel::Inputs(const RowMatrix& state_actions) const {
  return inputs_.Apply(state_actions);
}

bool DeepCmeModel::Pruned() const {
  return options_.variant == DeepCmeVariant::kActive ||
         options_.variant == DeepCmeVariant::kActiveReward;
}

int DeepCmeModel::KeptLogits() const {
  const int m = static_cast<int>(support_.rows());
  return options_.variant == DeepCmeVariant::kSoftmax ? m : std::min(options_.top_n, m);
}

void DeepCmeModel::GrowSupport(const RowMatrix& added, Rng& rng) {
  const Eigen::Index m = support_.rows(), k = added.rows(), cols = network_->outputs() + 1;
  if (k == 0) return;
  support_.conservativeResize(m + k, added.cols());
  support_.bottomRows(k) = added;
  W_.conservativeResize(m + k, cols);
  for (Eigen::Index i = m; i < m + k; ++i) {
    for (Eigen::Index j = 0; j + 1 < cols; ++j) W_(i, j) = options_.w_init_std * StandardNormal(rng);
    W_(i, cols - 1) = 0.0;  // bias
  }
  adam_->AppendRows(static_cast<int>(k));
  last_nonzero_.resize(m + k, 0);
}

void DeepCmeModel::Prune(const std::vector<int>& keep) {
  support_ = RowMatrix(support_(keep, Eigen::all));
  W_ = RowMatrix(W_(keep, Eigen::all));
  adam_->KeepRows(keep);
  L_CC_ = Eigen::MatrixXd(L_CC_(keep, keep));
  std::vector<int> last;
  for (int j : keep) last.push_back(last_nonzero_[j]);
  last_nonzero_ = std::move(last);
}

bool DeepCmeModel::Fit(const Dataset& data, Rng& rng, FitSummary* summary, std::string* error) {
  const int n = data.size();
  if (n < 1) {
    *error = name_ + ": no transitions to fit";
    return false;
  }
  if (n < n_seen_ || !network_) {  // a different dataset, or the first fit: a fresh model
    compression_ = CompressionSet({options_.kernel.state_scaling, options_.kernel.state_bandwidth},
                                  options_.delta, options_.lasso);
    network_ = CreateNeuralNetwork(options_.network, rng, error);
    if (!network_) return false;
    const auto& o = options_.network;
    adam_ = std::make_unique<RowSparseAdam>(o.learning_rate, o.beta1, o.beta2, o.epsilon);
    support_.resize(0, mdp_.StateDim());
    W_.resize(0, network_->outputs() + 1);
    last_nonzero_.clear();
    if (LearnsReward()) {  // Alg 22 line 4: β ~ N(0, 0.01), as ψ's weights
      beta_.resize(1, network_->outputs() + 1);
      for (Eigen::Index j = 0; j < beta_.size(); ++j)
        beta_.data()[j] = options_.network.init_std * StandardNormal(rng);
      beta_(0, beta_.cols() - 1) = 0.0;
      beta_adam_ = std::make_unique<RowSparseAdam>(o.learning_rate, o.beta1, o.beta2, o.epsilon);
      beta_adam_->AppendRows(1);
    }
    n_seen_ = 0;
  }
  *summary = FitSummary{};
  training_ = DeepCmeTraining{};
  const RowMatrix fresh = data.NextStates().bottomRows(n - n_seen_);
  if (Pruned()) {
    GrowSupport(fresh, rng);
    training_.added = static_cast<int>(fresh.rows());
  } else {
    const int before = compression_.size();
    if (!compression_.Augment(fresh, &training_.added, error)) return false;
    GrowSupport(compression_.states().bottomRows(compression_.size() - before), rng);
  }
  if (support_.rows() == 0) {
    *error = name_ + ": the compression set is empty";
    return false;
  }
  const GaussianKernel L{options_.kernel.state_scaling, options_.kernel.state_bandwidth};
  L_CC_ = Gram(L, support_, support_);
  Train(data, rng);
  if (!W_.allFinite() || !std::isfinite(training_.last_loss)) {
    *error = name_ + ": training diverged (non-finite weights or loss)";
    return false;
  }
  n_seen_ = n;
  summary->solver_iterations = options_.minibatches;
  summary->solver_residual = training_.last_loss;
  return true;
}

void DeepCmeModel::Train(const Dataset& data, Rng& rng) {
  const ScopedBlasThreads blas(1);  // small products; runs parallelise across --jobs
  const RowMatrix X = Inputs(data.StateActions(mdp_));
  const RowMatrix S1 = data.NextStates();
  const GaussianKernel L{options_.kernel.state_scaling, options_.kernel.state_bandwidth};
  const int n = data.size(), M = options_.minibatches, B = options_.minibatch_size;
  const int d = network_->outputs();
  const bool active_variant = Pruned();
  const int shrink_from = M / 3, shrink_to = 2 * M / 3;  // Alg 23's phase boundaries
  const int tenth = std::max(1, M / 10);
  double first_sum = 0.0, last_sum = 0.0, reward_sum = 0.0;
  std::vector<int> batch(B), active_row;
  for (int step = 1; step <= M; ++step) {
    for (int& i : batch) i = UniformInt(rng, 0, n - 1);
    RowMatrix psi;
    network_->Forward(X(batch, Eigen::all), &psi);  // B × d
    const int m = static_cast<int>(support_.rows());
    const RowMatrix Lcs = Gram(L, S1(batch, Eigen::all), support_);  // B × m
    RkhsLossGradient g = ComputeRkhsLoss(psi, W_, L_CC_, Lcs, KeptLogits());
    if (step <= tenth) first_sum += g.loss;
    if (step > M - tenth) last_sum += g.loss;
    if (active_variant)  // Table 6.2's λ₂ on the rows this minibatch updates
      g.W.leftCols(d) += options_.l2 * W_(g.active, Eigen::all).leftCols(d);
    adam_->Step(g.active, g.W, &W_);
    if (LearnsReward()) {  // eq. 6.7: ½(r̂ − r)² averaged over the minibatch
      Eigen::VectorXd residual = psi * beta_.leftCols(d).transpose();
      residual.array() += beta_(0, d);
      for (int b = 0; b < B; ++b) residual[b] -= data.rewards()[batch[b]];
      residual /= B;
      if (step > M - tenth) reward_sum += 0.5 * B * residual.squaredNorm();
      RowMatrix grad_beta(1, d + 1);
      grad_beta.leftCols(d) = residual.transpose() * psi;
      grad_beta(0, d) = residual.sum();
      g.psi += residual * beta_.leftCols(d);  // before β moves: the gradient at this θ, β
      beta_adam_->Step({0}, grad_beta, &beta_);
    }
    network_->Backward(g.psi);
    network_->Step();
    if (!active_variant) continue;
    // Alg 23: the shrinkage phase diminishes the inactive rows (eq. 6.6, η = 1).
    if (step == shrink_from) {
      training_.norms_after_initial = W_.leftCols(d).rowwise().norm();
      std::fill(last_nonzero_.begin(), last_nonzero_.end(), step);
    }
    if (step > shrink_from && step <= shrink_to) {
      active_row.assign(m, 0);
      for (int j : g.active) active_row[j] = 1;
      for (int j = 0; j < m; ++j) {
        auto w = W_.row(j).head(d);
        if (!active_row[j]) {
          const double norm = w.norm();
          w *= norm > 0.0 ? std::max(0.0, 1.0 - options_.group_shrinkage / norm) : 0.0;
        }
        if (w.squaredNorm() > 0.0) last_nonzero_[j] = step;
      }
    }
    if (step == shrink_to) {
      training_.norms_after_shrinkage = W_.leftCols(d).rowwise().norm();
      std::vector<int> keep;
      for (int j = 0; j < m; ++j)
        if (last_nonzero_[j] > step - options_.prune_window) keep.push_back(j);
      // Never below TopNMax's N: a set smaller than N would leave the embedding nothing to pick.
      if (static_cast<int>(keep.size()) >= std::min(options_.top_n, m)) {
        training_.pruned = m - static_cast<int>(keep.size());
        Prune(keep);
      }
    }
  }
  training_.first_loss = first_sum / tenth;
  training_.last_loss = last_sum / tenth;
  training_.reward_loss = reward_sum / tenth;
}

RowMatrix DeepCmeModel::Logits(const RowMatrix& states, int a) const {
  return LogitsOfInputs(Inputs(StateActionRows(mdp_, states, a)));
}

RowMatrix DeepCmeModel::LogitsOfInputs(const RowMatrix& inputs) const {
  RowMatrix psi;
  network_->Predict(inputs, &psi);
  const int d = network_->outputs();
  RowMatrix logits = psi * W_.leftCols(d).transpose();
  logits.rowwise() += W_.col(d).transpose();
  return logits;
}

Eigen::VectorXd DeepCmeModel::Rewards(const Mdp& mdp, const RowMatrix& states, int a) const {
  if (!LearnsReward()) return TransitionModel::Rewards(mdp, states, a);
  RowMatrix psi;
  network_->Predict(Inputs(StateActionRows(mdp_, states, a)), &psi);
  const int d = network_->outputs();
  Eigen::VectorXd r = psi * beta_.leftCols(d).transpose();
  r.array() += beta_(0, d);
  return r;
}

WeightMatrix DeepCmeModel::ComputeWeights(const RowMatrix& states, int a, RowNorms* raw) const {
  return WeightsFromLogits(Logits(states, a));
}

// Chunks of about 4096 rows: ψ (rows × 1000) and the logits (rows × |C|) stay tens of MB.
int DeepCmeModel::ActionsPerChunk(Eigen::Index rows) const {
  return static_cast<int>(std::max<Eigen::Index>(1, 4096 / std::max<Eigen::Index>(1, rows)));
}

RowMatrix DeepCmeModel::ActionBlock(const RowMatrix& states, int first, int last) const {
  const Eigen::Index q = states.rows();
  RowMatrix rows(q * (last - first), states.cols() + mdp_.ActionValue(0).size());
  for (int a = first; a < last; ++a) rows.middleRows(q * (a - first), q) = StateActionRows(mdp_, states, a);
  return rows;
}

std::vector<WeightMatrix> DeepCmeModel::WeightsAllActions(const RowMatrix& states,
                                                          int num_actions, RowNorms* raw) const {
  const Eigen::Index q = states.rows();
  const int chunk = ActionsPerChunk(q);
  std::vector<WeightMatrix> out;
  for (int first = 0; first < num_actions; first += chunk) {
    const int last = std::min(num_actions, first + chunk);
    const RowMatrix logits = LogitsOfInputs(Inputs(ActionBlock(states, first, last)));
    for (int a = first; a < last; ++a)
      out.push_back(WeightsFromLogits(logits.middleRows(q * (a - first), q)));
  }
  return out;
}

Eigen::MatrixXd DeepCmeModel::RewardsAllActions(const Mdp& mdp, const RowMatrix& states,
                                                int num_actions) const {
  if (!LearnsReward()) return TransitionModel::RewardsAllActions(mdp, states, num_actions);
  const Eigen::Index q = states.rows();
  const int chunk = ActionsPerChunk(q), d = network_->outputs();
  Eigen::MatrixXd out(q, num_actions);
  for (int first = 0; first < num_actions; first += chunk) {
    const int last = std::min(num_actions, first + chunk);
    RowMatrix psi;
    network_->Predict(Inputs(ActionBlock(states, first, last)), &psi);
    Eigen::VectorXd r = psi * beta_.leftCols(d).transpose();
    r.array() += beta_(0, d);
    for (int a = first; a < last; ++a) out.col(a) = r.segment(q * (a - first), q);
  }
  return out;
}

WeightMatrix DeepCmeModel::WeightsFromLogits(const RowMatrix& logits) const {
  const Eigen::Index q = logits.rows(), m = logits.cols();
  const int kept = KeptLogits();
  if (kept == m) {  // softmax: dense rows
    RowMatrix alpha = RowMatrix::Zero(q, m);
    for (Eigen::Index i = 0; i < q; ++i) {
      const TopNMaxResult t = TopNMax(logits.row(i).transpose(), kept);
      alpha(i, t.index) = t.probability.transpose();
    }
    return WeightMatrix(std::move(alpha));
  }
  std::vector<Eigen::Triplet<double>> triplets;
  for (Eigen::Index i = 0; i < q; ++i) {
    const TopNMaxResult t = TopNMax(logits.row(i).transpose(), kept);
    for (size_t k = 0; k < t.index.size(); ++k)
      if (t.probability[k] >= std::numeric_limits<double>::min())  // no subnormals
        triplets.emplace_back(static_cast<int>(i), t.index[k], t.probability[k]);
  }
  SparseRowMatrix sparse(q, m);
  sparse.setFromTriplets(triplets.begin(), triplets.end());
  return WeightMatrix(std::move(sparse));
}

ParamSpecs DeepCmeParamSpecs() {
  const DeepCmeOptions d;
  Eigen::VectorXd hidden(d.network.hidden.size());
  for (size_t i = 0; i < d.network.hidden.size(); ++i) hidden[i] = d.network.hidden[i];
  return {
      {.name = "hidden",
       .kind = ParamKind::kList,
       .fallback = {hidden.begin(), hidden.end()},
       .lower = 1,
       .doc = "ReLU layer widths of psi, input side first (Table 6.1; the last is dim psi)"},
      {.name = "learning_rate",
       .kind = ParamKind::kNumber,
       .fallback = {d.network.learning_rate},
       .lower = 0,
       .lower_open = true,
       .doc = "Adam's rate (Table 6.1: 4e-4 on the 2-D tasks, 1e-4 on the quadrocopter)"},
      {.name = "init_std",
       .kind = ParamKind::kNumber,
       .fallback = {d.network.init_std},
       .lower = 0,
       .doc = "standard deviation of psi's initial weights (Table 6.1: variance 0.01)"},
      {.name = "w_init_std",
       .kind = ParamKind::kNumber,
       .fallback = {d.w_init_std},
       .lower = 0,
       .doc = "standard deviation of a new row of W (Table 6.1: variance 1e-4)"},
      {.name = "double_precision",
       .kind = ParamKind::kFlag,
       .fallback = {0.0},
       .lower = 0,
       .upper = 1,
       .doc = "train psi in float64 rather than float32"},
      {.name = "minibatches",
       .kind = ParamKind::kInteger,
       .fallback = {double(d.minibatches)},
       .lower = 3,
       .doc = "M: Adam steps per fit (Table 6.1)"},
      {.name = "minibatch_size",
       .kind = ParamKind::kInteger,
       .fallback = {double(d.minibatch_size)},
       .lower = 1,
       .doc = "transitions per minibatch, drawn with replacement (Table 6.1)"},
      {.name = "top_n",
       .kind = ParamKind::kInteger,
       .fallback = {double(d.top_n)},
       .lower = 1,
       .doc = "N of TopNMax: non-zero weights per state-action (dccme_topn, accme)"},
      {.name = "delta",
       .kind = ParamKind::kNumber,
       .fallback = {d.delta},
       .lower = 0,
       .lower_open = true,
       .doc = "delta_lossy of C's compression (dccme, dccme_topn; Table 5.1)"},
      {.name = "l2",
       .kind = ParamKind::kNumber,
       .fallback = {d.l2},
       .lower = 0,
       .doc = "lambda_2: L2 penalty on active rows of W (accme; Table 6.2)"},
      {.name = "group_shrinkage",
       .kind = ParamKind::kNumber,
       .fallback = {d.group_shrinkage},
       .lower = 0,
       .doc = "lambda_21 of the modified truncated group shrinkage, eq. 6.6 (accme; Table 6.2)"},
      {.name = "prune_window",
       .kind = ParamKind::kInteger,
       .fallback = {double(d.prune_window)},
       .lower = 1,
       .doc = "minibatches a row of W must stay zero before it and its member of C go (accme; Alg 23)"},
  };
}

std::unique_ptr<TransitionModel> MakeDeepCme(DeepCmeVariant variant, const ModelInputs& in,
                                             std::string* error) {
  DeepCmeOptions o;
  o.variant = variant;
  if (!ParseBackendName(in.backend, in.name, "lassos", LassoNames(), &o.lasso.type, error))
    return nullptr;
  *in.effective_backend = "libtorch+" + ToString(o.lasso.type);
  const int action_dim = static_cast<int>(in.mdp.ActionValue(0).size());
  bool double_precision = false;
  if (!ValidateParams(LassoParamSpecs(o.lasso.type), in.backend_options, "backend",
                      "backend " + ToString(o.lasso.type), in.effective_backend_options,
                      error) ||
      !ReadLassoOptions(*in.effective_backend_options, &o.lasso, error) ||
      !ReadKernelConfig(in.kernel, in.mdp.StateDim(), action_dim, &o.kernel, error) ||
      !ReadHiddenWidths(in.model, in.name, &o.network.hidden, error) ||
      !in.model.Get("learning_rate", &o.network.learning_rate, error) ||
      !in.model.Get("init_std", &o.network.init_std, error) ||
      !in.model.Get("w_init_std", &o.w_init_std, error) ||
      !in.model.Get("double_precision", &double_precision, error) ||
      !in.model.Get("minibatches", &o.minibatches, error) ||
      !in.model.Get("minibatch_size", &o.minibatch_size, error) ||
      !in.model.Get("top_n", &o.top_n, error) || !in.model.Get("delta", &o.delta, error) ||
      !in.model.Get("l2", &o.l2, error) ||
      !in.model.Get("group_shrinkage", &o.group_shrinkage, error) ||
      !in.model.Get("prune_window", &o.prune_window, error))
    return nullptr;
  o.network.double_precision = double_precision;
  o.network.inputs = in.mdp.StateDim() + action_dim;
  if (!o.IsValid(error)) return nullptr;
  return std::make_unique<DeepCmeModel>(in.mdp, in.name, o);
}

}  // namespace cmerl
