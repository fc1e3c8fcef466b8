#include "pipelines/run/run_log.h"

#include <filesystem>

#include "pipelines/run/run_output.h"

namespace cmerl {

std::string IterationLine(const RunConfig& c, const IterationRecord& r) {
  char line[512];
  std::snprintf(line, sizeof line,
                "%s %s seed %llu  iter %2d/%d  n=%5d  return %7.3f  model %.2fs  plan %.2fs "
                "(%d impr., %d sweeps)  bw %.3g",
                c.algorithm.c_str(), c.mdp.c_str(), static_cast<unsigned long long>(c.seed),
                r.iteration, c.loop.iterations, r.samples, r.mean_return, r.model_seconds,
                r.planning_seconds, r.plan.improvements, r.plan.total_sweeps, r.fit.bandwidth);
  return line;
}

RunLog::RunLog(std::string dir, const RunConfig& config)
    : path_((std::filesystem::path(dir) / "run.log").string()), config_(config) {}

RunLog::~RunLog() {
  if (file_) std::fclose(file_);
}

void RunLog::Open(const char* mode) {
  file_ = std::fopen(path_.c_str(), mode);
  Write("cmerl " + CodeVersion() + ": " + config_.experiment + " " + config_.algorithm + " " +
        config_.mdp + " seed " + std::to_string(config_.seed) + ", config " + config_.hash);
}

void RunLog::Write(const std::string& line) {
  if (!file_) return;  // a log that cannot be written must not fail the run
  std::fprintf(file_, "%s\n", line.c_str());
  std::fflush(file_);
}

void RunLog::Resumed(int iterations) {
  if (!file_) Open("a");
  Write("resuming after iteration " + std::to_string(iterations) + " of " +
        std::to_string(config_.loop.iterations) + " from its checkpoint");
}

void RunLog::Iteration(const IterationRecord& record) {
  if (!file_) Open("w");
  Write(IterationLine(config_, record));
}

void RunLog::Finished(bool ok, const std::string& error) {
  // A run that fails before its first iteration (a bad data file) leaves no file behind: the
  // one-line error is the caller's to print.
  if (!file_ && !ok) return;
  if (!file_) Open("w");
  Write(ok ? "finished" : "failed: " + error);
}

}  // namespace cmerl
