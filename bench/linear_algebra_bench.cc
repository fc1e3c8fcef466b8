// Micro-benchmarks of the kernels the CME family spends its time in. Run: make bench.
// Every benchmark reports the work it does as counters `flops` and `bytes` (per iteration);
// bench/report/bench_report.cc divides them by the GEMM peak (BM_Gemm) and stream bandwidth
// (BM_Stream) measured in the same run to give each its floor.
#include <benchmark/benchmark.h>

#include <algorithm>

#include <Eigen/Dense>

#include "algorithms/models/cme/growing_weights.h"
#include "algorithms/planning/finite_mdp.h"
#include "backends/base/blas_threads.h"
#include "backends/base/random.h"
#include "backends/kernel.h"
#include "backends/kernel_system.h"
#include "backends/l1_projection.h"
#include "backends/least_squares.h"
#include "backends/symmetric_eigen.h"
#include "backends/thin_product.h"
#include "bench/work_counters.h"

namespace cmerl {
namespace {

Eigen::MatrixXd RandomMatrix(int r, int c, std::uint64_t seed = 1) {
  Rng rng(seed);
  Eigen::MatrixXd m(r, c);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = StandardNormal(rng);
  return m;
}

// The peak: C = A B for n × n matrices, 2n³ flops.
void BM_Gemm(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Eigen::MatrixXd a = RandomMatrix(n, n, 1), b = RandomMatrix(n, n, 2);
  Eigen::MatrixXd c(n, n);
  for (auto _ : state) {
    c.noalias() = a * b;
    benchmark::DoNotOptimize(c.data());
  }
  Work(state, 2.0 * n * n * n, 0.0);
}
BENCHMARK(BM_Gemm)->Arg(2000)->Arg(4000)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(3);

// The bandwidth: the STREAM triad a = b + s c over 64 MB arrays, 24 bytes per element.
void BM_Stream(benchmark::State& state) {
  const Eigen::Index n = 8 << 20;
  Eigen::VectorXd a = Eigen::VectorXd::Zero(n), b = Eigen::VectorXd::Ones(n), c = Eigen::VectorXd::Ones(n);
  for (auto _ : state) {
#pragma omp parallel for schedule(static)
    for (Eigen::Index i = 0; i < n; ++i) a[i] = b[i] + 3.0 * c[i];
    benchmark::DoNotOptimize(a.data());
  }
  Work(state, 0.0, 24.0 * n);
}
BENCHMARK(BM_Stream)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(3);

// Points shaped like cart-pole's scaled state-actions: θ ∈ (−π, π], θ̇/2 ∈ [−5, 5], three
// actions at −0.5, 0, 0.5 (50 N · √1e-4); σ = 0.5.
RowMatrix CartPoleLikePoints(int n, std::uint64_t seed) {
  Rng rng(seed);
  RowMatrix x(n, 3);
  for (int i = 0; i < n; ++i) {
    x(i, 0) = Uniform(rng, -M_PI, M_PI);
    x(i, 1) = Uniform(rng, -5.0, 5.0);
    x(i, 2) = 0.5 * UniformInt(rng, -1, 1);
  }
  return x;
}
const GaussianKernel kKernel{Eigen::Vector3d(1, 1, 1), 0.5};
constexpr double kRidge = 1e-2;

// The symmetric n × n Gram (lower triangle computed, mirrored): floor = writing 8n² bytes.
// range(1) = 0: into a buffer touched before (as the kernel systems and CME-Schur's weights
// keep theirs, backends/base/capacity.h); 1: into a fresh one each time, whose first touch (page
// faults, ~2.3 s/GiB here) the time then includes.
void BM_Gram(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const bool fresh = state.range(1) == 1;
  const RowMatrix x = CartPoleLikePoints(n, 1);
  RowMatrix g = RowMatrix::Zero(n, n);
  for (auto _ : state) {
    if (fresh) {
      state.PauseTiming();
      g = RowMatrix();
      state.ResumeTiming();
    }
    GramMatrix(kKernel, x, x, &g);
    benchmark::DoNotOptimize(g.data());
  }
  Work(state, 0.0, 8.0 * n * n);
  state.SetLabel(fresh ? "fresh buffer" : "reused buffer");
}
BENCHMARK(BM_Gram)->ArgsProduct({{1000, 2000, 4000, 8000}, {0, 1}})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_GramFloat(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const RowMatrix x = CartPoleLikePoints(n, 1);
  RowMatrixF g(n, n);
  for (auto _ : state) {
    GramMatrixFloat(kKernel, x, x, &g);
    benchmark::DoNotOptimize(g.data());
  }
  Work(state, 0.0, 4.0 * n * n);
}
BENCHMARK(BM_GramFloat)->Arg(1000)->Arg(2000)->Arg(4000)->Arg(8000)->Unit(benchmark::kMillisecond)->UseRealTime();

KernelSystemType Type(const benchmark::State& state) {
  return static_cast<KernelSystemType>(state.range(1));
}

// Dense backends factor the prebuilt Gram (matrix path); cholmod and incomplete_cholesky take
// the points path, so their times include building their tapered / partial Gram.
bool FactorFixture(KernelSystem* s, const RowMatrix& x, const Eigen::MatrixXd* gram,
                   std::string* error) {
  if (IsExact(s->type())) return s->Factor(*gram, kRidge, error);
  return s->FactorKernel(kKernel, x, kRidge, error);
}

Eigen::MatrixXd DenseGram(const RowMatrix& x) {
  RowMatrix g;
  GramMatrix(kKernel, x, x, &g);
  return Eigen::Map<const Eigen::MatrixXd>(g.data(), g.rows(), g.cols());
}

void BM_Factor(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const RowMatrix x = CartPoleLikePoints(n, 1);
  const Eigen::MatrixXd gram = IsExact(Type(state)) ? DenseGram(x) : Eigen::MatrixXd();
  auto system = CreateKernelSystem(Type(state));
  std::string error;
  for (auto _ : state)
    if (!FactorFixture(system.get(), x, &gram, &error)) state.SkipWithError(error.c_str());
  Work(state, system->FactorFlops(), 0.0);
  state.SetLabel(ToString(Type(state)));
}

// Append 200 rows to a factor of n (only the append is timed).
void BM_Append(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), k = 200;
  const RowMatrix all = CartPoleLikePoints(n + k, 1);
  const RowMatrix x = all.topRows(n), x_new = all.bottomRows(k);
  const bool exact = IsExact(Type(state));
  const Eigen::MatrixXd gram = exact ? DenseGram(all) : Eigen::MatrixXd();
  auto system = CreateKernelSystem(Type(state));
  std::string error;
  double flops = 0.0, bytes = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    const Eigen::MatrixXd old = exact ? Eigen::MatrixXd(gram.topLeftCorner(n, n)) : Eigen::MatrixXd();
    if (!FactorFixture(system.get(), x, &old, &error)) state.SkipWithError(error.c_str());
    state.ResumeTiming();
    const bool ok = exact ? system->Append(gram.block(0, n, n, k), gram.block(n, n, k, k), &error)
                          : system->AppendKernel(x_new, &error);
    if (!ok) state.SkipWithError(error.c_str());
  }
  const double dn = n;
  switch (Type(state)) {
    case KernelSystemType::kSchur:  // E = A⁻¹B (reads A⁻¹), A⁻¹ += E S⁻¹ Eᵀ in place (reads, writes)
      flops = 4.0 * dn * dn * k;
      bytes = 3.0 * 8.0 * dn * dn;
      break;
    case KernelSystemType::kEigen:
    case KernelSystemType::kLapack:  // L⁻¹B, reading L's lower triangle; the rows go in place
      flops = dn * dn * k;
      bytes = 4.0 * dn * dn;
      break;
    default:  // refactorisation (cholmod) or extension (incomplete_cholesky)
      flops = system->FactorFlops();
  }
  Work(state, flops, bytes);
  state.SetLabel(ToString(Type(state)));
}

