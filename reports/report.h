#pragma once
// The report, built only from saved results files, in three steps that `cmerl reproduce`
// caches as DAG nodes (pipelines/reproduce/dag.h) and `cmerl report` runs in sequence:
//   WriteRunAggregate  one run's seeds → REPORTS/data/<experiment>_<run>.csv, a row per
//                      iteration: mean return with its 95% t-interval (the thesis), the IQM
//                      with its stratified-bootstrap 95% interval (rliable), seed-mean seconds;
//   WriteFigure        an experiment's aggregates → REPORTS/<experiment>.png|svg in the thesis's
//                      layout: (a) return with the interval band, the thesis's line and the
//                      grid-DP optimum, (b) iteration, (c) model, (d) planning seconds;
//   WriteIndex         REPORTS/index.html: every figure with its thesis number and caption,
//                      final returns against the thesis's lines (met / not met, by how much),
//                      the IQM across tasks, timing tables, and the runs' manifests.
// Input layout (written by `cmerl reproduce`):
//   RESULTS/<experiment>/experiment.json   id, title, thesis figure, caption, lines, runs
//                                          (name, label, seeds; "results" when shared)
//   RESULTS/<experiment>/<run>/seed_<s>/results.csv, timings.csv, manifest.json
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace cmerl {

// Where a run of experiment.json keeps its seeds: <experiment_dir>/<name>, or, for a run
// shared with another experiment (same_as), the directory its "results" names beside it.
std::filesystem::path RunResultsDir(const std::string& experiment_dir, const nlohmann::json& run);

// Parses a JSON file; false with a one-line message when it cannot be read or parsed.
bool ReadJson(const std::filesystem::path& path, nlohmann::json* out, std::string* error);

// One curve of a figure: a run's per-iteration aggregate over seeds.
struct SeriesPoint {
  int iteration = 0;
  double samples = 0.0;
  int seeds = 0;
  double mean = 0.0, lower = 0.0, upper = 0.0;          // return, 95% t-interval
  double iqm = 0.0, iqm_lower = 0.0, iqm_upper = 0.0;   // return, stratified bootstrap
  double iteration_seconds = 0.0, model_seconds = 0.0, planning_seconds = 0.0;  // seed means
  double cumulative_seconds = 0.0;  // seed mean of the run's seconds up to this iteration
  double support_size = 0.0;        // seed mean of the model's support (|S'| or |C|)
};

// Aggregates run_dir/seed_1 … seed_<seeds> (the profile's seeds; other seed directories, left
// by another profile, are ignored), each complete when its manifest.json exists. Fails when
// none is complete.
bool AggregateRun(const std::string& run_dir, int seeds, std::vector<SeriesPoint>* series,
                  std::string* error);

std::string AggregatePath(const std::string& reports_dir, const std::string& experiment,
                          const std::string& run);
// Beside the aggregate: <experiment>_<run>_seeds.csv, each seed's return per iteration.
std::string SeedReturnsPath(const std::string& aggregate_path);
bool WriteRunAggregate(const std::string& run_dir, int seeds, const std::string& csv_path,
                       std::string* error);

// What WriteFigure writes for an experiment of `layout`: <id>.png and .svg for "figure",
// <id>.html (a fragment that index.html includes) for "table".
std::vector<std::string> FigureOutputs(const std::string& reports_dir, const std::string& id,
                                       const std::string& layout);

// Draws RESULTS/<experiment>/experiment.json's runs whose aggregates exist; for layout "table",
// a row per run at its last iteration instead: the contraction diagnostics (mass Σα and ‖α‖₁,
// median and 10th percentile, raw and contracted), the return, and the thesis's claim.
bool WriteFigure(const std::string& experiment_dir, const std::string& reports_dir,
                 std::string* error);

// A gnuplot string literal: double quotes, with `"` and `\` escaped.
std::string GnuplotQuote(const std::string& s);

// Writes `text` to `script` and runs gnuplot on it; fails with gnuplot's first words.
bool RunGnuplotScript(const std::string& script, const std::string& text, std::string* error);

// Figures made outside the run DAG by their own commands (supervised demonstrations and
// diagnostics: `cmerl regression`, `group-norms`, `sparsify-basis`), each REPORTS/<id>.png|csv.
struct StandaloneFigure {
  std::string id, thesis_figure, title, caption;
};
const std::vector<StandaloneFigure>& StandaloneFigures();

// What the index adds beside the figures: the thesis's claims, decided from the registry over
// the profile directories given as their evidence (claims.html and claims.csv, linked from the
// index and named in each figure's caption), and a store whose seeds this report's are compared
// with, byte for byte (reports/store_comparison.h).
struct ReportInputs {
  std::string claims_registry;               // empty: no claims pages
  std::vector<std::string> claims_evidence;  // profile directories (reports/claims.h)
  std::string store;                         // empty: no comparison
};

// The index also shows every standalone figure whose PNG exists in reports_dir.
bool WriteIndex(const std::string& results_dir, const std::string& reports_dir,
                const ReportInputs& inputs, std::string* error);

// The experiment directories (holding experiment.json) under results_dir, sorted.
bool ListExperiments(const std::string& results_dir, std::vector<std::string>* dirs,
                     std::string* error);

// Every aggregate, every figure, then the index, without a cache, from the runs that have at
// least one finished seed (so a partial results directory gives a partial report).
bool BuildReport(const std::string& results_dir, const std::string& reports_dir,
                 const ReportInputs& inputs, std::string* error);

}  // namespace cmerl
