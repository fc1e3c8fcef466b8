#pragma once
// Progress of a long `cmerl reproduce`: on a terminal one status line, redrawn in place (runs
// done/total, elapsed, estimate, what each worker is on); otherwise plain log lines, one per
// update (a run's iterations) and one per finished node. Thread-safe: workers report from their
// own threads.
#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>

namespace cmerl {

class ProgressDisplay {
 public:
  // total_runs: the run nodes to build (cached ones excluded). `terminal`: redraw in place.
  ProgressDisplay(int total_runs, bool terminal, std::FILE* out = stdout);
  void Started(const std::string& node);
  // What a running node is doing now ("iteration 4/20"): the status line on a terminal, a log
  // line otherwise.
  void Update(const std::string& node, const std::string& status);
  void Finished(const std::string& node, bool is_run, bool ok, const std::string& summary);
  // Ends the status line (call once, after the last node).
  void Done();

  static bool StdoutIsTerminal();

 private:
  std::string Counts() const;
  void Redraw();

  const int total_runs_;
  const bool terminal_;
  std::FILE* out_;
  const std::chrono::steady_clock::time_point start_;
  int runs_done_ = 0;
  std::map<std::string, std::string> active_;  // node → status
  std::mutex mu_;
};

std::string FormatDuration(double seconds);

}  // namespace cmerl
