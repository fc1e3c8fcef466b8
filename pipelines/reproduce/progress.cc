#include "pipelines/reproduce/progress.h"

#include <unistd.h>

namespace cmerl {

std::string FormatDuration(double s) {
  char buf[32];
  if (s < 120) std::snprintf(buf, sizeof buf, "%.0fs", s);
  else if (s < 7200) std::snprintf(buf, sizeof buf, "%.1fmin", s / 60);
  else std::snprintf(buf, sizeof buf, "%.1fh", s / 3600);
  return buf;
}

bool ProgressDisplay::StdoutIsTerminal() { return isatty(fileno(stdout)) == 1; }

ProgressDisplay::ProgressDisplay(int total_runs, bool terminal, std::FILE* out)
    : total_runs_(total_runs), terminal_(terminal), out_(out),
      start_(std::chrono::steady_clock::now()) {}

std::string ProgressDisplay::Counts() const {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string s = "[" + std::to_string(runs_done_) + "/" + std::to_string(total_runs_) +
                  " runs] elapsed " + FormatDuration(elapsed);
  // The estimate assumes the remaining runs cost what the finished ones did on average.
  if (runs_done_ > 0 && runs_done_ < total_runs_)
    s += ", ETA " + FormatDuration(elapsed / runs_done_ * (total_runs_ - runs_done_));
  return s;
}

void ProgressDisplay::Redraw() {
  if (!terminal_) return;
  std::string line = Counts();
  for (const auto& [node, status] : active_)
    line += " | " + node + (status.empty() ? "" : " " + status);
  if (line.size() > 200) line = line.substr(0, 197) + "...";
  std::fprintf(out_, "\r\033[K%s", line.c_str());
  std::fflush(out_);
}

void ProgressDisplay::Started(const std::string& node) {
  std::lock_guard<std::mutex> lock(mu_);
  active_[node] = "";
  Redraw();
}

void ProgressDisplay::Update(const std::string& node, const std::string& status) {
  std::lock_guard<std::mutex> lock(mu_);
  active_[node] = status;
  if (terminal_) {
    Redraw();
  } else {  // a log: a line per update, so a long background run is never silent for hours
    std::fprintf(out_, "%s %s %s\n", Counts().c_str(), node.c_str(), status.c_str());
    std::fflush(out_);
  }
}

void ProgressDisplay::Finished(const std::string& node, bool is_run, bool ok,
                               const std::string& summary) {
  std::lock_guard<std::mutex> lock(mu_);
  active_.erase(node);
  if (is_run) ++runs_done_;
  if (terminal_) std::fprintf(out_, "\r\033[K");
  std::fprintf(out_, "%s %s%s%s\n", Counts().c_str(), node.c_str(), ok ? "" : " FAILED",
               summary.empty() ? "" : (": " + summary).c_str());
  Redraw();
  std::fflush(out_);
}

void ProgressDisplay::Done() {
  std::lock_guard<std::mutex> lock(mu_);
  if (terminal_) std::fprintf(out_, "\r\033[K");
  std::fflush(out_);
}

}  // namespace cmerl
