#include "pipelines/reproduce/reproduce.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "algorithms/planning/grid_dp.h"
#include "data/atomic_file.h"
#include "data/mdps/registry.h"
#include "pipelines/reproduce/cost_model.h"
#include "pipelines/reproduce/dag.h"
#include "pipelines/reproduce/progress.h"
#include "pipelines/run/config.h"
#include "pipelines/run/data_root.h"
#include "pipelines/run/run_directory.h"
#include "pipelines/run/run_loop.h"
#include "pipelines/run/run_output.h"
#include "reports/claims.h"
#include "reports/report.h"
#include "reports/store_comparison.h"

namespace cmerl {

namespace fs = std::filesystem;

std::optional<Profile> ProfileIn(const Experiment& e, const ExperimentRun& run,
                                 const std::string& profile,
                                 const std::map<std::string, Profile>& claims_plan) {
  const std::string key = run.same_as_experiment.empty()
                              ? e.id + "/" + run.name
                              : run.same_as_experiment + "/" + run.same_as_run;
  if (const auto it = claims_plan.find(key); it != claims_plan.end()) return it->second;
  if (run.profiles.count(profile) || e.profiles.count(profile)) return RunProfile(e, run, profile);
  return std::nullopt;
}

namespace {

bool WriteExperimentJson(const Experiment& e, const std::string& profile,
                         const std::map<std::string, Profile>& claims_plan, const fs::path& dir,
                         std::string* summary, std::string* error) {
  // The configured MDP's own optimum (noise off), drawn beside the thesis's line.
  RunConfig probe;
  if (!ParseRunConfig(RunConfigNode(e, e.runs.front(), 1, 1), &probe, error)) return false;
  auto mdp = MakeMdp(probe.mdp, false, probe.mdp_params, error);
  if (!mdp) return false;
  GridDpOptions grid;
  grid.points = e.reference_grid_points;
  grid.horizon = probe.loop.horizon;
  grid.gamma = probe.loop.gamma;
  GridDpResult optimum;
  // reference_grid_points: 0 says "no grid optimum" (grid DP is for low-dimensional MDPs only).
  const bool has_optimum = e.reference_grid_points > 0;
  if (has_optimum && !GridOptimalReturn(*mdp, grid, &optimum, error)) return false;
  nlohmann::ordered_json j = {{"id", e.id},           {"title", e.title},
                              {"thesis_figure", e.thesis_figure}, {"caption", e.caption},
                              {"layout", e.layout},   {"panel_c", e.panel_c},
                              {"comparison", e.comparison}};
  if (e.layout == "grid") j.update({{"grid_rows", e.grid_rows}, {"grid_columns", e.grid_columns}});
  j.update({{"profile", profile}, {"mdp", probe.mdp}, {"reference_return", e.reference_return}});
  if (has_optimum) {
    j["optimal_return"] = optimum.start_return;
    j["optimal_return_method"] = "finite-horizon DP, noise off, " + std::to_string(grid.points) +
                                 " points per dimension, horizon " + std::to_string(grid.horizon);
  }
  j["runs"] = nlohmann::json::array();
  for (const auto& r : e.runs) {
    const std::optional<Profile> in = ProfileIn(e, r, profile, claims_plan);
    if (!in) continue;  // not in this profile
    const Profile& p = *in;
    j["runs"].push_back({{"name", r.name}, {"label", r.label}, {"claim", r.claim},
                         {"seeds", p.seeds}, {"iterations", p.iterations}});
    if (!r.same_as_experiment.empty())  // relative to the profile's results directory
      j["runs"].back()["results"] = r.same_as_experiment + "/" + r.same_as_run;
    if (e.layout == "grid") {
      j["runs"].back()["panel"] = {r.panel_row, r.panel_column};
      j["runs"].back()["colour"] = r.colour;
      j["runs"].back()["dashed"] = r.dashed;
    }
  }
  fs::create_directories(dir);
  *summary = has_optimum ? "grid-DP optimum of " + probe.mdp + " from the start state " +
                               FormatNumber(optimum.start_return) + " (thesis line " +
                               FormatNumber(e.reference_return) + ")"
                         : "no grid-DP optimum for " + probe.mdp + " (reference_grid_points: 0)";
  return WriteFileAtomically((dir / "experiment.json").string(), j.dump(2) + "\n", error);
}

// The DAG as it is built: each Add* makes one kind of node and returns its index.
struct DagBuilder {
  const ReproduceOptions& options;
  const std::vector<Experiment>& experiments;
  std::string version;  // the code part of every key
  fs::path results_root, reports, stamps;
  ProgressDisplay** progress;  // set once the runs to build are counted
  std::vector<DagNode> dag;
  std::map<std::string, int> run_nodes;  // by stamp: a run shared through same_as is built once
  std::vector<PlannedRun> planned;       // what --plan estimates, one per run node
  // The paper profile: "experiment/run" → the seeds its claims' verdicts call for and the
  // iterations of their largest budget (ClaimsPlan); empty for other profiles.
  std::map<std::string, Profile> claims_plan;
  std::vector<std::string> run_identities;  // SeedIdentity, one per run node, in order

