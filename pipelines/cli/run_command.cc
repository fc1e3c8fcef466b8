// cmerl run: one (MDP, algorithm, seed) for K policy iterations into a directory.
#include <cstdio>
#include <memory>

#include "data/atomic_file.h"
#include "pipelines/cli/command.h"
#include "pipelines/run/config.h"
#include "pipelines/run/run_checkpoint.h"
#include "pipelines/run/run_directory.h"
#include "pipelines/run/run_log.h"
#include "pipelines/run/run_output.h"

namespace cmerl::cli {

namespace {

int Run(const std::string& config_path, const std::vector<std::string>& sets,
        const std::string& out, bool quiet) {
  RunConfig config;
  std::string error;
  if (!LoadRunConfig(config_path, sets, &config, &error)) return Fail(error);
  if (!ValidateRunConfig(config, &error)) return Fail(config_path + ": " + error);
  if (!EnsureWritableDirectory(out, &error)) return Fail("--out: " + error);
  // A run killed mid-way (kill -9, a time limit) resumes from its last finished iteration
  // when called again with the same config and --out.
  RunDirectoryCallbacks callbacks;
  if (!quiet) {
    callbacks.on_iteration = [&](const IterationRecord& r) {
      std::fprintf(stderr, "%s\n", IterationLine(config, r).c_str());
    };
    callbacks.on_resume = [&](int k) {
      std::fprintf(stderr, "resuming after iteration %d of %d from %s\n", k,
                   config.loop.iterations, CheckpointPath(out).c_str());
    };
  }
  RunResult result;
  if (!RunIntoDirectory(config, out, callbacks, &result, &error)) return Fail(error);
  return 0;
}

}  // namespace

void AddRunCommand(CLI::App& app, Commands* commands) {
  struct RunOptions {
    std::string config, out;
    std::vector<std::string> sets;
    bool quiet = false;
  };
  auto o = std::make_shared<RunOptions>();
  auto* run = app.add_subcommand(
      "run", "run one (MDP, algorithm, seed) for K policy iterations; writes DIR/results.csv, "
             "timings.csv, dataset.csv and manifest.json");
  run->add_option("--config", o->config, "YAML run config")->required();
  run->add_option("--set", o->sets, "override a config key, e.g. --set model.bandwidth=0.3");
  run->add_option("--out", o->out,
                  "output directory; a run killed there resumes after its last finished "
                  "iteration when called again with the same config")
      ->required();
  run->add_flag("--quiet", o->quiet, "no per-iteration progress on stderr");
  commands->push_back({run, [o] { return Run(o->config, o->sets, o->out, o->quiet); }});
}

}  // namespace cmerl::cli
