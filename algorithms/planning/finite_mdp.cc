#include "algorithms/planning/finite_mdp.h"

#include <lapacke.h>

#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "backends/base/stopwatch.h"

namespace cmerl {

bool FiniteMdp::IsValid(std::string* error) const {
  if (static_cast<int>(transitions.size()) != num_actions()) {
    *error = "finite MDP: one transition matrix per action required";
    return false;
  }
  for (const auto& p : transitions) {
    if (p.rows() != num_states() || p.cols() != num_states()) {
      *error = "finite MDP: transition matrices must be num_states × num_states";
      return false;
    }
  }
  if (!(gamma >= 0.0 && gamma < 1.0)) {
    *error = "finite MDP: gamma must be in [0, 1)";
    return false;
  }
  return true;
}

std::string ToString(EvaluationMode mode) {
  switch (mode) {
    case EvaluationMode::kSweeps: return "sweeps";
    case EvaluationMode::kTolerance: return "tolerance";
    case EvaluationMode::kDirect: return "direct";
    case EvaluationMode::kKrylov: return "krylov";
    case EvaluationMode::kAuto: return "auto";
  }
  return "?";
}

bool FromString(const std::string& s, EvaluationMode* mode) {
  for (auto m : {EvaluationMode::kSweeps, EvaluationMode::kTolerance, EvaluationMode::kDirect,
                 EvaluationMode::kKrylov, EvaluationMode::kAuto}) {
    if (s == ToString(m)) {
      *mode = m;
      return true;
    }
  }
  return false;
}

bool EvaluationOptions::IsValid(std::string* error) const {
  if (mode == EvaluationMode::kSweeps && sweeps < 1) {
    *error = "planner: sweeps must be >= 1";
    return false;
  }
  if ((mode == EvaluationMode::kTolerance || mode == EvaluationMode::kKrylov ||
       mode == EvaluationMode::kAuto) &&
      (!(tolerance > 0.0) || max_sweeps < 1)) {
    *error = "planner: tolerance must be > 0 and max_sweeps >= 1";
    return false;
  }
  return true;
}

bool CheckToleranceIsReachable(const FiniteMdp& mdp, const EvaluationOptions& options,
                               std::string* error) {
  if (options.mode == EvaluationMode::kSweeps || options.mode == EvaluationMode::kDirect)
    return true;
  const double scale = mdp.rewards.size() > 0
                           ? mdp.rewards.cwiseAbs().maxCoeff() / (1.0 - mdp.gamma)
                           : 0.0;
  const double floor = std::numeric_limits<double>::epsilon() * scale;
  if (options.tolerance >= floor) return true;
  char text[300];
  std::snprintf(text, sizeof text,
                "planner.tolerance=%.3g is below the rounding floor %.3g of values up to %.3g "
                "(max|R|/(1 - gamma)): no evaluation can meet it, each would run max_sweeps=%d "
                "sweeps; use at least %.1g",
                options.tolerance, floor, scale, options.max_sweeps, 10 * floor);
  *error = text;
  return false;
}

bool PolicyIterationOptions::IsValid(std::string* error) const {
  if (max_improvements < 1) {
    *error = "planner: improvements must be >= 1";
    return false;
  }
  return evaluation.IsValid(error);
}

namespace {

// Rows per task of the planner's parallel loops, and per call of WeightMatrix::RowDots.
constexpr int kRowBlock = 64;

// out[s] = P_π(s)(s)ᵀ x, by runs of rows that share their action. Each row is computed by one
// thread in one order, so the result depends neither on the threads nor on the blocks.
// `parallel` false runs it on the calling thread: a sweep of a sparse P^π is well under a
// millisecond, and an OpenMP team waits milliseconds for a time slice when the other core is
// busy (docs/performance.md: 7–11 ms a sweep under load, whatever the work).
void PolicyRowDots(const FiniteMdp& mdp, const FinitePolicy& policy, const Eigen::VectorXd& x,
                   bool parallel, Eigen::VectorXd* out) {
  const int n = mdp.num_states();
  out->resize(n);
  const int blocks = (n + kRowBlock - 1) / kRowBlock;
#pragma omp parallel for schedule(static) if (parallel)
  for (int b = 0; b < blocks; ++b) {
    const int end = std::min(n, (b + 1) * kRowBlock);
    for (int s = b * kRowBlock; s < end;) {
      int stop = s + 1;
      while (stop < end && policy[stop] == policy[s]) ++stop;
      mdp.transitions[policy[s]].RowDots(s, stop, x, out->data() + s);
      s = stop;
    }
  }
}

// out = T^π v.
void ApplyBellman(const FiniteMdp& mdp, const FinitePolicy& policy, const Eigen::VectorXd& v,
                  Eigen::VectorXd* out, bool parallel = true) {
  PolicyRowDots(mdp, policy, v, parallel, out);
  for (int s = 0; s < mdp.num_states(); ++s)
    (*out)[s] = mdp.rewards(s, policy[s]) + mdp.gamma * (*out)[s];
}

Eigen::VectorXd PolicyRewards(const FiniteMdp& mdp, const FinitePolicy& policy) {
  Eigen::VectorXd r(mdp.num_states());
  for (int s = 0; s < mdp.num_states(); ++s) r[s] = mdp.rewards(s, policy[s]);
  return r;
}

bool AllSparse(const FiniteMdp& mdp) {
  for (const auto& p : mdp.transitions)
    if (!p.is_sparse()) return false;
  return true;
}

// Non-zeros of P^π: the multiply-adds of one sweep.
double PolicyNonZeros(const FiniteMdp& mdp, const FinitePolicy& policy) {
  double nnz = 0.0;
  for (int s = 0; s < mdp.num_states(); ++s) nnz += mdp.transitions[policy[s]].RowNonZeros(s);
  return nnz;
}

// Sweeps with fewer multiply-adds than this (about a millisecond on one core) run serially.
constexpr double kParallelSweepNonZeros = 1 << 20;

// Below this density of P^π the direct solve uses sparse LU, above it dense LAPACK LU: on
// near-dense rows (a CME at large λ stored sparse) sparse LU fills in completely, dense work
// with a sparse solver's overheads.
constexpr double kSparseLuMaxDensity = 0.01;

// Alg 2: v^π = (I − γP^π)⁻¹ r^π, by factorisation rather than an explicit inverse.
Eigen::VectorXd SolveDirect(const FiniteMdp& mdp, const FinitePolicy& policy) {
  const int n = mdp.num_states();
  const Eigen::VectorXd r = PolicyRewards(mdp, policy);
  if (AllSparse(mdp) && PolicyNonZeros(mdp, policy) <= kSparseLuMaxDensity * n * double(n)) {
    std::vector<Eigen::Triplet<double>> t;
    for (int s = 0; s < n; ++s) {
      t.emplace_back(s, s, 1.0);
      for (SparseRowMatrix::InnerIterator it(mdp.transitions[policy[s]].sparse(), s); it; ++it)
        t.emplace_back(s, static_cast<int>(it.index()), -mdp.gamma * it.value());
    }
    Eigen::SparseMatrix<double> A(n, n);
    A.setFromTriplets(t.begin(), t.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(A);
    return lu.solve(r);
  }
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(n, n);
  for (int s = 0; s < n; ++s) {
    const auto& p = mdp.transitions[policy[s]];
    if (p.is_sparse()) {
      for (SparseRowMatrix::InnerIterator it(p.sparse(), s); it; ++it)
        A(s, it.index()) -= mdp.gamma * it.value();
    } else {
      A.row(s) -= mdp.gamma * p.dense().row(s);
    }
  }
  // LAPACK's blocked, multithreaded LU (OpenBLAS) is several times faster than Eigen's here.
  Eigen::VectorXd x = r;
  std::vector<lapack_int> pivots(n);
  LAPACKE_dgesv(LAPACK_COL_MAJOR, n, 1, A.data(), n, pivots.data(), x.data(), n);
  return x;
}

// out = (I − γP^π) x, the operator of the Krylov solve; rows as in ApplyBellman.
void ApplyEvaluationOperator(const FiniteMdp& mdp, const FinitePolicy& policy,
                             const Eigen::VectorXd& x, Eigen::VectorXd* out, bool parallel) {
  PolicyRowDots(mdp, policy, x, parallel, out);
  for (int s = 0; s < mdp.num_states(); ++s) (*out)[s] = x[s] - mdp.gamma * (*out)[s];
}

// BiCGSTAB (van der Vorst 1992) on (I − γP^π) v = r^π from *v. The residual b − Av of this
// system is exactly T^π v − v, so the stop is the sweeps' own: ‖T^π v − v‖∞ ≤ tolerance,
// confirmed on the true residual (the recursive one drifts) and restarted from there if not.
// Each sweep of γ < 1 contracts the error only by γ (≈ 700 sweeps per decade at γ = 0.99);
// Krylov steps use the spectrum of P^π, in a disc of radius γ about 1. Two products per step.
// Returns false on breakdown (a vanishing or non-finite ρ, α or ω), leaving *v at its last
// iterate for the sweeps to go on from.
bool SolveKrylov(const FiniteMdp& mdp, const FinitePolicy& policy, double tolerance,
                 int max_products, bool parallel, Eigen::VectorXd* v,
                 EvaluationSummary* summary) {
  const Eigen::VectorXd b = PolicyRewards(mdp, policy);
  Eigen::VectorXd r(v->size()), p, q, s, t;
  const auto true_residual = [&] {
    ApplyEvaluationOperator(mdp, policy, *v, &t, parallel);
    ++summary->sweeps;
    r = b - t;
    return summary->residual = r.lpNorm<Eigen::Infinity>();
  };
  if (true_residual() <= tolerance) return true;
  while (summary->sweeps < max_products) {
    const Eigen::VectorXd r0 = r;
    double rho = 1.0, alpha = 1.0, omega = 1.0;
    p = Eigen::VectorXd::Zero(v->size());
    q = Eigen::VectorXd::Zero(v->size());
    bool converged = false;
    while (!converged && summary->sweeps + 3 <= max_products) {
      const double rho_next = r0.dot(r);
      if (rho_next == 0.0 || omega == 0.0) return false;
      p = r + (rho_next / rho) * (alpha / omega) * (p - omega * q);
      rho = rho_next;
      ApplyEvaluationOperator(mdp, policy, p, &q, parallel);
      ++summary->sweeps;
      alpha = rho / r0.dot(q);
      if (!std::isfinite(alpha)) return false;
      s = r - alpha * q;
      if (s.lpNorm<Eigen::Infinity>() <= tolerance) {
        *v += alpha * p;
        converged = true;
        break;
      }
      ApplyEvaluationOperator(mdp, policy, s, &t, parallel);
      ++summary->sweeps;
      omega = t.dot(s) / t.squaredNorm();
      if (!std::isfinite(omega)) return false;
      *v += alpha * p + omega * s;
      r = s - omega * t;
      converged = r.lpNorm<Eigen::Infinity>() <= tolerance;
    }
    if (true_residual() <= tolerance) return true;
    if (!converged) return true;  // out of products: report the residual, as the sweeps do
  }
  return true;
}

// The one-action MDP of P^π and r^π gathered into one CSR matrix. Each product then streams one
// array, where P^π's rows taken from |A| matrices (81 on the quadrocopter) each start a new
// stream; the rows and their sums are the same, so the values are too.
FiniteMdp GatherPolicy(const FiniteMdp& mdp, const FinitePolicy& policy) {
  const int n = mdp.num_states();
  FiniteMdp out;
  out.gamma = mdp.gamma;
  out.rewards = PolicyRewards(mdp, policy);
  SparseRowMatrix p(n, mdp.transitions[0].cols());
  p.resizeNonZeros(static_cast<Eigen::Index>(PolicyNonZeros(mdp, policy)));
  int* outer = p.outerIndexPtr();
  outer[0] = 0;
  for (int s = 0; s < n; ++s) outer[s + 1] = outer[s] + mdp.transitions[policy[s]].RowNonZeros(s);
#pragma omp parallel for schedule(static)
  for (int s = 0; s < n; ++s) {
    const SparseRowMatrix& from = mdp.transitions[policy[s]].sparse();
    const int begin = from.outerIndexPtr()[s], count = outer[s + 1] - outer[s];
    std::copy_n(from.innerIndexPtr() + begin, count, p.innerIndexPtr() + outer[s]);
    std::copy_n(from.valuePtr() + begin, count, p.valuePtr() + outer[s]);
  }
  out.transitions.emplace_back(std::move(p));
  return out;
}

}  // namespace

double BellmanResidual(const FiniteMdp& mdp, const FinitePolicy& policy,
                       const Eigen::VectorXd& v) {
  Eigen::VectorXd tv;
  ApplyBellman(mdp, policy, v, &tv);
  return (tv - v).lpNorm<Eigen::Infinity>();
}

EvaluationSummary EvaluatePolicy(const FiniteMdp& mdp, const FinitePolicy& policy,
                                 const EvaluationOptions& options, Eigen::VectorXd* v) {
  EvaluationSummary summary;
  if (v->size() != mdp.num_states()) *v = Eigen::VectorXd::Zero(mdp.num_states());
  EvaluationMode mode = options.mode;
  if (mode == EvaluationMode::kAuto)
    mode = AllSparse(mdp) ? EvaluationMode::kKrylov : EvaluationMode::kDirect;
  if (mode == EvaluationMode::kDirect) {
    *v = SolveDirect(mdp, policy);
    summary.residual = BellmanResidual(mdp, policy, *v);
    return summary;
  }
  if (mdp.num_actions() > 1 && AllSparse(mdp)) {
    EvaluationOptions resolved = options;
    resolved.mode = mode;
    return EvaluatePolicy(GatherPolicy(mdp, policy), FinitePolicy(policy.size(), 0), resolved, v);
  }
  const bool parallel = PolicyNonZeros(mdp, policy) >= kParallelSweepNonZeros;
  if (mode == EvaluationMode::kKrylov &&
      SolveKrylov(mdp, policy, options.tolerance, options.max_sweeps, parallel, v, &summary))
    return summary;
  // Sweeps, or after a Krylov breakdown, sweeps from where it stopped.
  Eigen::VectorXd next;
  const int limit = mode == EvaluationMode::kSweeps ? options.sweeps : options.max_sweeps;
  for (int i = summary.sweeps; i < limit; ++i) {
    ApplyBellman(mdp, policy, *v, &next, parallel);
    summary.residual = (next - *v).lpNorm<Eigen::Infinity>();
    v->swap(next);
    ++summary.sweeps;
    if (mode != EvaluationMode::kSweeps && summary.residual <= options.tolerance) break;
  }
  return summary;
}

namespace {

// Q(s, a) = R(s, a) + γ P_a(s)ᵀ v for every state and action, action by action (each matrix
// streamed once, its rows summed four at a time).
Eigen::MatrixXd ActionValueMatrix(const FiniteMdp& mdp, const Eigen::VectorXd& v) {
  const int n = mdp.num_states(), actions = mdp.num_actions();
  Eigen::MatrixXd q(n, actions);
  const int blocks = (n + kRowBlock - 1) / kRowBlock;
#pragma omp parallel for schedule(static)
  for (int t = 0; t < actions * blocks; ++t) {
    const int a = t / blocks, begin = (t % blocks) * kRowBlock;
    const int end = std::min(n, begin + kRowBlock);
    mdp.transitions[a].RowDots(begin, end, v, &q(begin, a));
    for (int s = begin; s < end; ++s) q(s, a) = mdp.rewards(s, a) + mdp.gamma * q(s, a);
  }
  return q;
}

// The Bellman backup at state s, max_a Q(s, a), and the first action attaining it.
struct Backup {
  double value = -INFINITY;
  int action = 0;
};
Backup BellmanBackup(const Eigen::MatrixXd& q, int s) {
  Backup b;
  for (int a = 0; a < q.cols(); ++a)
    if (q(s, a) > b.value) b = {q(s, a), a};
  return b;
}

}  // namespace

FinitePolicy GreedyPolicy(const FiniteMdp& mdp, const Eigen::VectorXd& v) {
  const Eigen::MatrixXd q = ActionValueMatrix(mdp, v);
  FinitePolicy policy(mdp.num_states());
  for (int s = 0; s < mdp.num_states(); ++s) policy[s] = BellmanBackup(q, s).action;
  return policy;
}

ValueIterationResult ValueIteration(const FiniteMdp& mdp, double tolerance, int max_iterations) {
  ValueIterationResult out;
  const int n = mdp.num_states();
  out.values = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd next(n);
  for (int it = 0; it < max_iterations; ++it) {
    const Eigen::MatrixXd q = ActionValueMatrix(mdp, out.values);
    for (int s = 0; s < n; ++s) next[s] = BellmanBackup(q, s).value;
    out.residual = (next - out.values).lpNorm<Eigen::Infinity>();
    out.values.swap(next);
    ++out.iterations;
    if (out.residual <= tolerance) break;
  }
  out.policy = GreedyPolicy(mdp, out.values);
  return out;
}

PolicyIterationResult PolicyIteration(const FiniteMdp& mdp, const PolicyIterationOptions& options,
                                      const FinitePolicy& initial_policy) {
  PolicyIterationResult out;
  out.policy = initial_policy;
  out.values = Eigen::VectorXd::Zero(mdp.num_states());
  for (int i = 0; i < options.max_improvements; ++i) {
    if (!options.warm_start) out.values.setZero();
    Stopwatch clock;
    const EvaluationSummary e = EvaluatePolicy(mdp, out.policy, options.evaluation, &out.values);
    out.evaluation_seconds += clock.Seconds();
    out.total_sweeps += e.sweeps;
    out.max_residual = std::max(out.max_residual, e.residual);
    ++out.improvements;
    clock = Stopwatch();
    FinitePolicy improved = GreedyPolicy(mdp, out.values);
    out.improvement_seconds += clock.Seconds();
    out.stable = improved == out.policy;
    out.policy = std::move(improved);
    if (out.stable) break;
  }
  return out;
}

Eigen::VectorXd FiniteHorizonValues(const FiniteMdp& mdp, int horizon) {
  const int n = mdp.num_states();
  Eigen::VectorXd v = Eigen::VectorXd::Zero(n), next(n);
  for (int h = 0; h < horizon; ++h) {
    const Eigen::MatrixXd q = ActionValueMatrix(mdp, v);
    for (int s = 0; s < n; ++s) next[s] = BellmanBackup(q, s).value;
    v.swap(next);
  }
  return v;
}

}  // namespace cmerl
