// Planning on a real pseudo-MDP (issue 19): KS on quadrocopter navigation (81 actions), the
// weights over the support and 10 policy improvements, as one iteration of fig3_3_quad_nav's KS
// plans them. The data are n transitions of uniformly random actions (ε = 1) from the task's
// start, the bandwidth the quick profile's CV picks (0.1357). The label gives the sweeps.
#include <benchmark/benchmark.h>

#include "algorithms/models/kernel_smoothing/kernel_smoothing.h"
#include "algorithms/planning/pseudo_mdp.h"
#include "backends/params.h"
#include "data/mdps/registry.h"
#include "data/rollout.h"

namespace cmerl {
namespace {

void BM_KsNavigationPlanning(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::string error;
  const auto mdp = MakeMdp("quad_navigation", true, Params{}, &error);
  if (!mdp) {
    state.SkipWithError(error.c_str());
    return;
  }
  Rng rng(1);
  Dataset all(mdp->StateDim());
  const RewardGreedyPolicy any(*mdp);
  while (all.size() < n) RolloutEpisodes(*mdp, any, {1.0, 1.0}, 100, 0.99, rng, &all);
  const Dataset data = all.Head(n);
  KernelSmoothingOptions o;
  o.kernel.state_scaling = Eigen::VectorXd{{0.2, 0.2, 0.2, 0.01, 0.01, 0.01, 1, 1, 1, 0.01, 0.01, 0.01, 0}};
  o.kernel.state_action_scaling.resize(16);
  o.kernel.state_action_scaling << o.kernel.state_scaling, 0.01, 0.01, 0.01;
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
// Second argument: 0 sweeps to the tolerance (what `auto` took for sparse rows before issue
// 19), 1 the Krylov solve (what it takes now).
BENCHMARK(BM_KsNavigationPlanning)
    ->ArgsProduct({{1000, 2000, 4000}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->Iterations(1);

}  // namespace
}  // namespace cmerl
