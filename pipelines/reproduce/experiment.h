#pragma once
// Experiments: one YAML file per thesis figure (pipelines/experiments/thesis/) or investigation
// (pipelines/experiments/studies/), each a base config, its runs (the curves) and the seeds and
// iterations per profile. `cmerl reproduce` (pipelines/reproduce/reproduce.h) builds them.
#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

namespace cmerl {

struct Profile {
  int seeds = 1;
  int iterations = 1;
};

struct ExperimentRun {
  std::string name;       // directory name and key, e.g. "ks"
  std::string label;      // legend text, e.g. "Kernel Smoothing"
  std::string claim;      // what the thesis claims of it, for a table-layout experiment
  // Grid layout: the panel (row, column) it is drawn in, its colour index and line style.
  int panel_row = 0, panel_column = 0, colour = 0;
  bool dashed = false;
  YAML::Node config;      // merged over the experiment's base: at least `algorithm`
  // `same_as: <experiment>/<run>`: this curve is that experiment's run, computed once and
  // shared (chapter 7's comparisons draw chapters 3–6's runs). Set, `config` and `profiles`
  // are the other run's, resolved by LoadExperiments.
  std::string same_as_experiment, same_as_run;
  // Per-profile exceptions for this run (e.g. fewer seeds for a method whose cost is cubic).
  std::map<std::string, Profile> profiles;
};

struct Experiment {
  std::string id, title, thesis_figure, caption;
  // "figure" (return and seconds per iteration), "table" (one row per run), or "grid" (small
  // multiples of the return, runs placed by panel: the thesis's figures 4.3–4.7)
  std::string layout = "figure";
  std::vector<std::string> grid_rows, grid_columns;  // the grid's panel titles
  bool comparison = false;  // chapter 7: joins the summary page and the measured Table 7.1
  std::string panel_c = "model_seconds";  // a figure's panel (c): model_seconds or support_size
  double reference_return = 0.0;  // the thesis's near-optimal line
  int reference_grid_points = 401;  // 0: no grid-DP optimum (MDPs beyond 3 state dimensions)
  std::string source;  // the file's text: part of the cache key of everything it defines
  YAML::Node base;
  std::vector<ExperimentRun> runs;
  std::map<std::string, Profile> profiles;
};

std::string ExperimentsDir();  // $CMERL_EXPERIMENTS, else the data root's pipelines/experiments
bool LoadExperiments(const std::string& dir, std::vector<Experiment>* out, std::string* error);

// The run `run_name` of experiment `id` (and that experiment), or null.
const ExperimentRun* FindRun(const std::vector<Experiment>& experiments, const std::string& id,
                             const std::string& run_name, const Experiment** experiment);

// A run's seeds and iterations in a profile: its own exception, or the experiment's.
const Profile& RunProfile(const Experiment& e, const ExperimentRun& run,
                          const std::string& profile);

// The run config of one (run, seed) of a profile: base ⊕ run.config ⊕ {seed, iterations}.
YAML::Node RunConfigNode(const Experiment& e, const ExperimentRun& run, int seed, int iterations);

}  // namespace cmerl
