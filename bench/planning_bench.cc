// Planning on a real pseudo-MDP: KS on quadrocopter navigation (81 actions), the
// weights over the support and 10 policy improvements, as one iteration of fig3_3_quad_nav's KS
// plans them. The data are n transitions of uniformly random actions (ε = 1) from the task's
// start, the bandwidth the quick profile's CV picks (0.1357). The label gives the sweeps.
#include <benchmark/benchmark.h>

#include "algorithms/models/cme/cme.h"
#include "algorithms/models/kernel_smoothing/kernel_smoothing.h"
#include "algorithms/planning/pseudo_mdp.h"
#include "backends/base/params.h"
#include "data/mdps/registry.h"
#include "data/rollout.h"

namespace cmerl {
namespace {

// Navigation (81 actions), n transitions of uniformly random actions (ε = 1) from the task's
// start, and its kernel scalings (fig3_3_quad_nav's). False, and the benchmark skipped, when
// the MDP cannot be made.
bool NavigationData(benchmark::State& state, int n, std::unique_ptr<Mdp>* mdp, Dataset* data,
                    KernelConfig* kernel, Rng& rng) {
  std::string error;
  *mdp = MakeMdp("quad_navigation", true, Params{}, &error);
  if (!*mdp) {
    state.SkipWithError(error.c_str());
    return false;
  }
  Dataset all((*mdp)->StateDim());
  const RewardGreedyPolicy any(**mdp);
  while (all.size() < n) RolloutEpisodes(**mdp, any, {1.0, 1.0}, 100, 0.99, rng, &all);
  *data = all.Head(n);
  kernel->state_scaling = Eigen::VectorXd{{0.2, 0.2, 0.2, 0.01, 0.01, 0.01, 1, 1, 1, 0.01, 0.01, 0.01, 0}};
  kernel->state_action_scaling.resize(16);
  kernel->state_action_scaling << kernel->state_scaling, 0.01, 0.01, 0.01;
  return true;
}

void BM_KsNavigationPlanning(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::string error;
  Rng rng(1);
  std::unique_ptr<Mdp> mdp;
  Dataset data(0);
  KernelSmoothingOptions o;
  if (!NavigationData(state, n, &mdp, &data, &o.kernel, rng)) return;
  o.kernel.state_bandwidth = 1.0;
  o.bandwidth = 0.13572088083;
  KernelSmoothingModel model(*mdp, o);
  FitSummary fit;
  if (!model.Fit(data, rng, &fit, &error)) state.SkipWithError(error.c_str());
  PolicyIterationOptions planner;
  planner.max_improvements = 10;
  planner.evaluation.mode = state.range(1) ? EvaluationMode::kKrylov : EvaluationMode::kTolerance;
  planner.evaluation.tolerance = 1e-6;
  PlanSummary summary;
  for (auto _ : state) summary = PlanPseudoMdp(*mdp, model, 0.99, planner).summary;
  state.counters["weights_s"] = summary.build_seconds;
  state.counters["evaluation_s"] = summary.evaluation_seconds;
  state.counters["nonzeros"] = summary.nonzeros;
  state.counters["sweeps"] = summary.total_sweeps;
  state.SetLabel(std::to_string(summary.improvements) + " improvements, " +
                 std::to_string(summary.total_sweeps) + " sweeps");
}
// Second argument: 0 sweeps to the tolerance, 1 the Krylov solve (what `auto` takes for sparse
// rows).
BENCHMARK(BM_KsNavigationPlanning)
    ->ArgsProduct({{1000, 2000, 4000}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->Iterations(1);

// CME-Schur-L1ProjSparse's support weights from scratch on navigation (81 actions), what the
// planner pays above n ≈ 1800 where the block update's cache no longer fits: second argument 0
// each action's kernel columns solved against A⁻¹ (2·81·n³ flop), 1 the action-factored weights
// (model.action_factored_weights: 2n³ + 2n²·P·81 for the P actions in the data). The data are
// n transitions of uniformly random actions, σ_SA and κ/n of fig3_3_quad_nav's first fit.
void BM_CmeNavigationSupportWeights(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::string error;
  Rng rng(1);
  std::unique_ptr<Mdp> mdp;
  Dataset data(0);
  CmeOptions o;
  if (!NavigationData(state, n, &mdp, &data, &o.kernel, rng)) return;
  o.bandwidth = 0.772226052473;
  o.regulariser = 6.71963657257e-05 / 200;
  o.contraction = Contraction::kL1Projection;
  o.system.type = KernelSystemType::kSchur;
  o.action_factored_weights = state.range(1) != 0;
  CmeModel model(*mdp, "cme_schur_l1proj", o);
  FitSummary fit;
  if (!model.Fit(data, rng, &fit, &error)) state.SkipWithError(error.c_str());
  long long nonzeros = 0;
  for (auto _ : state) {
    nonzeros = 0;
    for (const auto& w : model.WeightsAllActions(model.Support(), 81, nullptr)) nonzeros += w.NonZeros();
  }
  state.counters["nonzeros"] = static_cast<double>(nonzeros);
}
BENCHMARK(BM_CmeNavigationSupportWeights)
    ->ArgsProduct({{1000, 2000}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
}  // namespace cmerl