  int Add(DagNode node) {
    dag.push_back(std::move(node));
    return static_cast<int>(dag.size() - 1);
  }

  // The experiment's grid-DP optimum and its description (experiment.json).
  int AddOptimum(const Experiment& e) {
    const fs::path exp_dir = results_root / e.id;
    DagNode node;
    node.name = e.id + " optimum";
    node.key_material = version + "\nprofile " + options.profile + "\n" + e.source;
    // The paper profile's seeds come from the claims' verdicts (ClaimsPlan), not from the
    // source: a description written before a batch grew is stale.
    for (const auto& r : e.runs)
      if (const auto in = ProfileIn(e, r, options.profile, claims_plan))
        node.key_material += "\n" + r.name + " " + std::to_string(in->seeds) + " seeds " +
                             std::to_string(in->iterations) + " iterations";
    node.stamp = (exp_dir / "experiment.key").string();
    node.outputs = {(exp_dir / "experiment.json").string()};
    const std::string profile = options.profile;
    const Experiment* ep = &e;
    const std::map<std::string, Profile>* plan = &claims_plan;
    node.build = [ep, profile, plan, exp_dir](std::string* summary, std::string* err) {
      return WriteExperimentJson(*ep, profile, *plan, exp_dir, summary, err);
    };
    return Add(std::move(node));
  }

  // One (run, seed): results.csv, timings.csv, dataset.csv, manifest.json.
  bool AddRun(const Experiment& e, const ExperimentRun& run, int seed, int iterations,
              int* index, std::string* error) {
    auto config = std::make_shared<RunConfig>();
    EffectiveParameters parameters;
    if (!ParseRunConfig(RunConfigNode(e, run, seed, iterations), config.get(), error) ||
        !ValidateRunConfig(*config, error, &parameters)) {
      *error = e.id + "/" + run.name + ": " + *error;
      return false;
    }
    const fs::path dir = results_root / e.id / run.name / ("seed_" + std::to_string(seed));
    if (const auto it = run_nodes.find((dir / "node.key").string()); it != run_nodes.end()) {
      *index = it->second;
      return true;
    }
    DagNode node;
    node.name = e.id + " " + run.name + " seed " + std::to_string(seed);
    node.is_run = true;
    node.key_material = version + "\nconfig " + config->hash;
    node.stamp = (dir / "node.key").string();
    node.outputs = {(dir / "manifest.json").string()};
    const std::string name = node.name;
    ProgressDisplay** progress_ptr = progress;
    node.build = [config, dir, name, progress_ptr](std::string* summary, std::string* err) {
      // A node killed mid-run resumes from its checkpoint when built again.
      RunDirectoryCallbacks callbacks;
      callbacks.on_iteration = [&](const IterationRecord& it) {
        if (*progress_ptr)
          (*progress_ptr)->Update(name, "iteration " + std::to_string(it.iteration) + "/" +
                                            std::to_string(config->loop.iterations) +
                                            " return " + FormatNumber(it.mean_return));
      };
      callbacks.on_resume = [&](int k) {
        if (*progress_ptr)
          (*progress_ptr)->Update(name, "resuming after iteration " + std::to_string(k));
      };
      RunResult result;
      if (!RunIntoDirectory(*config, dir.string(), callbacks, &result, err)) return false;
      double seconds = 0.0;
      for (const auto& it : result.iterations) seconds += it.iteration_seconds;
      const auto& last = result.iterations.back();
      *summary = "final return " + FormatNumber(last.mean_return) + " at " +
                 std::to_string(last.samples) + " samples in " + FormatDuration(seconds);
      return true;
    };
    *index = Add(std::move(node));
    run_nodes[dag[*index].stamp] = *index;
    planned.push_back({e.id, run.name + " seed " + std::to_string(seed), config->algorithm,
                       config->mdp, config->loop.iterations, 2 * config->loop.horizon, false});
    run_identities.push_back(SeedIdentity(config->hash, seed, ParametersJson(parameters)));
    return true;
  }

