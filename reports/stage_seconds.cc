#include "reports/stage_seconds.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "reports/csv_table.h"
#include "reports/number_format.h"
#include "reports/report.h"
#include "reports/statistics.h"

namespace cmerl {

namespace fs = std::filesystem;

namespace {

// The table's stage order: the model's parts, then the planner's, then the loop's.
const char* const kStages[] = {"cv_seconds",      "model_seconds",   "weights_seconds",
                               "solve_seconds",   "planning_seconds", "collect_seconds",
                               "evaluate_seconds", "iteration_seconds"};

struct RunRow {
  std::string label, algorithm, backend;
  int seeds = 0;
  double samples = 0.0;
  std::map<std::string, double> seconds;  // stage → mean over seeds of the sum over iterations
  std::vector<double> final_returns, mean_returns;
  std::vector<double> growth;  // per seed: slope of log(model + planning seconds) on log n
};

// Least-squares slope of log(model + planning seconds) against log(samples) over the iterations
// with at least kGrowthFrom samples: the cost's growth exponent in n (2 for a cost ∝ n²).
// NaN with fewer than three such iterations.
constexpr double kGrowthFrom = 1000;
double GrowthExponent(const CsvTable& timings) {
  std::vector<double> x, y;
  if (!timings.Has("samples")) return std::nan("");
  for (int r = 0; r < timings.rows(); ++r) {
    const double n = timings.Number("samples", r);
    const double sec = timings.Number("model_seconds", r) + timings.Number("planning_seconds", r);
    if (n >= kGrowthFrom && sec > 0) x.push_back(std::log(n)), y.push_back(std::log(sec));
  }
  if (x.size() < 3) return std::nan("");
  double mx = 0, my = 0;
  for (size_t i = 0; i < x.size(); ++i) mx += x[i] / x.size(), my += y[i] / x.size();
  double sxy = 0, sxx = 0;
  for (size_t i = 0; i < x.size(); ++i) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  return sxx > 0 ? sxy / sxx : std::nan("");
}


bool ReadRun(const fs::path& run_dir, int seeds, RunRow* row) {
  for (int s = 1; s <= seeds; ++s) {
    const fs::path dir = run_dir / ("seed_" + std::to_string(s));
    if (!fs::exists(dir / "manifest.json")) continue;
    CsvTable results, timings;
    std::string error;
    if (!CsvTable::Read((dir / "results.csv").string(), &results, &error) ||
        !CsvTable::Read((dir / "timings.csv").string(), &timings, &error) || results.rows() == 0)
      continue;
    try {
      std::ifstream in(dir / "manifest.json");
      const nlohmann::json manifest = nlohmann::json::parse(in);
      row->backend = manifest.value("backend", "?");
      row->algorithm = manifest.value("algorithm", "?");
    } catch (const std::exception&) {
      continue;
    }
    ++row->seeds;
    for (const char* stage : kStages) {
      double& sum = row->seconds[stage];
      if (timings.Has(stage))  // older timings.csv files have only the three main stages
        for (int r = 0; r < timings.rows(); ++r) sum += timings.Number(stage, r);
    }
    const double growth = GrowthExponent(timings);
    if (std::isfinite(growth)) row->growth.push_back(growth);
    double total = 0.0;
    for (int r = 0; r < results.rows(); ++r) total += results.Number("return", r);
    row->mean_returns.push_back(total / results.rows());
    row->final_returns.push_back(results.Number("return", results.rows() - 1));
    row->samples = results.Number("samples", results.rows() - 1);
  }
  for (auto& [stage, s] : row->seconds) s /= std::max(row->seeds, 1);
  return row->seeds > 0;
}


}  // namespace

std::string StageSecondsTable(const std::string& experiment_dir, const nlohmann::json& exp) {
  std::vector<RunRow> rows;
  std::set<std::string> algorithms, backends;
  for (const auto& run : exp.at("runs")) {
    RunRow row;
    row.label = run.value("label", run.value("name", "?"));
    if (!ReadRun(RunResultsDir(experiment_dir, run), run.value("seeds", 20), &row))
      continue;
    algorithms.insert(row.algorithm);
    backends.insert(row.backend);
    rows.push_back(std::move(row));
  }
  if (rows.empty()) return "";
  const bool by_backend = algorithms.size() == 1 && backends.size() == rows.size() && rows.size() > 1;
  // The seconds a backend can change: factor/append (model − cv) and the kernel solves of
  // building the pseudo-MDP (weights). The other stages run the same code for every backend, so
  // their differences between runs measure the machine's load.
  auto linear_algebra = [](const RunRow& r) {
    return r.seconds.at("model_seconds") - r.seconds.at("cv_seconds") + r.seconds.at("weights_seconds");
  };
  double eigen_total = 0.0, eigen_la = 0.0;
  for (const auto& r : rows)
    if (r.backend == "eigen") {
      eigen_total = r.seconds.at("iteration_seconds");
      eigen_la = linear_algebra(r);
    }
  std::ostringstream o;
  o << "<h3>Seconds per stage" << (by_backend ? " by backend" : "")
    << " (summed over iterations, mean over seeds)</h3><table><tr><th>run</th><th>algorithm"
       "</th><th>backend</th><th>seeds</th><th>samples</th><th>final return</th><th>mean return "
       "over iterations</th>";
  for (const char* stage : kStages) o << "<th>" << std::string(stage).substr(0, std::string(stage).size() - 8) << "</th>";
  o << "<th>growth of model + planning seconds in n (log-log slope, n ≥ " << kGrowthFrom
    << ")</th>";
  if (by_backend)
    o << "<th>speed-up over eigen (iteration total)</th><th>kernel system (model − cv + "
         "weights)</th><th>its speed-up over eigen</th>";
  o << "</tr>\n";
  for (const auto& r : rows) {
    o << "<tr><td>" << r.label << "</td><td>" << r.algorithm << "</td><td>" << r.backend
      << "</td><td>" << r.seeds << "</td><td>" << r.samples << "</td><td>"
      << MeanAndSpreadText(r.final_returns) << "</td><td>" << MeanAndSpreadText(r.mean_returns) << "</td>";
    for (const char* stage : kStages) o << "<td>" << Fixed(r.seconds.at(stage), 1) << "</td>";
    o << "<td>" << (r.growth.empty() ? "" : MeanAndSpreadText(r.growth)) << "</td>";
    if (by_backend)
      o << "<td>" << (eigen_total > 0 ? Fixed(eigen_total / r.seconds.at("iteration_seconds")) + "×" : "")
        << "</td><td>" << Fixed(linear_algebra(r), 1) << "</td><td>"
        << (eigen_la > 0 ? Fixed(eigen_la / linear_algebra(r)) + "×" : "") << "</td>";
    o << "</tr>\n";
  }
  o << "</table><p>model includes cv; planning = weights (building the pseudo-MDP, where a "
       "kernel model solves its system for every support state and action) + solve (policy "
       "iteration). The runs ran one after another on a shared machine: compare stages that do "
       "not depend on the model (collect, evaluate) to see how much the load moved.";
  if (by_backend)
    o << " The runs differ by backend alone. Exact backends (eigen, lapack, schur) solve the "
         "same system; cholmod (tapered kernel) and incomplete_cholesky (low rank) are "
         "approximations, so their returns may differ beyond seed noise.";
  o << "</p>\n";
  return o.str();
}

}  // namespace cmerl
