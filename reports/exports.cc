#include "reports/exports.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "data/atomic_file.h"
#include "reports/csv_table.h"
#include "reports/report.h"
#include "reports/results_schema.h"

namespace cmerl {

namespace fs = std::filesystem;

namespace {

fs::path SeedDir(const fs::path& run_dir, int seed) {
  return run_dir / ("seed_" + std::to_string(seed));
}

bool Finished(const fs::path& seed_dir) { return fs::exists(seed_dir / "manifest.json"); }

// One seed's rows of all_runs.csv.
bool AppendSeed(const fs::path& seed_dir, const std::string& experiment, const std::string& run,
                std::ostringstream* out, std::string* error) {
  CsvTable results, timings;
  if (!CsvTable::Read((seed_dir / "results.csv").string(), &results, error) ||
      !CsvTable::Read((seed_dir / "timings.csv").string(), &timings, error))
    return false;
  if (results.rows() != timings.rows()) {
    *error = seed_dir.string() + ": results.csv and timings.csv have different rows";
    return false;
  }
  for (int r = 0; r < results.rows(); ++r) {
    if (results.Text("iteration", r) != timings.Text("iteration", r)) {
      *error = seed_dir.string() + ": results.csv and timings.csv disagree on iteration rows";
      return false;
    }
    *out << experiment << ',' << run;
    for (const auto& c : ResultsColumns())
      if (c != "experiment") *out << ',' << (results.Has(c) ? results.Text(c, r) : "");
    for (const auto& c : StageColumns()) *out << ',' << (timings.Has(c) ? timings.Text(c, r) : "");
    *out << '\n';
  }
  return true;
}

std::string AllRunsHeader() {
  std::string h = "experiment,run";
  for (const auto& c : ResultsColumns())
    if (c != "experiment") h += "," + c;
  for (const auto& c : StageColumns()) h += "," + c;
  return h + "\n";
}

// The last iteration's return of a finished seed; NaN otherwise.
double FinalReturn(const fs::path& seed_dir) {
  if (!Finished(seed_dir)) return NAN;
  CsvTable t;
  std::string ignored;
  if (!CsvTable::Read((seed_dir / "results.csv").string(), &t, &ignored) || t.rows() == 0)
    return NAN;
  return t.Number("return", t.rows() - 1);
}

}  // namespace

bool WriteExports(const std::vector<std::string>& experiment_dirs, const std::string& reports_dir,
                  std::string* error) {
  std::ostringstream runs;
  runs << AllRunsHeader();
  std::set<fs::path> listed;
  // scores[algorithm][task] = final return per seed.
  std::map<std::string, std::map<std::string, std::vector<double>>> scores;
  std::vector<std::string> tasks;
  nlohmann::ordered_json lines = nlohmann::ordered_json::object();
  for (const auto& dir : experiment_dirs) {
    nlohmann::json exp;
    if (!ReadJson(fs::path(dir) / "experiment.json", &exp, error)) return false;
    const bool comparison = exp.value("comparison", false);
    const std::string task = exp.value("mdp", std::string(exp.at("id")));
    if (comparison) {
      tasks.push_back(task);
      lines[task] = exp.contains("reference_return") ? exp["reference_return"]
                                                     : nlohmann::json(nullptr);
    }
    for (const auto& run : exp.at("runs")) {
      const fs::path run_dir = RunResultsDir(dir, run).lexically_normal();
      const int seeds = run.value("seeds", 20);
      if (comparison)
        for (int s = 1; s <= seeds; ++s)
          scores[run.at("name")][task].push_back(FinalReturn(SeedDir(run_dir, s)));
      if (!listed.insert(run_dir).second) continue;
      // Named by where the results are: the experiment that computed the run.
      const std::string owner = run_dir.parent_path().filename().string();
      for (int s = 1; s <= seeds; ++s)
        if (Finished(SeedDir(run_dir, s)) &&
            !AppendSeed(SeedDir(run_dir, s), owner, run_dir.filename().string(), &runs, error))
          return false;
    }
  }
  nlohmann::ordered_json json;
  json["score"] =
      "each seed's discounted return at its last iteration (mean over its evaluation episodes)";
  json["tasks"] = tasks;
  json["reference_returns"] = lines;
  nlohmann::ordered_json matrices = nlohmann::ordered_json::object();
  for (const auto& [algorithm, by_task] : scores) {
    size_t rows = 0;
    for (const auto& [task, v] : by_task) rows = std::max(rows, v.size());
    nlohmann::ordered_json m = nlohmann::ordered_json::array();
    for (size_t s = 0; s < rows; ++s) {
      nlohmann::ordered_json row = nlohmann::ordered_json::array();
      for (const auto& task : tasks) {
        const auto it = by_task.find(task);
        const double x = it != by_task.end() && s < it->second.size() ? it->second[s] : NAN;
        row.push_back(std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json());
      }
      m.push_back(row);
    }
    matrices[algorithm] = m;
  }
  json["scores"] = matrices;
  return WriteFileAtomically((fs::path(reports_dir) / "all_runs.csv").string(), runs.str(),
                             error) &&
         WriteFileAtomically((fs::path(reports_dir) / "scores.json").string(),
                             json.dump(1) + "\n", error);
}

}  // namespace cmerl