  // A run's seeds → its aggregate CSVs.
  int AddAggregate(const Experiment& e, const ExperimentRun& run, const fs::path& run_dir,
                   int seeds, std::vector<int> seed_nodes) {
    DagNode node;
    node.name = e.id + " " + run.name + " aggregate";
    node.key_material = version + "\nseeds " + std::to_string(seeds);
    node.inputs = std::move(seed_nodes);
    const std::string csv = AggregatePath(options.reports_dir, e.id, run.name);
    node.stamp = csv + ".key";
    node.outputs = {csv, SeedReturnsPath(csv)};
    node.build = [run_dir, seeds, csv](std::string*, std::string* err) {
      return WriteRunAggregate(run_dir.string(), seeds, csv, err);
    };
    return Add(std::move(node));
  }

  // The experiment's figure (or table) from its aggregates.
  int AddFigure(const Experiment& e, std::vector<int> inputs) {
    DagNode node;
    node.name = e.id + " figure";
    node.key_material = version;
    node.inputs = std::move(inputs);
    node.stamp = (stamps / (e.id + ".key")).string();
    node.outputs = FigureOutputs(options.reports_dir, e.id, e.layout);
    const fs::path exp_dir = results_root / e.id;
    const std::string reports_dir = options.reports_dir;
    node.build = [exp_dir, reports_dir](std::string*, std::string* err) {
      return WriteFigure(exp_dir.string(), reports_dir, err);
    };
    return Add(std::move(node));
  }

  // Every experiment's runs, aggregates and figure; returns the nodes the index reads.
  bool AddExperiment(const Experiment& e, std::vector<int>* index_inputs, std::string* error) {
    const bool any = std::any_of(e.runs.begin(), e.runs.end(), [&](const ExperimentRun& r) {
      return ProfileIn(e, r, options.profile, claims_plan).has_value();
    });
    if (!any) {
      // The paper profile holds what the claims name: an experiment without a claimed run is
      // left out unless asked for by name.
      if (options.profile == kClaimsProfile && options.only.empty()) return true;
      *error = e.id + ": no profile '" + options.profile + "'" +
               (options.profile == kClaimsProfile ? " and no run a claim names" : "");
      return false;
    }
    std::vector<int> figure_inputs = {AddOptimum(e)};
    for (const auto& run : e.runs) {
      const std::optional<Profile> in = ProfileIn(e, run, options.profile, claims_plan);
      if (!in) continue;
      // A same_as run's seeds are the other experiment's nodes (added once, whichever comes first).
      const Experiment* owner = &e;
      const ExperimentRun* computed = &run;
      if (!run.same_as_experiment.empty())
        computed = FindRun(experiments, run.same_as_experiment, run.same_as_run, &owner);
      const Profile p = ProfileIn(*owner, *computed, options.profile, claims_plan).value_or(*in);
      const int seeds = p.seeds;
      std::vector<int> seed_nodes;
      for (int seed = 1; seed <= seeds; ++seed) {
        int index;
        if (!AddRun(*owner, *computed, seed, p.iterations, &index, error)) return false;
        seed_nodes.push_back(index);
      }
      figure_inputs.push_back(AddAggregate(e, run, results_root / owner->id / computed->name,
                                           seeds, std::move(seed_nodes)));
      index_inputs->push_back(figure_inputs.back());
    }
    index_inputs->push_back(AddFigure(e, std::move(figure_inputs)));
    return true;
  }

