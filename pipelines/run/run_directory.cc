#include "pipelines/run/run_directory.h"

#include <filesystem>

#include "pipelines/run/run_log.h"
#include "pipelines/run/run_output.h"

namespace cmerl {

bool RunIntoDirectory(const RunConfig& config, const std::string& dir,
                      const RunDirectoryCallbacks& callbacks, RunResult* result,
                      std::string* error) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    *error = "cannot create " + dir + ": " + ec.message();
    return false;
  }
  RunLog log(dir, config);
  const Checkpointing checkpointing{CheckpointPath(dir), CheckpointKey(config), [&](int k) {
                                      log.Resumed(k);
                                      if (callbacks.on_resume) callbacks.on_resume(k);
                                    }};
  const auto on_iteration = [&](const IterationRecord& record) {
    log.Iteration(record);
    if (callbacks.on_iteration) callbacks.on_iteration(record);
  };
  const bool ok = RunExplorativePseudoPi(config, on_iteration, result, error, &checkpointing) &&
                  WriteRunOutputs(dir, config, *result, error);
  log.Finished(ok, ok ? "" : *error);
  return ok;
}

}  // namespace cmerl
