// The lassos of the compressed CME (backends/lasso.h) at the sizes CCME uses: LassoSparse
// (eq. C.5) with m_chol = 200 Cholesky features of |C| ∈ {200, 500} states, on raw weights
// α = W ψ outside the unit ball (one lasso per state-action the pseudo-MDP or the policy asks
// about). 64 targets per iteration; the time per lasso is the reported time / 64. No floor:
// the work of a coordinate-descent path depends on the data, not on a fixed flop count.
#include <benchmark/benchmark.h>

#include "backends/base/random.h"
#include "backends/incomplete_cholesky.h"
#include "backends/kernel.h"
#include "backends/lasso.h"

namespace cmerl {
namespace {

struct LassoSparseFixture {
  Eigen::MatrixXd design;   // Pᵀ: rank × |C|
  Eigen::MatrixXd targets;  // Pᵀα, one column per query
};

// |C| states spread over a 2-D box at the spacing the δ-lossy rule leaves, raw weights
// α = a smooth bump over nearby states plus noise, ‖α‖₁ well above 1 (as the primal weights'
// are before contraction).
LassoSparseFixture MakeFixture(int m, int queries) {
  Rng rng(7);
  RowMatrix C(m, 2);
  for (Eigen::Index i = 0; i < C.size(); ++i) C.data()[i] = Uniform(rng, -1.0, 1.0);
  const GaussianKernel L{Eigen::VectorXd::Ones(2), 0.5};
  KernelSystemOptions o;
  o.type = KernelSystemType::kIncompleteCholesky;
  o.rank_cap = 200;
  o.tolerance = 1e-10;
  IncompleteCholeskySystem chol(o);
  std::string error;
  chol.FactorKernel(L, C, 1.0, &error);
  LassoSparseFixture f;
  f.design = chol.factor().transpose();
  Eigen::MatrixXd alpha(m, queries);
  for (int q = 0; q < queries; ++q) {
    const Eigen::Vector2d centre(Uniform(rng, -1, 1), Uniform(rng, -1, 1));
    for (int j = 0; j < m; ++j)
      alpha(j, q) = 0.2 * std::exp(-(C.row(j).transpose() - centre).squaredNorm() / 0.1) +
                    0.02 * StandardNormal(rng);
  }
  f.targets = f.design * alpha;
  return f;
}

// Args: |C|, lasso type (0 coordinate descent, 1 homotopy, 2 admm).
void BM_LassoSparse(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0));
  const LassoType types[] = {LassoType::kCoordinateDescent, LassoType::kHomotopy, LassoType::kAdmm};
  const LassoSparseFixture f = MakeFixture(m, 64);
  LassoOptions o;
  o.type = types[state.range(1)];
  if (o.type == LassoType::kAdmm) o.tolerance = 1e-6;
  std::string error;
  auto lasso = CreateConstrainedLasso(o, &error);
  lasso->Setup(f.design, &error);
  Eigen::MatrixXd beta;
  LassoStats stats;
  for (auto _ : state) {
    lasso->Solve(f.targets, 1.0, &beta, &stats, &error);
    benchmark::DoNotOptimize(beta.data());
  }
  state.counters["iterations_per_lasso"] =
      static_cast<double>(stats.iterations) / (64.0 * state.iterations());
  state.SetLabel(ToString(o.type));
}
BENCHMARK(BM_LassoSparse)
    ->ArgsProduct({{200, 500}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace cmerl
