#pragma once
// A run's state after its last finished iteration, so that a run killed mid-way (preemption, a
// time limit, kill -9) resumes there and ends with the bytes of a run never stopped.
// It holds what the loop cannot recompute cheaply: the records, the transitions D_k, and the
// engine before each update and after the last evaluation. The learner is brought back by
// replaying its updates on the recorded prefixes of D_k (Learner::Resume), which skips every
// rollout and evaluation and, for pseudo-MDP learners, every plan but the last.
//
// The file is binary (doubles bit for bit), written atomically after every iteration, and
// tied by its key to one config and one build: a checkpoint with another key is ignored.
#include <string>
#include <vector>

#include "pipelines/run/run_loop.h"

namespace cmerl {

struct RunCheckpoint {
  std::string key;
  std::vector<IterationRecord> iterations;
  std::vector<Rng> engines_before_update;  // one per iteration
  Rng engine_after;                        // after the last iteration's evaluation
  Dataset data;                            // D_k
};

bool SaveRunCheckpoint(const std::string& path, const RunCheckpoint& checkpoint,
                       std::string* error);

enum class CheckpointLoad { kAbsent, kOtherKey, kLoaded, kUnreadable };
// kUnreadable sets `error` (naming the file); the others leave it alone.
CheckpointLoad LoadRunCheckpoint(const std::string& path, const std::string& key,
                                 RunCheckpoint* checkpoint, std::string* error);

}  // namespace cmerl
