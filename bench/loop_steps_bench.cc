// The loop's steps on real models at the sizes the full profile reaches, each at
// n ∈ {1000, 2000, 4000, 7000} with its work as `flops` / `bytes` for the report's floor:
//   BM_RolloutQuery   one lockstep step of the 20 evaluation episodes: CME-Schur-L1ProjSparse's
//                     greedy action at 20 states (α(s, a) for 3 actions, projected, then
//                     r + γ αᵀv);
//   BM_CmeCvFold      one (fold, σ) cell of the plain CME's cross-validation, which serves its
//                     whole λ grid (cme.cc); the CV is folds × |σ| of these.
// (The planner's improvement and BiCGSTAB evaluation are in linear_algebra_bench.cc.)
// Data: cart-pole transitions of uniformly random actions, the settings of bench/peer.
#include <benchmark/benchmark.h>

#include "algorithms/learners/registry.h"
#include "algorithms/models/cme/cme.h"
#include "algorithms/planning/pseudo_mdp.h"
#include "backends/base/params.h"
#include "backends/column_major_gram.h"
#include "backends/pivoted_cholesky.h"
#include "bench/work_counters.h"
#include "data/mdps/registry.h"
#include "data/rollout.h"

namespace cmerl {
namespace {

// Those sizes, each run once (seconds each): the full profile's cart-pole runs reach
// n = 7000.
template <typename B>
B* AtLoopSizes(B* b) {
  return Sized(b)->Arg(1000)->Arg(2000)->Arg(4000)->Arg(7000);
}

Dataset CartPoleData(const Mdp& mdp, int n) {
  Rng rng(1);
  Dataset all(mdp.StateDim());
  const RewardGreedyPolicy any(mdp);
  while (all.size() < n) RolloutEpisodes(mdp, any, {1.0, 1.0}, 100, 0.99, rng, &all);
  return all.Head(n);
}

LearnerSettings PeerSettings() {
  LearnerSettings s;
  s.kernel.Set("state_scaling", std::vector<double>{1, 0.25});
  s.kernel.Set("state_action_scaling", std::vector<double>{1, 0.25, 0.0001});
  s.kernel.Set("state_bandwidth", 0.5);
  s.model.Set("bandwidth", 0.4);
  s.model.Set("regulariser", 1e-5);
  return s;
}

// Floor: the default schur backend's action-factored weights multiply its n × n inverse by the
// 20 states' kernel columns once for all 3 actions (2n²·20 flops, A⁻¹'s 8n² bytes;
// action_factored_weights.h); the kernel columns, the mix over actions and the projections are
// O(n) per column.
void BM_RolloutQuery(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::string error;
  const auto mdp = MakeMdp("cart_pole", true, Params{}, &error);
  const Dataset data = CartPoleData(*mdp, n);
  auto model = MakeTransitionModel("cme_schur_l1proj", *mdp, PeerSettings(), nullptr, &error);
  Rng rng(2);
  FitSummary fit;
  if (!model || !model->Fit(data, rng, &fit, &error)) return state.SkipWithError(error.c_str());
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = Uniform(rng, 0.0, 50.0);
  const PseudoMdpGreedyPolicy policy(*mdp, *model, v, 0.99);
  const RowMatrix states = data.States().topRows(20);
  for (auto _ : state) benchmark::DoNotOptimize(policy.ActMany(states).data());
  Work(state, 2.0 * n * double(n) * 20, 8.0 * n * double(n));
  state.SetLabel(model->Backend());
}
BENCHMARK(BM_RolloutQuery)->Apply([](auto* b) { AtLoopSizes(b); });

// Floor, m = 0.8n training and t = 0.2n held-out points, r the rank of the next-state Gram's
// factor W (cme.cc): the eigendecomposition's tridiagonal reduction and back-transformation
// (4/3 m³ + 2m³; divide and conquer adds its own), B = Uᵀ K_{tr,te} and G = Uᵀ W_tr
// (2m²(t + r)), B Bᵀ and G Gᵀ (m²(t + r)), Uᵀ L_te = G W_teᵀ (2mrt); and the pivoted Cholesky
// of the n × n Gram (n²r − nr² + r³/3), which the whole CV shares but this one cell pays.
void BM_CmeCvFold(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::string error;
  const auto mdp = MakeMdp("cart_pole", true, Params{}, &error);
  const Dataset data = CartPoleData(*mdp, n);
  CmeOptions o;
  o.kernel.state_scaling = Eigen::VectorXd{{1, 0.25}};
  o.kernel.state_action_scaling = Eigen::VectorXd{{1, 0.25, 0.0001}};
  o.kernel.state_bandwidth = 0.5;
  o.cv.bandwidth_count = 1;
  o.cv.bandwidth_min = o.cv.bandwidth_max = 0.4;
  const CmeModel model(*mdp, "cme", o);
  std::vector<int> fold_of(n, 1);  // fold 0 held out; the other folds hold no point
  for (int i = 0; i < n; i += 5) fold_of[i] = 0;
  CmeCvGrid grid;
  for (auto _ : state)
    if (!model.CrossValidate(data, fold_of, &grid, &error)) state.SkipWithError(error.c_str());
  const double m = n - (n + 4) / 5, t = (n + 4) / 5;
  Eigen::MatrixXd W;
  const RowMatrix S1 = data.NextStates();
  PivotedCholesky(ColumnMajorGram({o.kernel.state_scaling, o.kernel.state_bandwidth}, S1, S1),
                  kCvNextStateGramTolerance, &W);
  const double r = static_cast<double>(W.cols());
  const double nn = n;
  Work(state,
       (4.0 / 3 + 2) * m * m * m + 3.0 * m * m * (t + r) + 2.0 * m * r * t +
           nn * nn * r - nn * r * r + r * r * r / 3,
       0.0);
  state.SetLabel("r = " + std::to_string(W.cols()));
}
BENCHMARK(BM_CmeCvFold)->Apply([](auto* b) { AtLoopSizes(b); });

}  // namespace
}  // namespace cmerl
