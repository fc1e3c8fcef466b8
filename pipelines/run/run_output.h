#pragma once
// The files of one run, in its output directory:
//   results.csv   a row per policy iteration: returns, sizes, the fit's and the planner's summary.
//                 A pure function of (config, seed, build): the same bytes on every repeat.
//   timings.csv   the same rows' seconds per stage (machine-dependent, so kept apart).
//   dataset.csv   the transitions collected (Dataset CSV).
//   manifest.json the effective config, its hash, the code version, backend and machine;
//                 written last, so its presence marks a complete run.
//   checkpoint.bin while the run is under way (pipelines/run/run_checkpoint.h); removed once the
//                 files above are written.
// Each file is written to a temporary name and renamed, so a killed run leaves no partial file.
#include <string>

#include "pipelines/run/config.h"
#include "pipelines/run/run_loop.h"

namespace cmerl {

bool WriteRunOutputs(const std::string& dir, const RunConfig& config, const RunResult& result,
                     std::string* error);

// results.csv's text: the deterministic columns, a row per iteration.
std::string ResultsCsv(const RunConfig& config, const RunResult& result);
// timings.csv's text: the same rows' seconds per stage.
std::string TimingsCsv(const RunConfig& config, const RunResult& result);

// The manifest's "parameters" block as JSON text: every section's parameters as a run uses
// them, declared defaults filled in (what the store's seed identity covers beyond the config).
std::string ParametersJson(const EffectiveParameters& parameters);

// The manifest's description of this build and machine.
std::string CodeVersion();
// The hash of the sources that make results (CMakeLists.txt): the code part of cache keys.
std::string SourceKey();

// What ties a run's checkpoint to its config and this build, and where it lives in its directory.
std::string CheckpointKey(const RunConfig& config);
std::string CheckpointPath(const std::string& dir);

}  // namespace cmerl
