#include "algorithms/models/kernel_smoothing/kernel_smoothing.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "backends/stopwatch.h"

namespace cmerl {

bool KernelSmoothingOptions::IsValid(int state_dim, int action_dim, std::string* error) const {
  if (!kernel.IsValid(state_dim, action_dim, error)) return false;
  if (bandwidth < 0.0 || !std::isfinite(bandwidth)) {
    *error = "bandwidth must be > 0 (or absent to cross-validate)";
    return false;
  }
  return cv.IsValid(error);
}

KernelSmoothingModel::KernelSmoothingModel(const Mdp& mdp, const KernelSmoothingOptions& options)
    : mdp_(mdp), options_(options), bandwidth_(options.bandwidth) {}

void KernelSmoothingModel::NormaliseRows(double sigma, RowMatrix* D) {
  const double c = 1.0 / (2.0 * sigma * sigma);
  const Eigen::Index rows = D->rows(), cols = D->cols();
#pragma omp parallel for schedule(static)
  for (Eigen::Index i = 0; i < rows; ++i) {
    const double dmin = D->row(i).minCoeff();
    if (!std::isfinite(dmin)) {  // no admissible training point (KBRL, unseen action)
      D->row(i).setZero();
      continue;
    }
    // Relative to the nearest point every kernel value is in (0, 1]; values below 1e-16 of
    // the row's largest cannot change αᵀv by more than n·1e-16 relative, so they are dropped.
    // This makes the weights sparse (KS's CV picks small bandwidths: a few dozen points per
    // row) and keeps subnormals, which slow dense LU ten-fold, out of the planner.
    double total = 0.0;
    for (Eigen::Index j = 0; j < cols; ++j) {
      const double w = KernelExp(-((*D)(i, j) - dmin) * c);  // exp(-inf) = 0 for masked pairs
      (*D)(i, j) = w < kRelativeCutoff ? 0.0 : w;
      total += (*D)(i, j);
    }
    D->row(i) /= total;
  }
}

void KernelSmoothingModel::Distances(const RowMatrix& queries, const std::vector<int>& query_actions,
                                     const RowMatrix& train, const std::vector<int>& train_actions,
                                     RowMatrix* D) const {
  Eigen::VectorXd m = options_.kernel.state_action_scaling;
  const int state_dim = mdp_.StateDim();
  if (options_.delta_action_kernel) m.tail(m.size() - state_dim).setZero();
  ScaledSquaredDistances(queries, train, m, D);
  if (!options_.delta_action_kernel) return;
  for (Eigen::Index i = 0; i < D->rows(); ++i)
    for (Eigen::Index j = 0; j < D->cols(); ++j)
      if (query_actions[i] != train_actions[j]) (*D)(i, j) = INFINITY;
}

Eigen::VectorXd KernelSmoothingModel::CrossValidationLosses(const Dataset& data,
                                                            const Eigen::VectorXd& bandwidths,
                                                            const std::vector<int>& fold_of) const {
  const int n = data.size();
  const RowMatrix X = data.StateActions(mdp_);
  const RowMatrix S1 = data.NextStates();
  const GaussianKernel L{options_.kernel.state_scaling, options_.kernel.state_bandwidth};
  Eigen::VectorXd loss = Eigen::VectorXd::Zero(bandwidths.size());
  for (int f = 0; f < options_.cv.folds; ++f) {
    std::vector<int> tr, te;
    for (int i = 0; i < n; ++i) (fold_of[i] == f ? te : tr).push_back(i);
    if (te.empty() || tr.empty()) continue;
    std::vector<int> a_tr, a_te;
    for (int i : tr) a_tr.push_back(data.actions()[i]);
    for (int i : te) a_te.push_back(data.actions()[i]);
    const RowMatrix Str = S1(tr, Eigen::all), Ste = S1(te, Eigen::all);
    // Everything but the weights is independent of σ_SA: compute it once per fold.
    RowMatrix D, Ltr, Lte;
    Distances(X(te, Eigen::all), a_te, X(tr, Eigen::all), a_tr, &D);
    GramMatrix(L, Str, Str, &Ltr);
    GramMatrix(L, Ste, Str, &Lte);
    for (Eigen::Index g = 0; g < bandwidths.size(); ++g) {
      RowMatrix W = D;
      NormaliseRows(bandwidths[g], &W);
      // Σᵢ L(s'ᵢ, s'ᵢ) − 2 αᵢᵀ L_{S'tr s'ᵢ} + αᵢᵀ L_tr αᵢ, with L(s', s') = 1 (Gaussian).
      const RowMatrix WL = W * Ltr;
      loss[g] += static_cast<double>(te.size()) - 2.0 * W.cwiseProduct(Lte).sum() +
                 WL.cwiseProduct(W).sum();
    }
  }
  return loss / n;
}

bool KernelSmoothingModel::Fit(const Dataset& data, Rng& rng, FitSummary* summary,
                               std::string* error) {
  if (data.size() < 2) {
    *error = Name() + ": need at least two transitions to fit";
    return false;
  }
  train_ = data.StateActions(mdp_);
  support_ = data.NextStates();
  actions_ = data.actions();
  *summary = FitSummary{};
  if (options_.bandwidth > 0.0) {
    bandwidth_ = options_.bandwidth;
  } else {
    Stopwatch start;
    const std::vector<int> fold_of = AssignFolds(data.size(), options_.cv.folds, rng);
    const Eigen::VectorXd grid = options_.cv.Bandwidths();
    const Eigen::VectorXd losses = CrossValidationLosses(data, grid, fold_of);
    Eigen::Index best;
    summary->cv_loss = losses.minCoeff(&best);  // the first minimum on ties
    bandwidth_ = grid[best];
    summary->cross_validated = true;
    summary->cv_seconds = start.Seconds();
  }
  summary->bandwidth = bandwidth_;
  return true;
}

WeightMatrix KernelSmoothingModel::ComputeWeights(const RowMatrix& states, int a, RowNorms*) const {
  RowMatrix W;
  Distances(StateActionRows(mdp_, states, a), std::vector<int>(states.rows(), a), train_, actions_, &W);
  NormaliseRows(bandwidth_, &W);
  return WeightMatrix(SparseRowMatrix(W.sparseView()));
}

std::vector<WeightMatrix> KernelSmoothingModel::WeightsAllActions(const RowMatrix& states,
                                                                  int num_actions,
                                                                  RowNorms* raw) const {
  const int d = mdp_.StateDim();
  const Eigen::Index q = states.rows(), n = train_.rows(), da = train_.cols() - d;
  // Distances sums Σ_k (√m_k y_jk − √m_k x_ik)² coordinate by coordinate, states first; the
  // state block's partial sums are the same for every action, so they are computed once and
  // each action's terms added after, in the same order: the same bits. Above the direct
  // path's dimension Distances takes a GEMM instead, whose sums do not split this way.
  if (train_.cols() > kDirectDistanceMaxDim)
    return TransitionModel::WeightsAllActions(states, num_actions, raw);
  const Eigen::VectorXd root = options_.kernel.state_action_scaling.cwiseSqrt();
  const Eigen::VectorXd action_root =
      options_.delta_action_kernel ? Eigen::VectorXd::Zero(da) : Eigen::VectorXd(root.tail(da));
  RowMatrix DS;
  ScaledSquaredDistances(states, RowMatrix(train_.leftCols(d)),
                         options_.kernel.state_action_scaling.head(d), &DS);
  const RowMatrix ya = (train_.rightCols(da) * action_root.asDiagonal()).transpose();  // da × n
  RowMatrix xa(num_actions, da);
  for (int a = 0; a < num_actions; ++a)
    xa.row(a) = mdp_.ActionValue(a).cwiseProduct(action_root).transpose();
  const double c = 1.0 / (2.0 * bandwidth_ * bandwidth_);

  // The exponents of row i of α(·, a), relative to its nearest admissible point; false when
  // there is none (a zero row).
  const auto exponents = [&](Eigen::Index i, int a, Eigen::ArrayXd* x) {
    *x = DS.row(i).transpose().array();
    for (Eigen::Index k = 0; k < da; ++k) *x += (ya.row(k).transpose().array() - xa(a, k)).square();
    if (options_.delta_action_kernel)
      for (Eigen::Index j = 0; j < n; ++j)
        if (actions_[j] != a) (*x)[j] = INFINITY;
    const double dmin = x->minCoeff();
    if (!std::isfinite(dmin)) return false;
    *x = -(*x - dmin) * c;
    return true;
  };
  // Kept iff KernelExp(x) ≥ kRelativeCutoff = 1e-16 (ln 1e-16 = −36.84): surely above −36.8,
  // never below −37, and exp decides between; so counting needs almost no exp.
  const auto kept = [](double x) {
    return x >= -36.8 || (x >= -37.0 && KernelExp(x) >= kRelativeCutoff);
  };
  const auto count_kept = [&](const Eigen::ArrayXd& x) {
    int count = static_cast<int>((x >= -36.8).count());
    if (((x >= -37.0) && (x < -36.8)).any())
      for (double e : x) count += e < -36.8 && kept(e);
    return count;
  };

  // Two passes, counting then filling, so each action's CSR arrays are allocated once at their
  // size: per-row buffers grown by appending cost more in copies and page faults than the
  // distances themselves (2.5 GB at n = 4000 on the quadrocopter).
  std::vector<SparseRowMatrix> csr(num_actions, SparseRowMatrix(q, n));
  {
    std::vector<std::vector<int>> counts(num_actions, std::vector<int>(q, 0));
#pragma omp parallel
    {
      Eigen::ArrayXd x(n);
#pragma omp for schedule(static)
      for (Eigen::Index i = 0; i < q; ++i)
        for (int a = 0; a < num_actions; ++a)
          if (exponents(i, a, &x))
            counts[a][i] = count_kept(x);
    }
    for (int a = 0; a < num_actions; ++a) {
      int* outer = csr[a].outerIndexPtr();
      outer[0] = 0;
      for (Eigen::Index i = 0; i < q; ++i) outer[i + 1] = outer[i] + counts[a][i];
      csr[a].resizeNonZeros(outer[q]);
    }
  }
#pragma omp parallel
  {
    Eigen::ArrayXd x(n);
    std::vector<int> scratch_index(n);
#pragma omp for schedule(static)
    for (Eigen::Index i = 0; i < q; ++i) {
      for (int a = 0; a < num_actions; ++a) {
        if (!exponents(i, a, &x)) continue;
        const int begin = csr[a].outerIndexPtr()[i];
        int* inner = csr[a].innerIndexPtr() + begin;
        double* w = csr[a].valuePtr() + begin;
        // Compaction without a branch per entry (12% kept, scattered: a branch mispredicts)
        // into the thread's scratch; every entry is written, and k ≤ j keeps it in bounds.
        int k = 0;
        for (Eigen::Index j = 0; j < n; ++j) {
          scratch_index[k] = static_cast<int>(j);
          k += x[j] >= -37.0;
        }
        double total = 0.0;
        int kept_count = 0;
        for (int l = 0; l < k; ++l) {
          const double e = x[scratch_index[l]];
          if (!kept(e)) continue;
          inner[kept_count] = scratch_index[l];
          total += w[kept_count++] = KernelExp(e);
        }
        for (int l = 0; l < kept_count; ++l) w[l] /= total;
      }
    }
  }
  std::vector<WeightMatrix> out;
  out.reserve(num_actions);
  for (auto& m : csr) out.emplace_back(std::move(m));
  return out;
}

ParamSpecs KernelSmoothingParamSpecs() {
  ParamSpecs s = {{"bandwidth", ParamKind::kNumber, {}, 0, true, kNoBound,
                   "σ_SA; absent: cross-validated over the grid below"}};
  for (auto& cv : CrossValidationParamSpecs(false)) s.push_back(cv);
  return s;
}

bool MakeKernelSmoothingOptions(const Mdp& mdp, bool delta, const Params& kernel,
                                const Params& model, KernelSmoothingOptions* o,
                                std::string* error) {
  o->delta_action_kernel = delta;
  const int action_dim = static_cast<int>(mdp.ActionValue(0).size());
  return ReadKernelConfig(kernel, mdp.StateDim(), action_dim, &o->kernel, error) &&
         model.Get("bandwidth", &o->bandwidth, error) &&
         ReadCrossValidationOptions(model, false, &o->cv, error) &&
         o->IsValid(mdp.StateDim(), action_dim, error);
}

}  // namespace cmerl
