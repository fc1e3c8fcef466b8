#pragma once
// One run of the explorative loop (thesis Alg 8, §3.1.1): per iteration k = 1..K
//   collect one greedy and one ε-greedy trajectory of H decisions with π_k → D_k,
//   update the learner on D_k (fit and plan) → π_{k+1},
//   evaluate π_{k+1} by its mean discounted return over the evaluation episodes.
// π_1 is greedy in the reward (q₀ = r). The loop knows the learner only through its interface
// (algorithms/learners/learner.h). The run is a pure function of its config and seed: one
// engine, seeded once, draws everything in a fixed order.
#include <functional>
#include <string>
#include <vector>

#include "algorithms/learners/learner.h"
#include "algorithms/learners/registry.h"
#include "pipelines/run/config.h"

namespace cmerl {

// The learner's record of its update, and the loop's own numbers around it. Seconds are
// machine-dependent: timings.csv, never results.csv.
struct IterationRecord : LearnerRecord {
  int iteration = 0;
  int samples = 0;           // |D_k|
  double mean_return = 0.0;  // of π_{k+1}
  double return_std = 0.0;   // across evaluation episodes
  double collect_seconds = 0.0, evaluate_seconds = 0.0, iteration_seconds = 0.0;
};

struct RunResult {
  std::vector<IterationRecord> iterations;
  Dataset data;
  std::string backend;  // the learner's linear-algebra backend, as it resolved it
  EffectiveParameters parameters;  // every section's parameters, defaults filled in
  int resumed_after = 0;           // iterations restored from a checkpoint (0: ran from the start)
  double resume_seconds = 0.0;     // spent bringing the learner back (Learner::Resume)
};

// Where a run keeps its checkpoint after each iteration (pipelines/run/run_checkpoint.h), so a
// killed run resumes from its last finished iteration. `key` ties it to one config and build
// (CheckpointKey); a checkpoint with another key is replaced.
struct Checkpointing {
  std::string path;
  std::string key;
  std::function<void(int iterations)> on_resume;  // before the learner replays its updates
};

// Called after every iteration (progress lines on long runs).
using ProgressFn = std::function<void(const IterationRecord&)>;

// Builds the MDP and learner from `config` and runs it, resuming from `checkpointing`'s file
// when it holds this run. Returns false with a one-line message.
bool RunExplorativePseudoPi(const RunConfig& config, const ProgressFn& progress, RunResult* result,
                            std::string* error, const Checkpointing* checkpointing = nullptr);

// The loop itself, on a given MDP and learner, from `initial` data, with the engine seeded
// from `seed` (what RunExplorativePseudoPi calls; tests drive learners of their own with it).
bool RunLearnerLoop(const Mdp& mdp, Learner& learner, const LoopOptions& loop, Dataset initial,
                    std::uint64_t seed, const ProgressFn& progress, RunResult* result,
                    std::string* error, const Checkpointing* checkpointing = nullptr);

// The learner's sections of a run config (kernel, model, backend, γ, planner).
LearnerSettings LearnerSettingsOf(const RunConfig& config);

// Checks everything a run needs (names, parameters, data files) without running it.
// `parameters` (optional) receives the parameters the run would use, defaults filled in.
bool ValidateRunConfig(const RunConfig& config, std::string* error,
                       EffectiveParameters* parameters = nullptr);

}  // namespace cmerl
