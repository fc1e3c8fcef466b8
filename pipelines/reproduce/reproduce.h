#pragma once
// `cmerl reproduce`: every (experiment, run, seed) of a profile, each written to
//   RESULTS/<profile>/<experiment>/<run>/seed_<s>/
// then per run its aggregate over seeds, per experiment its figure, and the report's index:
// a DAG (pipelines/reproduce/dag.h) whose nodes are cached under keys hashed from their config and the
// source key (the code that makes results; CMakeLists.txt), so a rerun builds only what
// changed and a killed one resumes where it stopped.
#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

#include "pipelines/reproduce/batch_price.h"
#include "pipelines/reproduce/experiment.h"
#include "pipelines/reproduce/slurm_executor.h"

namespace cmerl {

// The profile whose seeds follow the claims (reports/claims.h): a run that a claim names gets
// seeds in batches of 5 up to 20 while the claim is undecided, judged from the runs under
// --results and in the store; the experiment files' `paper:` entries give the iterations (the
// claims' budgets) and the first batch.
inline constexpr const char* kClaimsProfile = "paper";

struct ReproduceOptions {
  std::string profile = "quick";
  std::vector<std::string> only;  // experiment ids; empty = all
  int jobs = 1;                   // runs in parallel (OpenMP threads are divided among them)
  std::string results_dir = "results";
  std::string reports_dir = "out/reports";  // outputs under out/, never in reports/
  // The report's claims (reports/claims.h) from every profile under results_dir, and the
  // evidence store its seeds are compared with byte for byte (empty: no comparison).
  std::string claims_registry = "data/reference/claims.yaml";
  std::string store = "data/results";
  // Take a pending run the store already has (same config, seed and effective parameters, any
  // code version) from it instead of running it again: what the paper profile's next batch wants on a fresh clone.
  bool reuse_store = false;
  bool list_runs = false;  // print every run node and whether it is cached; build nothing
  // Build only the experiments' descriptions (<experiment>/experiment.json: runs, labels,
  // lines, the grid-DP optimum) and no run: what a store of runs made by shards needs to be
  // drawn and read by name.
  bool describe = false;
  // Print the cost model's estimate for the pending runs (pipelines/reproduce/cost_model.h) on `slots`
  // parallel slots (0: --jobs), fitted on every run under results_dir; build nothing.
  bool plan = false;
  int slots = 0;
  // --shard I/N (1 ≤ I ≤ N): build only the run nodes whose ordinal among all run nodes (in
  // the DAG's fixed order, cached or not) is I − 1 modulo N, and nothing downstream, so N
  // processes started anywhere split the runs without talking; a plain call afterwards draws.
  int shard_index = 0, shard_count = 0;
  // --run NAME: build only the run node named NAME as --list-runs prints it ("fig3_1 ks seed 6")
  // and nothing downstream: what one Slurm array task or store script runs. A name, not a
  // place in the list: the paper profile's plan grows while its runs finish.
  std::string run_name;
  // "local" builds here on --jobs workers; "slurm" submits the pending run nodes as a job array
  // (pipelines/reproduce/slurm_executor.h), waits for it unless `no_wait`, then draws here.
  std::string executor = "local";
  SlurmOptions slurm;
  bool no_wait = false;
};

bool Reproduce(const ReproduceOptions& options, std::string* error);

// The paper profile's next batch, priced from the evidence store alone (its runs and timings;
// nothing is written): per run a claim names ("experiment/run", same_as resolved), the seeds
// the store lacks and their predicted core-hours at one thread each (batch_price.h).
bool PricePaperBatch(const std::string& claims_registry, const std::string& store,
                     std::map<std::string, RunPrice>* out, std::string* error);

}  // namespace cmerl
