// cmerl reproduce: every experiment's runs for a profile, then the report.
#include <cstdio>
#include <memory>
#include <sstream>

#include "pipelines/cli/command.h"
#include "pipelines/reproduce/reproduce.h"

namespace cmerl::cli {

void AddReproduceCommand(CLI::App& app, Commands* commands) {
  struct Options {
    ReproduceOptions options;
    std::string only, shard;  // parsed into options once given
  };
  auto o = std::make_shared<Options>();
  auto* rep = app.add_subcommand("reproduce",
                                 "run every experiment's runs for a profile, then the report");
  rep->add_option("--profile", o->options.profile,
                  "quick | full | paper (the runs the claims name, each to its claims' budget, "
                  "in batches of 5 seeds up to 20 while a claim is undecided)")
      ->capture_default_str();
  rep->add_option("--only", o->only, "comma-separated experiment ids");
  rep->add_option("--jobs", o->options.jobs, "runs in parallel")->capture_default_str();
  rep->add_option("--results", o->options.results_dir, "where runs are written")->capture_default_str();
  rep->add_option("--reports", o->options.reports_dir, "where figures are written")->capture_default_str();
  rep->add_option("--claims", o->options.claims_registry,
                  "the claims registry: the report's claims, and the paper profile's runs")
      ->capture_default_str();
  rep->add_option("--store", o->options.store,
                  "the evidence store the report compares every seed with (same config, seed "
                  "and build: same results.csv bytes); empty for none")
      ->capture_default_str();
  rep->add_flag("--list-runs", o->options.list_runs,
                "print every run (experiment, run, seed), cached or pending, and its directory; "
                "build nothing");
  rep->add_flag("--reuse-store", o->options.reuse_store,
                "take a run the store already has (same config, seed and parameters with "
                "their defaults, made by any code version) from it instead of running it "
                "again; such a seed is never compared with the store");
  rep->add_flag("--describe", o->options.describe,
                "write only each experiment's experiment.json (runs, labels, lines, the grid-DP "
                "optimum) and run nothing: what a store of runs made by --shard needs to be drawn");
  rep->add_flag("--plan", o->options.plan,
                "estimate the pending runs' core-hours and wall time from the timings of every "
                "run already under --results (a power law in n per algorithm, MDP and stage); "
                "build nothing");
  rep->add_option("--slots", o->options.slots, "parallel slots for --plan's wall time (default: --jobs)")
      ->check(CLI::NonNegativeNumber);
  rep->add_option("--shard", o->shard,
                  "I/N: build only every N-th run, starting with the I-th (in a fixed order), "
                  "and no figures: N processes on any machines sharing --results split the "
                  "runs; a plain call afterwards draws the report");
  rep->add_option("--executor", o->options.executor,
                  "local: build on --jobs workers here; slurm: submit every pending run as one "
                  "Slurm job array (each task's --time from the cost model), wait, then draw "
                  "here. Assumes --results and --reports are on a filesystem all nodes share")
      ->capture_default_str();
  rep->add_option("--partition", o->options.slurm.partition, "slurm: the partition (default: the cluster's)");
  rep->add_option("--account", o->options.slurm.account, "slurm: the account to charge");
  rep->add_option("--cpus-per-run", o->options.slurm.cpus_per_run,
                  "slurm: CPUs (OpenMP threads) per run")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  rep->add_flag("--no-wait", o->options.no_wait,
                "slurm: return once submitted; the same command later submits what is missing "
                "and draws");
  rep->add_option("--run", o->options.run_name,
                  "build only the run --list-runs names so (e.g. 'fig3_1 ks seed 6') and nothing "
                  "downstream: what one Slurm task or store script runs");

  commands->push_back({rep, [o] {
                         ReproduceOptions options = o->options;
                         std::stringstream ss(o->only);
                         for (std::string id; std::getline(ss, id, ',');)
                           if (!id.empty()) options.only.push_back(id);
                         if (!o->shard.empty() &&
                             (std::sscanf(o->shard.c_str(), "%d/%d", &options.shard_index,
                                          &options.shard_count) != 2 ||
                              options.shard_count < 1))
                           return Fail("--shard takes I/N, e.g. 2/4; got '" + o->shard + "'");
                         std::string error;
                         if (!Reproduce(options, &error)) return Fail(error);
                         return 0;
                       }});
}

}  // namespace cmerl::cli
