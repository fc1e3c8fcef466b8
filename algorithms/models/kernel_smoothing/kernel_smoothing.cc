#include "algorithms/models/kernel_smoothing/kernel_smoothing.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "backends/base/stopwatch.h"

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
#pragma omp parallel for schedule(static) if (rows > 1)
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
    bandwidth_ = options_.bandwidth;  // any σ > 0: relative to the nearest point (NormaliseRows),
                                      // a narrow one is the nearest-neighbour limit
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
  const double c = 1.0 / (2.0 * bandwidth_ * bandwidth_);

  // Pruning, exact (the same entries and bits as Distances, tested). The training points taken
  // with one action share their action coordinates, so a row of α(·, a) adds the same terms
  // t_agk = (√m_k (y_gk − x_ak))² to the state distance of every point of group g; fl(x + t)
  // is monotone in x, so the row's nearest point is found from each group's nearest in the
  // state block alone. And the terms are ≥ 0, so no point whose state distance alone exceeds
  // the row's nearest by 37/c can reach the cutoff: each row lists the points within that
  // radius once and visits only those, for every action (12% of the n² × 81 entries are kept
  // on the quadrocopter).
  const int groups = num_actions;
  const RowMatrix ya = train_.rightCols(da) * action_root.asDiagonal();  // n × da
  RowMatrix xa(num_actions, da);
  for (int a = 0; a < num_actions; ++a)
    xa.row(a) = mdp_.ActionValue(a).cwiseProduct(action_root).transpose();
  // Differences as Distances forms them (scaled, stored, then subtracted), added as x += t·t as
  // it adds them: the compiler may contract that into one fma there, and then does so here.
  const Eigen::Index terms = std::max<Eigen::Index>(da, 1);  // KBRL may have no action term
  RowMatrix differences = RowMatrix::Zero(num_actions * groups, terms);
  std::vector<char> present(groups, 0);
  for (Eigen::Index j = 0; j < n; ++j) {
    const int g = actions_[j];
    if (present[g]) continue;
    present[g] = 1;
    for (int a = 0; a < num_actions; ++a)
      for (Eigen::Index k = 0; k < da; ++k) differences(a * groups + g, k) = ya(j, k) - xa(a, k);
  }
  // KBRL admits only the points taken with a: the others' terms are infinite.
  if (options_.delta_action_kernel)
    for (int a = 0; a < num_actions; ++a)
      for (int g = 0; g < groups; ++g)
        if (g != a) differences(a * groups + g, 0) = INFINITY;
  const auto with_action_terms = [&](double x, int a, int g) {
    const double* t = &differences(a * groups + g, 0);
    for (Eigen::Index k = 0; k < terms; ++k) x += t[k] * t[k];
    return x;
  };
  // An entry is kept iff KernelExp(e) ≥ kRelativeCutoff = 1e-16 (ln 1e-16 = −36.84) for its
  // exponent e = −(x − dmin)·c: surely when e ≥ −36.8, never below −37, and exp decides between.
  // So a kept entry has x − dmin ≤ 37/c up to rounding, which 37.001/c covers.
  const double radius = 37.001 / c;

  // Calls visit(a, count, candidates, exponent) for each row i of each action with an
  // admissible point: the first `count` entries of `candidates` and `exponent`, in index order,
  // are the entries with exponent ≥ −37, every kept one among them.
  struct Scratch {
    std::vector<double> nearest, dmin, exponent;
    std::vector<int> within, candidates;
  };
  const auto make_scratch = [&] {
    return Scratch{std::vector<double>(groups), std::vector<double>(num_actions),
                   std::vector<double>(n), std::vector<int>(n), std::vector<int>(n)};
  };
  const auto for_each_row = [&](Eigen::Index i, Scratch& s, auto&& visit) {
    const double* ds = &DS(i, 0);
    std::fill(s.nearest.begin(), s.nearest.end(), INFINITY);
    for (Eigen::Index j = 0; j < n; ++j) s.nearest[actions_[j]] = std::min(s.nearest[actions_[j]], ds[j]);
    double farthest = -INFINITY;  // the largest of the actions' nearest sums
    for (int a = 0; a < num_actions; ++a) {
      double dmin = INFINITY;
      for (int g = 0; g < groups; ++g)
        if (present[g]) dmin = std::min(dmin, with_action_terms(s.nearest[g], a, g));
      s.dmin[a] = dmin;
      if (std::isfinite(dmin)) farthest = std::max(farthest, dmin);
    }
    if (!std::isfinite(farthest)) return;  // no admissible point for any action: zero rows
    const double reach = farthest + radius;
    int near = 0;  // the points that may be kept for some action, in index order
    for (Eigen::Index j = 0; j < n; ++j) {
      s.within[near] = static_cast<int>(j);
      near += ds[j] <= reach;
    }
    for (int a = 0; a < num_actions; ++a) {
      const double dmin = s.dmin[a];
      if (!std::isfinite(dmin)) continue;  // no admissible point: a zero row
      // Without a branch per entry (most are kept, unpredictably): every candidate is written,
      // and the count advances past those that may be kept.
      int count = 0;
      for (int l = 0; l < near; ++l) {
        const int j = s.within[l];
        const double e = -(with_action_terms(ds[j], a, actions_[j]) - dmin) * c;
        s.candidates[count] = j;
        s.exponent[count] = e;
        count += e >= -37.0;
      }
      visit(a, count, s.candidates.data(), s.exponent.data());
    }
  };
  const auto count_kept = [&](int count, const double* exponent) {
    int kept_count = 0;
    for (int l = 0; l < count; ++l) {
      const double e = exponent[l];
      kept_count += e >= -36.8 || KernelExp(e) >= kRelativeCutoff;  // exp only on [−37, −36.8)
    }
    return kept_count;
  };

  // Two passes, counting then filling, so each action's CSR arrays are allocated once at their
  // size (158 M entries, 1.9 GB at n = 4000 on the quadrocopter).
  std::vector<SparseRowMatrix> csr(num_actions, SparseRowMatrix(q, n));
  {
    std::vector<std::vector<int>> counts(num_actions, std::vector<int>(q, 0));
#pragma omp parallel if (q > 1)
    {
      Scratch scratch = make_scratch();
#pragma omp for schedule(static)
      for (Eigen::Index i = 0; i < q; ++i)
        for_each_row(i, scratch, [&](int a, int count, const int*, const double* exponent) {
          counts[a][i] = count_kept(count, exponent);
        });
    }
    for (int a = 0; a < num_actions; ++a) {
      int* outer = csr[a].outerIndexPtr();
      outer[0] = 0;
      for (Eigen::Index i = 0; i < q; ++i) outer[i + 1] = outer[i] + counts[a][i];
      csr[a].resizeNonZeros(outer[q]);
    }
  }
