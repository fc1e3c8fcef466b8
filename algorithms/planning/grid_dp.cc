#include "algorithms/planning/grid_dp.h"

#include <algorithm>
#include <cmath>

namespace cmerl {

bool GridDpOptions::IsValid(std::string* error) const {
  if (points < 2 || horizon < 1 || !(gamma >= 0.0 && gamma < 1.0) || noise_samples < 0) {
    *error = "grid DP: need points >= 2, horizon >= 1, gamma in [0, 1), noise_samples >= 0";
    return false;
  }
  return true;
}

namespace {

struct Axis {
  double lo, step;
  int n;
  bool periodic;
};

std::vector<Axis> Axes(const Mdp& mdp, int points) {
  const Eigen::VectorXd lo = mdp.StateLower(), hi = mdp.StateUpper(), period = mdp.Periods();
  std::vector<Axis> axes;
  for (int d = 0; d < mdp.StateDim(); ++d) {
    if (period[d] > 0.0) {
      axes.push_back({lo[d], period[d] / points, points, true});
    } else {
      axes.push_back({lo[d], (hi[d] - lo[d]) / (points - 1), points, false});
    }
  }
  return axes;
}

}  // namespace

void GridInterpolation(const Mdp& mdp, const GridDpOptions& options, const State& x,
                       std::vector<std::pair<int, double>>* weights) {
  const std::vector<Axis> axes = Axes(mdp, options.points);
  const int d = static_cast<int>(axes.size());
  std::vector<int> i0(d), i1(d);
  std::vector<double> t(d);
  for (int k = 0; k < d; ++k) {
    const Axis& ax = axes[k];
    double u = (x[k] - ax.lo) / ax.step;
    if (ax.periodic) {
      u = std::fmod(u, static_cast<double>(ax.n));
      if (u < 0) u += ax.n;
      const int i = std::min(static_cast<int>(std::floor(u)), ax.n - 1);
      i0[k] = i;
      i1[k] = (i + 1) % ax.n;
      t[k] = u - i;
    } else {
      u = std::clamp(u, 0.0, static_cast<double>(ax.n - 1));
      const int i = std::min(static_cast<int>(std::floor(u)), ax.n - 2);
      i0[k] = i;
      i1[k] = i + 1;
      t[k] = u - i;
    }
  }
  weights->clear();
  for (int corner = 0; corner < (1 << d); ++corner) {
    double w = 1.0;
    int index = 0;
    for (int k = 0; k < d; ++k) {
      const bool upper = (corner >> k) & 1;
      w *= upper ? t[k] : 1.0 - t[k];
      index = index * axes[k].n + (upper ? i1[k] : i0[k]);
    }
    if (w > 0.0) weights->emplace_back(index, w);
  }
}

FiniteMdp BuildGridMdp(const Mdp& mdp, const GridDpOptions& options, RowMatrix* grid_points) {
  const std::vector<Axis> axes = Axes(mdp, options.points);
  const int d = static_cast<int>(axes.size());
  int total = 1;
  for (const auto& ax : axes) total *= ax.n;
  RowMatrix grid(total, d);
  for (int s = 0; s < total; ++s) {
    int rest = s;
    for (int k = d - 1; k >= 0; --k) {
      grid(s, k) = axes[k].lo + axes[k].step * (rest % axes[k].n);
      rest /= axes[k].n;
    }
  }
  FiniteMdp out;
  out.gamma = options.gamma;
  out.rewards.resize(total, mdp.NumActions());
  Rng rng(options.seed);  // noise-off steps draw nothing
  const int samples = std::max(1, options.noise_samples);
  for (int a = 0; a < mdp.NumActions(); ++a) {
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve((static_cast<size_t>(total) << d) * samples);
    std::vector<std::pair<int, double>> w;
    for (int s = 0; s < total; ++s) {
      const State x = grid.row(s).transpose();
      out.rewards(s, a) = mdp.Reward(x, a);
      for (int k = 0; k < samples; ++k) {
        GridInterpolation(mdp, options, mdp.Step(x, a, rng), &w);
        for (const auto& [j, v] : w) triplets.emplace_back(s, j, v / samples);  // summed
      }
    }
    SparseRowMatrix p(total, total);
    p.setFromTriplets(triplets.begin(), triplets.end());
    out.transitions.emplace_back(std::move(p));
  }
  if (grid_points) *grid_points = std::move(grid);
  return out;
}

bool GridOptimalReturn(const Mdp& mdp, const GridDpOptions& options, GridDpResult* result,
                       std::string* error) {
  if (mdp.Noisy() != (options.noise_samples > 0)) {
    *error = options.noise_samples > 0 ? "noisy grid DP needs the MDP with its noise on"
                                       : "grid DP needs the MDP with its noise off";
    return false;
  }
  if (!options.IsValid(error)) return false;
  // The grid has points^d states (2^d interpolation corners each): only low-dimensional MDPs.
  const double states = std::pow(static_cast<double>(options.points), mdp.StateDim());
  if (mdp.StateDim() > kGridDpMaxStateDim || states > kGridDpMaxStates) {
    *error = "grid DP: " + mdp.Name() + " has " + std::to_string(mdp.StateDim()) +
             " state dimensions (" + std::to_string(options.points) + "^" +
             std::to_string(mdp.StateDim()) + " grid points); it handles at most " +
             std::to_string(kGridDpMaxStateDim) + " dimensions and 1e8 points";
    return false;
  }
  const FiniteMdp grid = BuildGridMdp(mdp, options, nullptr);
  result->values = FiniteHorizonValues(grid, options.horizon);
  Rng rng(options.seed + 1);
  const int starts = mdp.Noisy() ? 1000 : 1;
  std::vector<std::pair<int, double>> w;
  result->start_return = 0.0;
  for (int i = 0; i < starts; ++i) {
    GridInterpolation(mdp, options, mdp.Reset(rng), &w);
    for (const auto& [j, x] : w) result->start_return += x * result->values[j] / starts;
  }
  result->num_states = grid.num_states();
  return true;
}

int GridGreedyPolicy::Act(const State& s) const {
  Rng unused(0);
  std::vector<std::pair<int, double>> w;
  int best = 0;
  double best_q = -INFINITY;
  for (int a = 0; a < mdp_.NumActions(); ++a) {
    GridInterpolation(mdp_, options_, mdp_.Step(s, a, unused), &w);
    double q = mdp_.Reward(s, a);
    for (const auto& [j, x] : w) q += options_.gamma * x * values_[j];
    if (q > best_q) {
      best_q = q;
      best = a;
    }
  }
  return best;
}

}  // namespace cmerl
