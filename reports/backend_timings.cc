#include "reports/backend_timings.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "reports/csv_table.h"
#include "reports/statistics.h"

namespace cmerl {

namespace fs = std::filesystem;

namespace {

const char* const kStages[] = {"cv_seconds",      "model_seconds",   "weights_seconds",
                               "solve_seconds",   "planning_seconds", "collect_seconds",
                               "evaluate_seconds", "iteration_seconds"};

struct RunRow {
  std::string label, backend;
  int seeds = 0;
  double samples = 0.0;
  std::map<std::string, double> seconds;  // stage → mean over seeds of the sum over iterations
  std::vector<double> final_returns, mean_returns;
};

std::string F(const char* format, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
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
      row->backend = nlohmann::json::parse(in).value("backend", "?");
    } catch (const std::exception&) {
      continue;
    }
    ++row->seeds;
    for (const char* stage : kStages) {
      double& sum = row->seconds[stage];
      if (timings.Has(stage))  // older timings.csv files have only the three main stages
        for (int r = 0; r < timings.rows(); ++r) sum += timings.Number(stage, r);
    }
    double total = 0.0;
    for (int r = 0; r < results.rows(); ++r) total += results.Number("return", r);
    row->mean_returns.push_back(total / results.rows());
    row->final_returns.push_back(results.Number("return", results.rows() - 1));
    row->samples = results.Number("samples", results.rows() - 1);
  }
  for (auto& [stage, s] : row->seconds) s /= std::max(row->seeds, 1);
  return row->seeds > 0;
}

std::string WithInterval(const std::vector<double>& v) {
  const MeanInterval m = MeanWithTInterval(v);
  if (v.size() < 2) return F("%.2f", m.mean);
  return F("%.2f", m.mean) + " [" + F("%.2f", m.lower) + ", " + F("%.2f", m.upper) + "]";
}

}  // namespace

std::string BackendTimingTable(const std::string& experiment_dir, const nlohmann::json& exp) {
  std::vector<RunRow> rows;
  std::set<std::string> backends;
  for (const auto& run : exp.at("runs")) {
    RunRow row;
    row.label = run.value("label", run.value("name", "?"));
    if (!ReadRun(fs::path(experiment_dir) / run.value("name", ""), run.value("seeds", 20), &row))
      continue;
    backends.insert(row.backend);
    rows.push_back(std::move(row));
  }
  if (backends.size() < 2) return "";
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
  o << "<h3>Seconds per stage by backend (summed over iterations, mean over seeds)</h3>"
       "<table><tr><th>run</th><th>backend</th><th>seeds</th><th>samples</th><th>final return "
       "(95% CI)</th><th>mean return over iterations</th>";
  for (const char* stage : kStages) o << "<th>" << std::string(stage).substr(0, std::string(stage).size() - 8) << "</th>";
  o << "<th>speed-up over eigen (iteration total)</th><th>kernel system (model − cv + weights)"
       "</th><th>its speed-up over eigen</th></tr>\n";
  for (const auto& r : rows) {
    o << "<tr><td>" << r.label << "</td><td>" << r.backend << "</td><td>" << r.seeds << "</td><td>"
      << r.samples << "</td><td>" << WithInterval(r.final_returns) << "</td><td>"
      << WithInterval(r.mean_returns) << "</td>";
    for (const char* stage : kStages) o << "<td>" << F("%.1f", r.seconds.at(stage)) << "</td>";
    o << "<td>" << (eigen_total > 0 ? F("%.2f×", eigen_total / r.seconds.at("iteration_seconds")) : "")
      << "</td><td>" << F("%.1f", linear_algebra(r)) << "</td><td>"
      << (eigen_la > 0 ? F("%.2f×", eigen_la / linear_algebra(r)) : "") << "</td></tr>\n";
  }
  o << "</table><p>model includes cv; the runs ran one after another on a shared machine, so "
       "compare stages that do not depend on the backend (cv, collect, evaluate) to see how much "
       "the load moved; planning = weights (building the pseudo-MDP, where the CME "
       "solves its kernel system for every support state and action) + solve (policy "
       "iteration). Exact backends (eigen, lapack, schur) solve the same system; cholmod "
       "(tapered kernel) and incomplete_cholesky (low rank) are approximations, so their returns "
       "may differ beyond seed noise.</p>\n";
  return o.str();
}

}  // namespace cmerl