#pragma omp parallel if (q > 1)
  {
    Scratch scratch = make_scratch();
#pragma omp for schedule(static)
    for (Eigen::Index i = 0; i < q; ++i) {
      for_each_row(i, scratch, [&](int a, int count, const int* candidates, const double* exponent) {
        const int begin = csr[a].outerIndexPtr()[i];
        int* inner = csr[a].innerIndexPtr() + begin;
        double* w = csr[a].valuePtr() + begin;
        int kept_count = 0;
        double total = 0.0;
        for (int l = 0; l < count; ++l) {
          const double e = exponent[l];
          if (e < -36.8 && KernelExp(e) < kRelativeCutoff) continue;
          inner[kept_count] = candidates[l];
          total += w[kept_count++] = KernelExp(e);
        }
        for (int l = 0; l < kept_count; ++l) w[l] /= total;
      });
    }
  }
  std::vector<WeightMatrix> out;
  out.reserve(num_actions);
  for (auto& m : csr) out.emplace_back(std::move(m));
  return out;
}

ParamSpecs KernelSmoothingParamSpecs() {
  ParamSpecs s = {{.name = "bandwidth",
                   .kind = ParamKind::kNumber,
                   .lower = 0,
                   .lower_open = true,
                   .doc = "σ_SA; absent: cross-validated over the grid below"}};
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
