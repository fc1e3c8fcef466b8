#pragma once
// Exact dynamic programming on a finite (pseudo-)MDP, thesis §2.3, Alg 1–5.
//
// A finite MDP here is per action a matrix P_a whose row s holds the weights of the successor
// states, and a reward table R(s, a). For a true MDP the rows are distributions; for a
// pseudo-MDP (Yao et al. 2014) they are a model's weights α(s'_j, a) over its support, and the
// Bellman operator is a γ-contraction whenever every row has ‖α‖₁ ≤ 1 (Lemma 3). The same code
// serves both: the pseudo-MDP planner (pseudo_mdp.h) builds one of these from a model.
#include <string>
#include <vector>

#include "algorithms/planning/weight_matrix.h"

namespace cmerl {

struct FiniteMdp {
  std::vector<WeightMatrix> transitions;  // per action, num_states × num_states
  Eigen::MatrixXd rewards;                // num_states × num_actions
  double gamma = 0.99;

  int num_states() const { return static_cast<int>(rewards.rows()); }
  int num_actions() const { return static_cast<int>(rewards.cols()); }
  bool IsValid(std::string* error) const;
};

using FinitePolicy = std::vector<int>;

enum class EvaluationMode {
  kSweeps,     // exactly `sweeps` applications of T^π (the thesis: J_eval = 4000 from v = 0)
  kTolerance,  // apply T^π until ‖v_new − v‖∞ ≤ tolerance (or max_sweeps)
  kDirect,     // solve (I − γP^π) v = r^π by LU (dense, LAPACK) or sparse LU
  kKrylov,     // BiCGSTAB on (I − γP^π) v = r^π until ‖T^π v − v‖∞ ≤ tolerance (or max_sweeps)
  kAuto,       // kDirect when any transition matrix is dense, else kKrylov (sparse products)
};
std::string ToString(EvaluationMode mode);
bool FromString(const std::string& s, EvaluationMode* mode);

struct EvaluationOptions {
  EvaluationMode mode = EvaluationMode::kTolerance;
  int sweeps = 4000;          // kSweeps: the thesis's J_eval
  double tolerance = 1e-6;    // kTolerance, kKrylov: sup-norm Bellman residual at which to stop
  int max_sweeps = 100000;    // kTolerance, kKrylov: give up (and report the residual) beyond this
  bool IsValid(std::string* error) const;
};

struct EvaluationSummary {
  int sweeps = 0;          // applications of P^π (0 for a direct solve)
  double residual = 0.0;   // ‖T^π v − v‖∞ at the returned v
};

// A tolerance the values cannot meet: below ε·max|R|/(1 − γ) (ε the spacing of doubles at 1,
// max|R|/(1 − γ) the bound on ‖v‖∞), ‖T^π v − v‖∞ ≤ tolerance asks for an exact fixed point
// in floating point, and every evaluation would run to max_sweeps. False with one line naming
// planner.tolerance, the floor and the values' scale. Checked where the rewards meet the setting.
bool CheckToleranceIsReachable(const FiniteMdp& mdp, const EvaluationOptions& options,
                               std::string* error);

// Alg 1 (iterative) and Alg 2 (direct) policy evaluation. *v is the starting point of the
// iterative modes (warm start) and receives v^π.
EvaluationSummary EvaluatePolicy(const FiniteMdp& mdp, const FinitePolicy& policy,
                                 const EvaluationOptions& options, Eigen::VectorXd* v);

// ‖T^π v − v‖∞.
double BellmanResidual(const FiniteMdp& mdp, const FinitePolicy& policy, const Eigen::VectorXd& v);

// Alg 4: π(s) = argmax_a R(s, a) + γ P_a(s)ᵀ v, ties to the lowest action index.
FinitePolicy GreedyPolicy(const FiniteMdp& mdp, const Eigen::VectorXd& v);

// Alg 3: v ← max_a R + γ P_a v until the sup-norm change is ≤ tolerance.
struct ValueIterationResult {
  Eigen::VectorXd values;
  FinitePolicy policy;
  int iterations = 0;
  double residual = 0.0;
};
ValueIterationResult ValueIteration(const FiniteMdp& mdp, double tolerance, int max_iterations);

// Alg 5 with at most `max_improvements` greedy improvements (the thesis's J_imp), stopping early
// once the policy is stable (further improvements would repeat it exactly).
struct PolicyIterationOptions {
  int max_improvements = 10;
  EvaluationOptions evaluation;
  bool warm_start = true;  // start each evaluation from the previous v instead of 0
  bool IsValid(std::string* error) const;
};
struct PolicyIterationResult {
  Eigen::VectorXd values;
  FinitePolicy policy;
  int improvements = 0;       // evaluations performed
  bool stable = false;        // the last improvement left the policy unchanged
  int total_sweeps = 0;
  double max_residual = 0.0;  // the worst evaluation residual over the improvements
  // Table 7.1's two planning columns: evaluating T^π, and the greedy improvements.
  double evaluation_seconds = 0.0, improvement_seconds = 0.0;
};
PolicyIterationResult PolicyIteration(const FiniteMdp& mdp, const PolicyIterationOptions& options,
                                      const FinitePolicy& initial_policy);

// Finite-horizon optimal values: V_0 = 0, V_h = max_a R + γ P_a V_{h−1}; returns V_horizon.
Eigen::VectorXd FiniteHorizonValues(const FiniteMdp& mdp, int horizon);

}  // namespace cmerl