// Solve with `rhs` right-hand sides: 1 or n (state.range(2) = 0: one, 1: n).
void BM_Solve(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int rhs = state.range(2) ? n : 1;
  const RowMatrix x = CartPoleLikePoints(n, 1), q = CartPoleLikePoints(rhs, 2);
  const Eigen::MatrixXd gram = IsExact(Type(state)) ? DenseGram(x) : Eigen::MatrixXd();
  auto system = CreateKernelSystem(Type(state));
  std::string error;
  if (!FactorFixture(system.get(), x, &gram, &error)) state.SkipWithError(error.c_str());
  // The dense backends get the kernel columns prebuilt; the approximate ones build their own
  // (tapered / dense) right-hand sides inside SolveKernel, as the CME calls them.
  RowMatrix b;
  GramMatrix(kKernel, x, q, &b);
  const Eigen::MatrixXd B = b;
  Eigen::MatrixXd out;
  for (auto _ : state) {
    if (IsExact(Type(state))) system->Solve(B, &out);
    else system->SolveKernel(q, &out);
    benchmark::DoNotOptimize(out.data());
  }
  const double matrix_bytes = Type(state) == KernelSystemType::kSchur ? 8.0 * n * n : 4.0 * n * n;
  Work(state, system->SolveFlops(rhs), IsExact(Type(state)) ? matrix_bytes : 0.0);
  state.SetLabel(ToString(Type(state)) + (rhs == 1 ? " 1 rhs" : " n rhs"));
}

