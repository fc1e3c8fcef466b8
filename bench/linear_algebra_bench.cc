// Micro-benchmarks of the dense kernels the CME family spends its time in. Run: make bench.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>

#include "backends/kernel.h"
#include "backends/kernel_system.h"
#include "backends/l1_projection.h"
#include "backends/random.h"

namespace cmerl {
namespace {

Eigen::MatrixXd RandomMatrix(int r, int c) {
  Rng rng(1);
  Eigen::MatrixXd m(r, c);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = StandardNormal(rng);
  return m;
}

// C = A B for n × n matrices: 2n³ flops.
void BM_Gemm(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Eigen::MatrixXd a = RandomMatrix(n, n), b = RandomMatrix(n, n);
  Eigen::MatrixXd c(n, n);
  for (auto _ : state) {
    c.noalias() = a * b;
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["GFLOP/s"] = benchmark::Counter(2.0 * n * n * n, benchmark::Counter::kIsIterationInvariantRate, benchmark::Counter::kIs1000);
}
BENCHMARK(BM_Gemm)->Arg(1000)->Arg(2000)->Arg(4000)->Unit(benchmark::kMillisecond)->UseRealTime();

// A Gaussian Gram matrix of n points in 3-D.
void BM_Gram(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const RowMatrix x = RandomMatrix(n, 3);
  const GaussianKernel k{Eigen::Vector3d(1, 0.25, 1e-4), 0.3};
  RowMatrix g;
  for (auto _ : state) {
    GramMatrix(k, x, x, &g);
    benchmark::DoNotOptimize(g.data());
  }
}
BENCHMARK(BM_Gram)->Arg(1000)->Arg(2000)->Arg(4000)->Unit(benchmark::kMillisecond)->UseRealTime();

// Factorise K + κI (n³/3 flops) per backend.
void BM_Factor(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto type = static_cast<KernelSystemType>(state.range(1));
  const RowMatrix x = RandomMatrix(n, 3);
  RowMatrix g;
  GramMatrix({Eigen::Vector3d(1, 1, 1), 0.5}, x, x, &g);
  Eigen::MatrixXd a = g;
  a.diagonal().array() += 1e-2;
  auto system = CreateKernelSystem(type);
  std::string error;
  for (auto _ : state) {
    if (!system->Factor(a, 0.0, &error)) state.SkipWithError(error.c_str());
  }
  state.SetLabel(ToString(type));
}
BENCHMARK(BM_Factor)
    ->ArgsProduct({{1000, 2000, 4000}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Projection of n-vectors onto the unit L1 ball (Condat).
void BM_L1Projection(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Eigen::VectorXd y = RandomMatrix(n, 1);
  Eigen::VectorXd x;
  for (auto _ : state) {
    x = y;
    ProjectOntoL1Ball(1.0, x);
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_L1Projection)->Arg(1000)->Arg(4000)->Arg(8000);

}  // namespace
}  // namespace cmerl
