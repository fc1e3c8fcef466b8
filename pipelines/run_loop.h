#pragma once
// One run of explorative pseudo-PI (thesis Alg 8, SPEC §1): per iteration k = 1..K
//   collect one greedy and one ε-greedy trajectory of H decisions with π_k → D_k,
//   fit the model on D_k, solve its pseudo-MDP by policy iteration → π_{k+1},
//   evaluate π_{k+1} by its mean discounted return over the evaluation episodes.
// π_1 is greedy in the reward (q₀ = r). The run is a pure function of its config and seed:
// one engine, seeded once, draws everything in a fixed order.
#include <functional>
#include <string>
#include <vector>

#include "algorithms/pseudo_mdp.h"
#include "algorithms/transition_model.h"
#include "pipelines/config.h"

namespace cmerl {

struct IterationRecord {
  int iteration = 0;
  int samples = 0;              // |D_k|
  double mean_return = 0.0;     // of π_{k+1}
  double return_std = 0.0;      // across evaluation episodes
  int support_size = 0;
  int basis_size = 0;           // |B| for models with a basis (0 otherwise)
  FitSummary fit;
  PlanSummary plan;
  // Machine-dependent seconds (written to timings.csv, never to results.csv).
  double collect_seconds = 0.0, model_seconds = 0.0, planning_seconds = 0.0,
         evaluate_seconds = 0.0, iteration_seconds = 0.0;
};

struct RunResult {
  std::vector<IterationRecord> iterations;
  Dataset data;
  std::string backend;  // the model's linear-algebra backend, as it resolved it
};

// Called after every iteration (progress lines on long runs).
using ProgressFn = std::function<void(const IterationRecord&)>;

// Builds the MDP and model from `config` and runs it. Returns false with a one-line message.
bool RunExplorativePseudoPi(const RunConfig& config, const ProgressFn& progress, RunResult* result,
                            std::string* error);

// Checks everything a run needs (names, parameters, data files) without running it.
bool ValidateRunConfig(const RunConfig& config, std::string* error);

}  // namespace cmerl
