#pragma once
// run.log beside a run's results: one line per iteration as it finishes (what `cmerl run`
// prints on stderr), so a long run can be followed with `tail -f` and read after it ends.
// A run that starts afresh replaces the file; a run resuming from its checkpoint appends, so
// the log of a killed and resumed run shows both attempts.
#include <cstdio>
#include <string>

#include "pipelines/run/config.h"
#include "pipelines/run/run_loop.h"

namespace cmerl {

// The per-iteration line: algorithm, MDP, seed, iteration, |D|, return, seconds.
std::string IterationLine(const RunConfig& config, const IterationRecord& record);

class RunLog {
 public:
  RunLog(std::string dir, const RunConfig& config);
  ~RunLog();
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;

  void Resumed(int iterations);  // call from Checkpointing::on_resume
  void Iteration(const IterationRecord& record);
  void Finished(bool ok, const std::string& error);

 private:
  void Open(const char* mode);
  void Write(const std::string& line);

  std::string path_;
  const RunConfig& config_;
  std::FILE* file_ = nullptr;
};

}  // namespace cmerl
