#include "algorithms/learners/dqn/dqn.h"

#include <algorithm>
#include <cmath>

#include "backends/base/blas_threads.h"
#include "backends/base/stopwatch.h"

namespace cmerl {

bool DqnOptions::IsValid(std::string* error) const {
  if (!network.IsValid(error)) return false;
  if (updates_per_transition < 1 || target_refresh < 1 || minibatch_size < 1 || !(huber >= 0.0) ||
      !(gamma >= 0.0 && gamma <= 1.0)) {
    *error = "dqn: need updates_per_transition, target_refresh and minibatch_size >= 1, "
             "huber >= 0";
    return false;
  }
  return true;
}

DqnLearner::DqnLearner(const Mdp& mdp, std::string name, const DqnOptions& options)
    : mdp_(mdp), name_(std::move(name)), options_(options),
      scaling_(mdp.StateLower(), mdp.StateUpper()) {
  options_.network.inputs = mdp.StateDim();
  options_.network.linear_outputs = mdp.NumActions();
}

Eigen::MatrixXd DqnLearner::ActionValues(const RowMatrix& states) const {
  RowMatrix q;
  online_->Predict(scaling_.Apply(states), &q);
  return q;
}

std::vector<int> DqnLearner::Greedy::ActMany(const RowMatrix& states) const {
  const Eigen::MatrixXd q = dqn_.ActionValues(states);
  std::vector<int> best(q.rows());
  for (Eigen::Index i = 0; i < q.rows(); ++i) q.row(i).maxCoeff(&best[i]);  // ties: lowest
  return best;
}

double DqnLearner::MinibatchUpdate(const Dataset& data, const RowMatrix& inputs,
                                   const RowMatrix& next, int last, Rng& rng) {
  const int B = options_.minibatch_size;
  std::vector<int> batch(B);
  for (int& i : batch) i = UniformInt(rng, 0, last);
  RowMatrix target_q, q;
  target_->Predict(next(batch, Eigen::all), &target_q);
  online_->Forward(inputs(batch, Eigen::all), &q);
  RowMatrix grad = RowMatrix::Zero(B, q.cols());
  double loss = 0.0;
  for (int b = 0; b < B; ++b) {
    const int i = batch[b];
    const bool terminal = mdp_.IsAbsorbing(data.state(i));
    const double y = data.rewards()[i] + (terminal ? 0.0 : options_.gamma * target_q.row(b).maxCoeff());
    double td = q(b, data.actions()[i]) - y;
    loss += 0.5 * td * td / B;
    if (options_.huber > 0.0) td = std::clamp(td, -options_.huber, options_.huber);
    grad(b, data.actions()[i]) = td / B;
  }
  online_->Backward(grad);
  online_->Step();
  if (++updates_ % options_.target_refresh == 0) target_ = online_->Clone();
  return loss;
}

bool DqnLearner::Update(const Dataset& data, Rng& rng, LearnerRecord* record, std::string* error) {
  const int n = data.size();
  if (n < 1) {
    *error = name_ + ": no transitions to learn from";
    return false;
  }
  if (n < n_seen_ || !online_) {  // a different dataset, or the first update: a fresh network
    online_ = CreateNeuralNetwork(options_.network, rng, error);
    if (!online_) return false;
    target_ = online_->Clone();
    n_seen_ = updates_ = 0;
  }
  const ScopedBlasThreads blas(1);  // small products; runs parallelise across --jobs
  Stopwatch clock;
  const RowMatrix inputs = scaling_.Apply(data.States());
  const RowMatrix next = scaling_.Apply(data.NextStates());
  const int before = updates_;
  double loss_sum = 0.0;
  int loss_count = 0;
  for (int t = n_seen_; t < n; ++t)
    for (int u = 0; u < options_.updates_per_transition; ++u) {
      const double loss = MinibatchUpdate(data, inputs, next, t, rng);
      if (t >= n - std::max(1, (n - n_seen_) / 10)) {  // the last tenth of this update's
        loss_sum += loss;
        ++loss_count;
      }
    }
  if (!std::isfinite(loss_sum) || !online_->Parameters().allFinite()) {
    *error = name_ + ": training diverged (non-finite loss or weights)";
    return false;
  }
  n_seen_ = n;
  *record = LearnerRecord{};
  record->fit.solver_iterations = updates_ - before;
  record->fit.solver_residual = loss_count ? loss_sum / loss_count : 0.0;
  record->model_seconds = clock.Seconds();
  return true;
}

ParamSpecs DqnParamSpecs() {
  const DqnOptions d;
  return {
      {.name = "hidden",
       .kind = ParamKind::kList,
       .fallback = {25, 50, 100, 200, 300},
       .lower = 1,
       .doc = "ReLU layer widths, input side first (App. A.2; the quadrocopter adds 500)"},
      {.name = "learning_rate",
       .kind = ParamKind::kNumber,
       .fallback = {1e-3},
       .lower = 0,
       .lower_open = true,
       .doc = "Adam's rate (App. A.2's OCR reads 1x10^-2; 1e-3 here)"},
      {.name = "init_std",
       .kind = ParamKind::kNumber,
       .fallback = {0.1},
       .lower = 0,
       .doc = "standard deviation of the initial weights (the thesis does not say)"},
      {.name = "updates_per_transition",
       .kind = ParamKind::kInteger,
       .fallback = {double(d.updates_per_transition)},
       .lower = 1,
       .doc = "minibatch updates after each new transition (App. A.2: 5 is best, fig. A.2)"},
      {.name = "target_refresh",
       .kind = ParamKind::kInteger,
       .fallback = {double(d.target_refresh)},
       .lower = 1,
       .doc = "updates between copies of the target network (App. A.2: 100 on 2-D tasks, 2000 quad)"},
      {.name = "minibatch_size",
       .kind = ParamKind::kInteger,
       .fallback = {double(d.minibatch_size)},
       .lower = 1,
       .doc = "transitions per minibatch, drawn with replacement (the thesis does not say)"},
      {.name = "huber",
       .kind = ParamKind::kNumber,
       .fallback = {d.huber},
       .lower = 0,
       .doc = "clip of the TD error in the gradient (Mnih et al. 2015); 0 for the squared loss"},
  };
}

std::unique_ptr<Learner> MakeDqnLearner(const LearnerInputs& in, std::string* error) {
  if (!in.backend.empty()) {
    *error = in.name + " has no backend choice: remove backend: '" + in.backend + "'";
    return nullptr;
  }
  DqnOptions o;
  if (!ReadHiddenWidths(in.model, in.name, &o.network.hidden, error) ||
      !in.model.Get("learning_rate", &o.network.learning_rate, error) ||
      !in.model.Get("init_std", &o.network.init_std, error) ||
      !in.model.Get("updates_per_transition", &o.updates_per_transition, error) ||
      !in.model.Get("target_refresh", &o.target_refresh, error) ||
      !in.model.Get("minibatch_size", &o.minibatch_size, error) ||
      !in.model.Get("huber", &o.huber, error))
    return nullptr;
  o.network.inputs = in.mdp.StateDim();
  o.network.linear_outputs = in.mdp.NumActions();
  o.gamma = in.gamma;
  if (!o.IsValid(error)) return nullptr;
  return std::make_unique<DqnLearner>(in.mdp, in.name, o);
}

}  // namespace cmerl
