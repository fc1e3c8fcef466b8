#pragma once
// A run whose files live in one directory (pipelines/run/run_output.h): checkpointed after every
// iteration, so that calling it again resumes a killed run; logged to run.log; its files written
// once it ends. What `cmerl run --out`, each run node of `cmerl reproduce` and the Python
// module's run(out=…) all do.
#include <functional>
#include <string>

#include "pipelines/run/config.h"
#include "pipelines/run/run_loop.h"

namespace cmerl {

struct RunDirectoryCallbacks {
  ProgressFn on_iteration;                      // after each iteration (may be empty)
  std::function<void(int iterations)> on_resume;  // when resuming after `iterations`
};

bool RunIntoDirectory(const RunConfig& config, const std::string& dir,
                      const RunDirectoryCallbacks& callbacks, RunResult* result,
                      std::string* error);

}  // namespace cmerl