std::vector<int64_t> Backends() {
  std::vector<int64_t> out;
  for (const auto& name : KernelSystemNames()) {
    KernelSystemType t;
    FromString(name, &t);
    out.push_back(static_cast<int64_t>(t));
  }
  return out;
}

// eigen's single-threaded LLT and triangular solves and schur's explicit inverse stop at 4000
// (at 8000 they alone would take minutes); the others run to 8000.
void BackendSizes(benchmark::internal::Benchmark* b, bool with_rhs) {
  for (int64_t t : Backends()) {
    const bool slow = t == static_cast<int64_t>(KernelSystemType::kEigen) ||
                      t == static_cast<int64_t>(KernelSystemType::kSchur);
    for (int64_t n : {1000, 2000, 4000, 8000}) {
      if (slow && n > 4000) continue;
      if (with_rhs) {
        b->Args({n, t, 0});
        b->Args({n, t, 1});
      } else {
        b->Args({n, t});
      }
    }
  }
}
BENCHMARK(BM_Factor)->Apply([](auto* b) { Sized(b); BackendSizes(b, false); });
BENCHMARK(BM_Append)->Apply([](auto* b) { Sized(b); BackendSizes(b, false); });
BENCHMARK(BM_Solve)->Apply([](auto* b) { Sized(b); BackendSizes(b, true); });

// CME-Schur's raw support weights for 3 actions (n queries each) at n, growing from n − 200:
// solved from scratch (range(1) = 0: 2n²·3n flops on the lapack factor) or updated by the
// block inverse (1: growing_weights.h, Append's E and S and the system's own append included:
// BM_Append times the append alone). Update flops: Bᵀα and Eβ, 2·2·m·n₀·q₀ per action, and the
// new queries' columns, 2n²m per action (m = 200, q₀ = n₀).
std::vector<RowMatrix> SupportQueries(const RowMatrix& states) {
  std::vector<RowMatrix> q(3, states);
  for (int a = 0; a < 3; ++a) q[a].col(2).setConstant(0.5 * (a - 1));
  return q;
}

void BM_SupportWeights(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), m = 200, n0 = n - m;
  const bool update = state.range(1) == 1;
  const RowMatrix all = CartPoleLikePoints(n, 1), support = CartPoleLikePoints(n, 2);
  const std::vector<RowMatrix> queries = SupportQueries(support);
  std::string error;
  auto system = CreateKernelSystem(KernelSystemType::kLapack);
  GrowingWeights growing(1LL << 30);
  for (auto _ : state) {
    state.PauseTiming();
    if (!system->FactorKernel(kKernel, update ? all.topRows(n0) : all, kRidge, &error))
      state.SkipWithError(error.c_str());
    growing.Clear();
    if (update) growing.Refresh(*system, SupportQueries(support.topRows(n0)));  // weights at n₀
    state.ResumeTiming();
    if (update) {
      if (!growing.Append(system.get(), kKernel, all.topRows(n0), all.bottomRows(m), kRidge, &error))
        state.SkipWithError(error.c_str());
    }
    growing.Refresh(*system, queries);
    benchmark::DoNotOptimize(growing.Weights(2).data());
  }
  const double dn = n, dn0 = n0;
  const double flops = update ? 3.0 * (4.0 * m * dn0 * dn0 + 2.0 * dn * dn * m) + 2.0 * dn0 * dn0 * m
                              : 3.0 * 2.0 * dn * dn * dn;
  Work(state, flops, 0.0);
  state.SetLabel(update ? "block update" : "solved");
}
BENCHMARK(BM_SupportWeights)->Apply([](auto* b) {
  Sized(b);
  b->ArgsProduct({{1000, 2000, 4000, 7000}, {0, 1}});
});

