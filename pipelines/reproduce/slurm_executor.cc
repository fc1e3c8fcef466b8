#include "pipelines/reproduce/slurm_executor.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <thread>

#include "data/atomic_file.h"

namespace cmerl {

namespace fs = std::filesystem;

namespace {

std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs `command` through the shell; its stdout, and false with stderr's first line on failure.
bool Shell(const std::string& command, std::string* out, std::string* error) {
  const std::string err_path = TemporaryPathFor((fs::temp_directory_path() / "cmerl_slurm").string());
  FILE* pipe = popen((command + " 2>" + Quote(err_path)).c_str(), "r");
  if (!pipe) {
    *error = "cannot run " + command;
    return false;
  }
  out->clear();
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) *out += buffer;
  const int status = pclose(pipe);
  std::string err = ReadFileText(err_path);
  std::error_code ec;
  fs::remove(err_path, ec);
  if (status != 0) {
    err = err.substr(0, err.find('\n'));
    *error = command.substr(0, command.find(' ')) + " failed" + (err.empty() ? "" : ": " + err);
    return false;
  }
  return true;
}

int MaxArraySize() {
  std::string out, error;
  if (!Shell("scontrol show config", &out, &error)) return 1001;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("MaxArraySize", 0) == 0) {
      const auto eq = line.find('=');
      if (eq != std::string::npos) return std::max(1, std::atoi(line.c_str() + eq + 1));
    }
  return 1001;
}

}  // namespace

int TimeLimitMinutes(double estimated_seconds) {
  return static_cast<int>(std::ceil(2.0 * estimated_seconds / 60.0)) + 10;
}

bool SubmitRunArray(const std::vector<SlurmTask>& tasks, const std::vector<std::string>& command,
                    const std::string& slurm_dir, const SlurmOptions& options,
                    std::vector<std::string>* job_ids, std::string* error) {
  job_ids->clear();
  if (tasks.empty()) return true;
  std::string unused;
  if (!Shell("command -v sbatch", &unused, error)) {
    *error = "--executor slurm: sbatch is not on PATH (Slurm's client commands are needed)";
    return false;
  }
  const int chunk = MaxArraySize();
  for (std::size_t first = 0; first < tasks.size(); first += chunk) {
    const std::size_t last = std::min(tasks.size(), first + chunk);
    const std::string tag = "array_" + std::to_string(first / chunk);
    // The task list: line i + 1 is array task i's run name.
    std::string list;
    for (std::size_t i = first; i < last; ++i) list += tasks[i].name + "\n";
    const std::string list_path = (fs::path(slurm_dir) / (tag + ".tasks")).string();
    std::string script = "#!/bin/bash\n# cmerl reproduce: one run node per array task.\n";
    script += "export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}\n";
    script += "RUN=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " + Quote(list_path) + ")\n";
    script += "exec";
    for (const auto& arg : command) script += " " + Quote(arg);
    script += " --run \"$RUN\"\n";
    const std::string script_path = (fs::path(slurm_dir) / (tag + ".sh")).string();
    if (!WriteFileAtomically(list_path, list, error) ||
        !WriteFileAtomically(script_path, script, error))
      return false;

    // Held at submission, so every task's own limit is set before any starts.
    double longest = 0.0;
    bool unknown = false;
    for (std::size_t i = first; i < last; ++i) {
      unknown |= tasks[i].estimated_seconds < 0;
      longest = std::max(longest, tasks[i].estimated_seconds);
    }
    std::string sbatch = "sbatch --parsable --hold --job-name=cmerl --array=0-" +
                         std::to_string(last - first - 1) +
                         " --cpus-per-task=" + std::to_string(options.cpus_per_run) +
                         " --output=" + Quote((fs::path(slurm_dir) / (tag + "_%a.log")).string());
    if (!unknown) sbatch += " --time=" + std::to_string(TimeLimitMinutes(longest));
    if (!options.partition.empty()) sbatch += " --partition=" + Quote(options.partition);
    if (!options.account.empty()) sbatch += " --account=" + Quote(options.account);
    std::string out;
    if (!Shell(sbatch + " " + Quote(script_path), &out, error)) return false;
    const std::string job = out.substr(0, out.find_first_of(";\n"));
    if (job.empty() || job.find_first_not_of("0123456789") != std::string::npos) {
      *error = "sbatch printed no job id: " + out;
      return false;
    }
    job_ids->push_back(job);
    for (std::size_t i = first; i < last; ++i) {
      if (tasks[i].estimated_seconds < 0) continue;
      if (!Shell("scontrol update JobId=" + job + "_" + std::to_string(i - first) +
                     " TimeLimit=" + std::to_string(TimeLimitMinutes(tasks[i].estimated_seconds)),
                 &out, error))
        return false;
    }
    if (!Shell("scontrol release " + job, &out, error)) return false;
    std::printf("slurm: job %s, %zu task(s): script %s, logs %s/%s_<task>.log\n", job.c_str(),
                last - first, script_path.c_str(), slurm_dir.c_str(), tag.c_str());
  }
  std::fflush(stdout);
  return true;
}

bool WaitForJobs(const std::vector<std::string>& job_ids, int poll_seconds, std::string* error) {
  std::string last;
  while (true) {
    int pending = 0, running = 0, other = 0;
    for (const auto& job : job_ids) {
      std::string out;
      // -r lists every array task on its own line; %T is its state. Asked one job at a time: a
      // job that has left the controller's memory is an invalid id, which means done, and
      // must not hide the others.
      if (!Shell("squeue -h -r -j " + job + " -o %T", &out, error)) {
        if (error->find("Invalid job id") != std::string::npos) continue;
        return false;
      }
      std::istringstream lines(out);
      for (std::string state; std::getline(lines, state);) {
        if (state == "PENDING") ++pending;
        else if (state == "RUNNING" || state == "COMPLETING" || state == "CONFIGURING") ++running;
        else if (!state.empty()) ++other;
      }
    }
    error->clear();
    if (pending + running + other == 0) return true;
    const std::string now = "slurm: " + std::to_string(running) + " running, " +
                            std::to_string(pending) + " pending" +
                            (other ? ", " + std::to_string(other) + " other" : "");
    if (now != last) {
      std::printf("%s\n", now.c_str());
      std::fflush(stdout);
      last = now;
    }
    std::this_thread::sleep_for(std::chrono::seconds(poll_seconds));
  }
}

}  // namespace cmerl