  void AddIndex(std::vector<int> inputs) {
    DagNode node;
    node.name = "report index";
    node.key_material = version + "\nresults " + results_root.string();
    for (const auto& f : StandaloneFigures()) {  // redrawn by their own commands: shown when new
      const fs::path csv = reports / (f.id + ".csv");
      if (fs::exists(csv)) node.key_material += "\n" + f.id + " " + ReadFileText(csv);
    }
    node.inputs = std::move(inputs);
    node.stamp = (stamps / "index.key").string();
    node.outputs = {(reports / "index.html").string(), (reports / "summary.html").string(),
                    (reports / "all_runs.csv").string(), (reports / "scores.json").string()};
    ReportInputs extras;
    extras.claims_registry = ResolveDataPath(options.claims_registry);
    if (!options.store.empty()) extras.store = ResolveDataPath(options.store);
    node.key_material += "\nclaims " + ReadFileText(extras.claims_registry) + "\nstore " + extras.store;
    const std::string results = results_root.string(), reports_dir = options.reports_dir;
    const std::string results_dir = options.results_dir;
    node.build = [results, results_dir, reports_dir, extras](std::string* summary,
                                                             std::string* err) {
      *summary = reports_dir + "/index.html";
      ReportInputs with_evidence = extras;  // every profile run so far, this one included
      with_evidence.claims_evidence = ProfileDirs(results_dir);
      return WriteIndex(results, reports_dir, with_evidence, err);
    };
    Add(std::move(node));
  }
};

// The paper profile: each run a claim names runs to the largest budget of its claims, with the
// seeds their verdicts call for, judged from the runs here and in the evidence store
// (NextBatchSeeds: 5 → 10 → 15 → 20 while undecided). `summary`, unless null, gets one line of how
// many runs get how many seeds, for `reproduce` to print; the claims page prices it silently.
bool ClaimsPlan(const ReproduceOptions& options, const std::vector<Experiment>& experiments,
                std::map<std::string, Profile>* out, std::string* summary, std::string* error) {
  std::vector<ClaimSpec> claims;
  if (!LoadClaimRegistry(ResolveDataPath(options.claims_registry), &claims, nullptr, error))
    return false;
  std::vector<std::string> evidence = ProfileDirs(options.results_dir);
  if (!options.store.empty())
    for (const auto& d : ProfileDirs(ResolveDataPath(options.store))) evidence.push_back(d);
  std::vector<ClaimResult> results;
  if (!EvaluateClaims(evidence, claims, &results, error)) return false;
  std::map<std::string, int> iterations;
  for (const auto& c : claims)
    for (const auto& r : c.AllRuns()) iterations[r] = std::max(iterations[r], c.BudgetIteration());
  std::map<std::string, int> seeds = NextBatchSeeds(results);
  // The headline's cells (chapter 7's table) get their columns' minimum seeds, at the column's
  // budget, on the run each cell computes from (same_as resolved).
  Headline headline;
  if (!LoadHeadline(ResolveDataPath(options.claims_registry), &headline, error)) return false;
  for (const auto& column : headline.columns) {
    if (column.min_seeds == 0) continue;
    for (const auto& [name, label] : headline.rows) {
      const Experiment* owner = nullptr;
      const ExperimentRun* run = FindRun(experiments, column.experiment, name, &owner);
      if (!run) {
        *error = options.claims_registry + ": headline: " + column.experiment + "/" + name +
                 " is no experiment's run";
        return false;
      }
      const std::string key = run->same_as_experiment.empty()
                                  ? column.experiment + "/" + name
                                  : run->same_as_experiment + "/" + run->same_as_run;
      seeds[key] = std::max(seeds[key], column.min_seeds);
      iterations[key] = std::max(iterations[key], column.budget / kSamplesPerIteration);
    }
  }
  std::map<int, int> histogram;
  out->clear();
  for (const auto& [run, n] : seeds) {
    (*out)[run] = Profile{n, iterations[run]};
    ++histogram[n];
  }
  std::string text;
  for (const auto& [seeds, runs] : histogram)
    text += (text.empty() ? "" : ", ") + std::to_string(runs) + " at " + std::to_string(seeds);
  if (summary)
    *summary = "reproduce --profile " + options.profile + ": the runs " +
               std::to_string(results.size()) + " claims name, seeds from their verdicts: " + text;
  return true;
}

// --reuse-store: a pending run whose identity (config, seed and the parameters its defaults
// give: SeedIdentity) the store already has, made by any code version, is taken from it
// instead of run again: results.csv, timings.csv and manifest.json copied into its directory
// with a `reused_from` file naming the source, and its stamp written, so it counts as done.
// The report never compares such a seed with the store (it is a copy).
int ReuseStoredSeeds(const std::string& store, const std::vector<std::string>& identities,
                     std::vector<DagNode>* dag) {
  std::multimap<std::string, FinishedSeed> stored;
  std::string ignored;
  if (!IndexFinishedSeeds(store, &stored, &ignored)) return 0;  // an unreadable store: none
  std::error_code ec;
  int reused = 0;
  size_t k = 0;  // identities follow the run nodes' order
  for (auto& n : *dag) {
    if (!n.is_run) continue;
    const auto it = stored.find(identities[k++]);
    if (it == stored.end() || IsCached(n)) continue;
    const fs::path dir = fs::path(n.stamp).parent_path();
    fs::create_directories(dir, ec);
    for (const char* f : {"results.csv", "timings.csv", "manifest.json"})
      fs::copy_file(it->second.dir / f, dir / f, fs::copy_options::overwrite_existing, ec);
    if (ec || !WriteFileAtomically((dir / "reused_from").string(), it->second.dir.string() + "\n",
                                   &ignored) ||
        !WriteFileAtomically(n.stamp, n.key + "\n", &ignored))
      continue;
    ++reused;
  }
  return reused;
}

// What the cost model is fitted on: the runs here and the evidence store's timings, so that a
// fresh clone prices a profile from the committed runs.
std::vector<std::string> CostModelDirs(const ReproduceOptions& options) {
  std::vector<std::string> dirs = {options.results_dir};
  if (!options.store.empty()) dirs.push_back(ResolveDataPath(options.store));
  return dirs;
}

// --executor slurm: submits the pending run nodes as one job array (more past the cluster's
// MaxArraySize) and, unless --no-wait, waits for it. Afterwards every run node the array did not finish fails with a line naming
// its log, so the local DAG that follows draws what it can and reports the rest.
bool SubmitToSlurm(const ReproduceOptions& options, const std::vector<PlannedRun>& planned,
                   std::vector<DagNode>* dag, std::string* error) {
  CostModel model;
  if (!FitCostModel(CostModelDirs(options), "", &model, error)) return false;
  std::vector<SlurmTask> tasks;
  int ordinal = 0;
  std::size_t k = 0;  // `planned` follows the run nodes' order
  for (const auto& n : *dag) {
    if (!n.is_run) continue;
    const PlannedRun& p = planned[k++];
    if (!IsCached(n)) {
      SlurmTask t{n.name, -1.0};
      if (!PredictRunSeconds(model, p.algorithm, p.mdp, p.iterations, p.samples_per_iteration,
                             &t.estimated_seconds))
        t.estimated_seconds = -1.0;
      tasks.push_back(t);
    }
    ++ordinal;
  }
  std::printf("reproduce --profile %s --executor slurm: %d runs, %zu to submit\n",
              options.profile.c_str(), ordinal, tasks.size());
  const fs::path results = fs::absolute(options.results_dir);
  const fs::path slurm_dir = results / options.profile / ".slurm";
  std::error_code ec;
  fs::create_directories(slurm_dir, ec);
  std::vector<std::string> command = {fs::read_symlink("/proc/self/exe", ec).string(),
                                      "reproduce", "--profile", options.profile,
                                      "--results", results.string(),
                                      "--reports", fs::absolute(options.reports_dir).string()};
  if (!options.only.empty()) {
    std::string only;
    for (const auto& id : options.only) only += (only.empty() ? "" : ",") + id;
    command.insert(command.end(), {"--only", only});
  }
  std::vector<std::string> jobs;
  if (!SubmitRunArray(tasks, command, slurm_dir.string(), options.slurm, &jobs, error))
    return false;
  if (options.no_wait) {
    if (!jobs.empty())
      std::printf("slurm: submitted; the same command again, once the jobs are done, submits "
                  "what failed and draws the report\n");
    return true;
  }
  if (!WaitForJobs(jobs, options.slurm.poll_seconds, error)) return false;
  const std::string where = slurm_dir.string();
  for (auto& n : *dag)
    if (n.is_run && !IsCached(n)) {
      const std::string name = n.name;
      n.build = [name, where](std::string*, std::string* err) {
        *err = name + ": the Slurm task did not finish it (logs in " + where +
               "); the same command again resubmits it";
        return false;
      };
    }
  return true;
}

}  // namespace

bool PricePaperBatch(const std::string& claims_registry, const std::string& store,
                     std::map<std::string, RunPrice>* out, std::string* error) {
  ReproduceOptions options;
  options.profile = kClaimsProfile;
  options.claims_registry = claims_registry;
  options.store = store;
  options.results_dir = (fs::temp_directory_path() / "cmerl_no_results").string();  // none
  std::vector<Experiment> experiments;
  if (!LoadExperiments(ExperimentsDir(), &experiments, error)) return false;
  ProgressDisplay* no_progress = nullptr;
  DagBuilder builder{options, experiments, "", fs::path(options.results_dir) / options.profile,
                     "", "", &no_progress, {}, {}, {}, {}, {}};
  if (!ClaimsPlan(options, experiments, &builder.claims_plan, nullptr, error)) return false;
  std::vector<int> index_inputs;
  for (const auto& e : experiments)
    if (!builder.AddExperiment(e, &index_inputs, error)) return false;
  std::multimap<std::string, FinishedSeed> stored;
  if (!IndexFinishedSeeds(ResolveDataPath(store), &stored, error)) return false;
  CostModel model;
  if (!FitCostModel({ResolveDataPath(store)}, "", &model, error)) return false;
  out->clear();
  for (size_t k = 0; k < builder.planned.size(); ++k) {
    const PlannedRun& p = builder.planned[k];
    const std::string run = p.experiment + "/" + p.name.substr(0, p.name.rfind(" seed "));
    if (!builder.claims_plan.count(run)) continue;  // a run no claim names
    RunPrice& price = (*out)[run];
    price.algorithm = p.algorithm;
    price.mdp = p.mdp;
    if (stored.count(builder.run_identities[k])) continue;  // the store has this seed
    ++price.pending_seeds;
    double seconds = 0.0;
    if (PredictRunSeconds(model, p.algorithm, p.mdp, p.iterations, p.samples_per_iteration,
                          &seconds))
      price.core_hours += seconds / 3600.0;
    else
      price.priced = false;
  }
  return true;
}

bool Reproduce(const ReproduceOptions& options, std::string* error) {
  if (options.jobs < 1) {
    *error = "--jobs must be >= 1";
    return false;
  }
  if (options.executor != "local" && options.executor != "slurm") {
    *error = "--executor must be local or slurm, got '" + options.executor + "'";
    return false;
  }
  std::vector<Experiment> experiments;
  if (!LoadExperiments(ExperimentsDir(), &experiments, error)) return false;
  for (const auto& id : options.only) {
    if (std::none_of(experiments.begin(), experiments.end(),
                     [&](const Experiment& e) { return e.id == id; })) {
      *error = "unknown experiment '" + id + "' (cmerl list experiments)";
      return false;
    }
  }
  // Fail before computing: both output trees must be writable before the first run.
  if (!EnsureWritableDirectory(options.results_dir, error)) {
    *error = "--results: " + *error;
    return false;
  }
  if (!EnsureWritableDirectory(options.reports_dir, error)) {
    *error = "--reports: " + *error;
    return false;
  }
  ProgressDisplay* progress_ptr = nullptr;
  DagBuilder builder{options,
                     experiments,
                     "source " + SourceKey(),
                     fs::path(options.results_dir) / options.profile,
                     fs::path(options.reports_dir),
                     fs::path(options.reports_dir) / "data",
                     &progress_ptr,
                     {},
                     {},
                     {},
                     {},
                     {}};
  if (options.profile == kClaimsProfile) {
    std::string summary;
    if (!ClaimsPlan(options, experiments, &builder.claims_plan, &summary, error)) return false;
    std::printf("%s\n", summary.c_str());
  }
  std::vector<int> index_inputs;
  for (const auto& e : experiments) {
    if (!options.only.empty() &&
        std::find(options.only.begin(), options.only.end(), e.id) == options.only.end())
      continue;
    // Described all at once, an experiment without the profile is left out.
    if (options.describe && options.only.empty() && !e.profiles.count(options.profile)) continue;
    if (!builder.AddExperiment(e, &index_inputs, error)) return false;
  }
  builder.AddIndex(std::move(index_inputs));
  std::vector<DagNode>& dag = builder.dag;

  // Count what is to run, for the progress line.
  if (!ComputeDagKeys(&dag, error)) return false;
  if (options.reuse_store && !options.store.empty())
    std::printf("reproduce: %d seeds reused from the store %s\n",
                ReuseStoredSeeds(ResolveDataPath(options.store), builder.run_identities, &dag),
                options.store.c_str());
  if (options.plan) {
    size_t k = 0;  // `planned` follows the run nodes' order
    for (const auto& n : dag)
      if (n.is_run) builder.planned[k++].cached = IsCached(n);
    const std::string text = PlanReport(CostModelDirs(options), builder.planned,
                                        options.slots > 0 ? options.slots : options.jobs, error);
    if (text.empty()) return false;
    std::printf("reproduce --profile %s --plan\n%s", options.profile.c_str(), text.c_str());
    return true;
  }
  if (options.list_runs) {
    for (const auto& n : dag)
      if (n.is_run)
        std::printf("%-7s %s  %s\n", IsCached(n) ? "cached" : "pending", n.name.c_str(),
                    fs::path(n.stamp).parent_path().c_str());
    return true;
  }
  if (options.describe) {
    std::vector<DagNode> descriptions;  // the nodes without inputs that are not runs
    for (auto& n : dag)
      if (!n.is_run && n.inputs.empty()) descriptions.push_back(std::move(n));
    dag = std::move(descriptions);
  }
  if (!options.run_name.empty()) {
    std::vector<DagNode> mine;
    for (auto& n : dag)
      if (n.is_run && n.name == options.run_name) mine.push_back(std::move(n));
    if (mine.empty()) {
      *error = "--run '" + options.run_name + "': no such run in this profile (--list-runs)";
      return false;
    }
    mine.resize(1);  // a run shared through same_as is one node already
    dag = std::move(mine);
  }
  if (options.executor == "slurm" && !SubmitToSlurm(options, builder.planned, &dag, error))
    return false;
  if (options.executor == "slurm" && options.no_wait) return true;
  if (options.shard_count > 0) {
    if (options.shard_index < 1 || options.shard_index > options.shard_count) {
      *error = "--shard I/N needs 1 <= I <= N";
      return false;
    }
    std::vector<DagNode> mine;  // run nodes have no inputs: they stand alone
    int ordinal = 0;
    for (auto& n : dag)
      if (n.is_run && ordinal++ % options.shard_count == options.shard_index - 1)
        mine.push_back(std::move(n));
    dag = std::move(mine);
  }
  int runs = 0, runs_to_build = 0;
  for (const auto& n : dag) {
    runs += n.is_run;
    runs_to_build += n.is_run && !IsCached(n);
  }
  std::printf("reproduce --profile %s: %d runs, %d cached, %d to run on %d worker(s)\n",
              options.profile.c_str(), runs, runs - runs_to_build, runs_to_build, options.jobs);
  std::fflush(stdout);
  ProgressDisplay progress(runs_to_build, ProgressDisplay::StdoutIsTerminal());
  progress_ptr = &progress;
  DagOptions dag_options;
  dag_options.jobs = options.jobs;
  DagStats stats;
  const bool ok = RunDag(&dag, dag_options, &progress, &stats, error);
  std::printf("reproduce: %d nodes built, %d cached, %d failed, %d skipped\n", stats.built,
              stats.cached, stats.failed, stats.skipped);
  if (ok && options.shard_count > 0)
    std::printf("shard %d/%d done; `cmerl reproduce` without --shard draws the report once "
                "every shard is\n", options.shard_index, options.shard_count);
  else if (ok && options.describe)
    std::printf("described under %s/%s\n", options.results_dir.c_str(), options.profile.c_str());
  else if (ok)
    std::printf("report: %s/index.html\n", options.reports_dir.c_str());
  return ok;
}

}  // namespace cmerl