// The eigendecomposition every ridge CV makes once per fold (PCME's ΨᵀΨ is d × d, d ≤ 500):
// LAPACK's dsyevd (arg 1) against Eigen's SelfAdjointEigenSolver (arg 0). Flops counted as
// 4/3 n³ to tridiagonalise plus 2n³ to back-transform the vectors (the divide and conquer
// itself is data-dependent and left out), so the fraction of the floor is an upper bound.
void BM_SymmetricEigen(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Eigen::MatrixXd b = RandomMatrix(2 * n, n);
  const Eigen::MatrixXd a = b.transpose() * b;
  for (auto _ : state) {
    if (state.range(1) == 1) {
      Eigen::MatrixXd v = a;
      Eigen::VectorXd w;
      if (!SymmetricEigen(&v, &w)) state.SkipWithError("dsyevd failed");
      benchmark::DoNotOptimize(v.data());
    } else {
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(a);
      benchmark::DoNotOptimize(eig.eigenvectors().data());
    }
  }
  Work(state, (4.0 / 3.0 + 2.0) * n * n * n, 0.0);
}
BENCHMARK(BM_SymmetricEigen)
    ->ArgsProduct({{200, 500, 1000}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Projection of n-vectors onto the unit L1 ball (Michelot): in cache, 16n bytes read and written.
void BM_L1Projection(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Eigen::VectorXd y = RandomMatrix(n, 1);
  Eigen::VectorXd x;
  for (auto _ : state) {
    x = y;
    ProjectOntoL1Ball(1.0, x);
    benchmark::DoNotOptimize(x.data());
  }
  Work(state, 0.0, 16.0 * n);
}
BENCHMARK(BM_L1Projection)->Arg(1000)->Arg(2000)->Arg(4000)->Arg(8000);

// The CME's weights at q query states, α = A⁻¹ K (n × n times n × q, 2n²q flops, A⁻¹'s 8n² bytes
// read once), on one thread as the loop runs: range(2) = 0 the general product (OpenBLAS, which
// packs A⁻¹ first), 1 and 2 backends/thin_product.h's AVX2 and AVX-512 kernels. q = 2 and 20 are
// the rollouts' collection and evaluation steps, 64 the planner's chunks (kFactoredChunkStates).
void BM_ThinProduct(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), q = static_cast<int>(state.range(1));
  const ThinProductKernel kernel =
      state.range(2) == 2 ? ThinProductKernel::kAvx512 : ThinProductKernel::kAvx2;
  const std::vector<ThinProductKernel> here = ThinProductKernelsHere();
  if (state.range(2) > 0 && std::find(here.begin(), here.end(), kernel) == here.end()) {
    state.SkipWithError("this CPU lacks the kernel's instruction set");
    return;
  }
  const Eigen::MatrixXd inverse = RandomMatrix(n, n, 1);
  const RowMatrix k = RandomMatrix(n, q, 2);
  Eigen::MatrixXd alpha(n, q);
  const ScopedBlasThreads one(1);
  for (auto _ : state) {
    if (state.range(2) == 0)
      alpha.noalias() = inverse * k;
    else
      ThinProduct(inverse, k, alpha, kernel);
    benchmark::DoNotOptimize(alpha.data());
  }
  Work(state, 2.0 * n * double(n) * q, 8.0 * n * double(n));
}
BENCHMARK(BM_ThinProduct)
    ->ArgsProduct({{1000, 2800, 7000}, {2, 20, 64}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// A pseudo-MDP with 3 actions: dense rows (the normalised CME) or CSR with 30 entries a row
// (an L1-projected CME). 20 policy-evaluation sweeps per iteration; floor = reading the
// policy's rows once per sweep (8n² dense; 12 bytes per stored entry in CSR).
FiniteMdp RandomPseudoMdp(int n, bool sparse) {
  Rng rng(5);
  FiniteMdp mdp;
  mdp.rewards = RandomMatrix(n, 3).cwiseAbs();
  for (int a = 0; a < 3; ++a) {
    if (!sparse) {
      RowMatrix p = RandomMatrix(n, n, 10 + a).cwiseAbs();
      p = p.array().colwise() / p.rowwise().sum().array();
      mdp.transitions.emplace_back(std::move(p));
      continue;
    }
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < n; ++i)
      for (int e = 0; e < 30; ++e) t.emplace_back(i, UniformInt(rng, 0, n - 1), 1.0 / 30);
    SparseRowMatrix p(n, n);
    p.setFromTriplets(t.begin(), t.end());
    mdp.transitions.emplace_back(std::move(p));
  }
  return mdp;
}

void BM_EvaluationSweeps(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const bool sparse = state.range(1) == 1;
  const FiniteMdp mdp = RandomPseudoMdp(n, sparse);
  FinitePolicy policy(n);
  for (int i = 0; i < n; ++i) policy[i] = i % 3;
  EvaluationOptions o;
  o.mode = EvaluationMode::kSweeps;
  o.sweeps = 20;
  Eigen::VectorXd v;
  for (auto _ : state) {
    v = Eigen::VectorXd::Zero(n);
    EvaluatePolicy(mdp, policy, o, &v);
    benchmark::DoNotOptimize(v.data());
  }
  double nnz = 0.0;
  for (const auto& p : mdp.transitions) nnz += p.NonZeros() / 3.0;
  Work(state, 0.0, 20.0 * (sparse ? 12.0 * nnz : 8.0 * nnz));
  state.SetLabel(sparse ? "csr" : "dense");
}
BENCHMARK(BM_EvaluationSweeps)
    ->ArgsProduct({{1000, 2000, 4000, 8000}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The planner's other steps on the same pseudo-MDP (CSR), at the loop's sizes: one greedy
// improvement (floor: every action's rows read once, 12 bytes per stored entry) and one policy
// evaluation to 1e-6 by BiCGSTAB (floor: the policy's rows read once per product).
double StoredBytes(const FiniteMdp& mdp) {
  double nnz = 0.0;
  for (const auto& p : mdp.transitions) nnz += p.NonZeros();
  return 12.0 * nnz;
}

void BM_Improvement(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const FiniteMdp mdp = RandomPseudoMdp(n, true);
  const Eigen::VectorXd v = RandomMatrix(n, 1, 3);
  for (auto _ : state) benchmark::DoNotOptimize(GreedyPolicy(mdp, v).data());
  Work(state, 0.0, StoredBytes(mdp));
}
BENCHMARK(BM_Improvement)->Arg(1000)->Arg(2000)->Arg(4000)->Arg(7000)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_KrylovEvaluation(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const FiniteMdp mdp = RandomPseudoMdp(n, true);
  FinitePolicy policy(n);
  for (int i = 0; i < n; ++i) policy[i] = i % 3;
  EvaluationOptions o;
  o.mode = EvaluationMode::kKrylov;
  o.tolerance = 1e-6;
  EvaluationSummary summary;
  for (auto _ : state) {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
    summary = EvaluatePolicy(mdp, policy, o, &v);
    benchmark::DoNotOptimize(v.data());
  }
  state.counters["products"] = summary.sweeps;
  Work(state, 0.0, summary.sweeps * StoredBytes(mdp) / 3.0);
}
BENCHMARK(BM_KrylovEvaluation)->Arg(1000)->Arg(2000)->Arg(4000)->Arg(7000)->Unit(benchmark::kMillisecond)->UseRealTime();

// The FLAM F step (Solve after Setup): F = T Aᵀ (A Aᵀ + ridge I)⁻¹ with d = N = m = n:
// eigen forms A Tᵀ (2n³) and two triangular solves (2n³). ceres solves each of the m rows as its
// own dense-QR problem (≈ m · 2(N + d)d² flops per Gauss–Newton step): only at n = 100 here
// (10.8 s at n = 250 in a trial run; n = 1000 would take hours).
void BM_FlamStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto type = static_cast<LeastSquaresType>(state.range(1));
  std::string error;
  auto ls = CreateRidgeLeastSquares(type, &error);
  if (!ls) {
    state.SkipWithError(error.c_str());
    return;
  }
  const Eigen::MatrixXd A = RandomMatrix(n, n, 3), T = RandomMatrix(n, n, 4);
  if (!ls->Setup(A, 1e-6, &error)) state.SkipWithError(error.c_str());
  Eigen::MatrixXd F;
  for (auto _ : state) {
    if (!ls->Solve(T, &F, &error)) state.SkipWithError(error.c_str());
    benchmark::DoNotOptimize(F.data());
  }
  const double dn = n;
  Work(state, type == LeastSquaresType::kEigen ? 4.0 * dn * dn * dn : dn * 2.0 * (2 * dn) * dn * dn, 0.0);
  state.SetLabel(ToString(type));
}
BENCHMARK(BM_FlamStep)
    ->Args({250, 0})->Args({1000, 0})->Args({2000, 0})->Args({4000, 0})
    ->Args({100, 1})
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
}  // namespace cmerl
