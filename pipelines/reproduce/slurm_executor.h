#pragma once
// `cmerl reproduce --executor slurm`: the pending run nodes as a Slurm job array.
// Each task runs one node through the local executor's code path (`cmerl reproduce …
// --run NAME`, the node's name as --list-runs prints it: not its place in the list, which moves
// when finished runs grow the paper profile's plan), so a task writes exactly what the local
// executor writes, checkpoints included: a task killed and resubmitted resumes its run.
//
// The one assumption: --results and --reports lie on a filesystem that every node shares (the
// tasks write there; the caller reads the stamps and draws the figures there).
//
// Time limits come from the cost model (pipelines/reproduce/cost_model.h): the array is submitted held,
// each task's limit is set to twice its estimate plus 10 minutes (runs never measured keep the
// partition's default), and the array is released. Waiting polls squeue, since a cluster
// without an accounting daemon has no sacct records.
#include <string>
#include <vector>

namespace cmerl {

struct SlurmOptions {
  std::string partition, account;  // empty: the cluster's defaults
  int cpus_per_run = 1;            // --cpus-per-task; the run's OpenMP threads
  int poll_seconds = 10;
};

struct SlurmTask {
  std::string name;                // --run, e.g. "fig3_1 ks seed 6"
  double estimated_seconds = -1;   // the cost model's; < 0 when it has no data
};

// Minutes of wall time a task of `estimated_seconds` is given.
int TimeLimitMinutes(double estimated_seconds);

// Writes the batch script and the task list into `slurm_dir`, submits them as job arrays (one,
// or several when there are more tasks than the cluster's MaxArraySize), sets each task's time
// limit and releases them. `command` is the task's command line, to which the script appends
// `--run <name>`. Sets the job ids.
bool SubmitRunArray(const std::vector<SlurmTask>& tasks, const std::vector<std::string>& command,
                    const std::string& slurm_dir, const SlurmOptions& options,
                    std::vector<std::string>* job_ids, std::string* error);

// Polls squeue until none of the jobs' tasks is pending or running, printing the counts as
// they change.
bool WaitForJobs(const std::vector<std::string>& job_ids, int poll_seconds, std::string* error);

}  // namespace cmerl
