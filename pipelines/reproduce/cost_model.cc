#include "pipelines/reproduce/cost_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <queue>
#include <sstream>

#include <nlohmann/json.hpp>

#include "pipelines/reproduce/progress.h"
#include "reports/csv_table.h"
#include "reports/number_format.h"

namespace cmerl {

namespace fs = std::filesystem;

namespace {

constexpr double kFitFrom = 400;  // the first iterations are fixed costs, not growth
const char* const kStageNames[] = {"model", "planning", "rest"};

struct Sample {
  double n, seconds[3];
};

PowerLaw Fit(const std::vector<Sample>& samples, int stage) {
  std::vector<double> x, y;
  for (const auto& s : samples)
    if (s.n >= kFitFrom && s.seconds[stage] > 0) {
      x.push_back(std::log(s.n));
      y.push_back(std::log(s.seconds[stage]));
    }
  PowerLaw p;
  p.points = static_cast<int>(x.size());
  if (x.empty()) return p;  // zero seconds (e.g. DQN's planning): c = 0 below
  double mx = 0, my = 0;
  for (size_t i = 0; i < x.size(); ++i) mx += x[i], my += y[i];
  mx /= x.size(), my /= y.size();
  double sxy = 0, sxx = 0;
  for (size_t i = 0; i < x.size(); ++i) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  // One size only: a constant. The exponent is kept in [0, 3]: no stage gets cheaper as the
  // data grow, and none here is worse than cubic, so a slope outside is noise over a short range
  // that extrapolation to the full profile's n would magnify.
  p.b = std::clamp(sxx > 0 ? sxy / sxx : 0.0, 0.0, 3.0);
  p.log_c = my - p.b * mx;
  return p;
}

// The OpenMP threads a run's manifest records (build.openmp_threads), 0 where it says nothing.
int ManifestThreads(const fs::path& manifest) {
  std::ifstream in(manifest);
  const auto j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("build") || !j["build"].is_object())
    return 0;
  return j["build"].value("openmp_threads", 0);
}

}  // namespace

double PowerLaw::At(double n) const { return points == 0 ? 0.0 : std::exp(log_c + b * std::log(n)); }

bool FitCostModel(const std::vector<std::string>& dirs, const std::string& exclude,
                  CostModel* out, std::string* error) {
  *out = CostModel{};
  // Per (algorithm, MDP) the runs' samples, by the OpenMP threads each ran with.
  struct Run {
    std::string dir;
    int threads = 0;
    std::vector<Sample> samples;
  };
  std::map<std::string, std::vector<Run>> found;
  for (const auto& results_dir : dirs) {
    std::error_code ec;
    if (!fs::is_directory(results_dir, ec)) continue;
    for (auto it = fs::recursive_directory_iterator(results_dir, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      const fs::path dir = it->path();
      if (it->path().filename() != "timings.csv" || !fs::exists(dir.parent_path() / "manifest.json"))
        continue;
      std::error_code same_ec;  // apart from the walk's: a failed comparison must not end it
      if (!exclude.empty() && fs::equivalent(dir.parent_path(), exclude, same_ec)) continue;
      CsvTable t;
      std::string ignored;
      if (!CsvTable::Read(dir.string(), &t, &ignored) || t.rows() == 0 || !t.Has("algorithm"))
        continue;
      const std::string key = t.Text("algorithm", 0) + " " + t.Text("mdp", 0);
      Run run{dir.parent_path().string(), ManifestThreads(dir.parent_path() / "manifest.json"), {}};
      for (int r = 0; r < t.rows(); ++r) {
        const double model = t.Number("model_seconds", r), plan = t.Number("planning_seconds", r);
        run.samples.push_back(
            {t.Number("samples", r), {model, plan, t.Number("iteration_seconds", r) - model - plan}});
      }
      found[key].push_back(std::move(run));
    }
    if (ec) {
      *error = "cannot read " + results_dir + ": " + ec.message();
      return false;
    }
  }
  // The plan prices one thread per run: where a pair has runs on one thread, only those are
  // fitted (a run on two threads beside other jobs is neither one core's time nor two's).
  for (const auto& [key, pair_runs] : found) {
    const bool any_one_thread = std::any_of(pair_runs.begin(), pair_runs.end(),
                                            [](const Run& r) { return r.threads == 1; });
    std::vector<Sample> samples;
    for (const Run& r : pair_runs) {
      if (any_one_thread && r.threads != 1) continue;
      samples.insert(samples.end(), r.samples.begin(), r.samples.end());
      out->runs[key].push_back(r.dir);
    }
    for (int stage = 0; stage < 3; ++stage) out->stages[key].push_back(Fit(samples, stage));
  }
  return true;
}

bool PredictRunSeconds(const CostModel& model, const std::string& algorithm,
                       const std::string& mdp, int iterations, int samples_per_iteration,
                       double* seconds, std::array<double, 3>* stages) {
  const auto it = model.stages.find(algorithm + " " + mdp);
  if (it == model.stages.end()) return false;
  std::array<double, 3> by_stage{};
  for (int k = 1; k <= iterations; ++k)
    for (int stage = 0; stage < 3; ++stage)
      by_stage[stage] += it->second[stage].At(static_cast<double>(k) * samples_per_iteration);
  *seconds = by_stage[0] + by_stage[1] + by_stage[2];
  if (stages) *stages = by_stage;
  return true;
}

std::string PlanReport(const std::vector<std::string>& dirs, const std::vector<PlannedRun>& runs,
                       int slots, std::string* error) {
  CostModel model;
  if (!FitCostModel(dirs, "", &model, error)) return "";
  std::string where;
  for (const auto& d : dirs) where += (where.empty() ? "" : " and ") + d;
  struct ExperimentCost {
    int runs = 0, pending = 0;
    double seconds = 0.0, longest = 0.0;
    std::string longest_name;
  };
  std::map<std::string, ExperimentCost> by_experiment;
  struct PairCost {
    int pending = 0;
    std::array<double, 3> seconds{};
  };
  std::map<std::string, PairCost> by_pair;  // "algorithm mdp"
  std::vector<std::string> order, unknown;
  std::vector<double> pending_seconds;
  double total = 0.0;
  for (const auto& r : runs) {
    if (!by_experiment.count(r.experiment)) order.push_back(r.experiment);
    ExperimentCost& e = by_experiment[r.experiment];
    ++e.runs;
    if (r.cached) continue;
    ++e.pending;
    double s = 0.0;
    std::array<double, 3> stages;
    if (!PredictRunSeconds(model, r.algorithm, r.mdp, r.iterations, r.samples_per_iteration, &s,
                           &stages)) {
      unknown.push_back(r.algorithm + " on " + r.mdp);
      continue;
    }
    PairCost& pair = by_pair[r.algorithm + " " + r.mdp];
    ++pair.pending;
    for (int stage = 0; stage < 3; ++stage) pair.seconds[stage] += stages[stage];
    e.seconds += s;
    if (s > e.longest) e.longest = s, e.longest_name = r.name;
    pending_seconds.push_back(s);
    total += s;
  }
  std::ostringstream o;
  o << "cost model: " << model.stages.size() << " (algorithm, MDP) pairs fitted on the runs under "
    << where << "; seconds per stage ≈ c·n^b\n";
  for (const auto& [key, st] : model.stages) {
    o << "  " << key << " (" << model.runs.at(key).size() << " run"
      << (model.runs.at(key).size() > 1 ? "s" : "") << "), exponent b of";
    for (int i = 0; i < 3; ++i)
      o << " " << kStageNames[i] << " " << (st[i].points ? Fixed(st[i].b) : std::string("-"));
    o << "\n";
  }
  char line[256];
  std::snprintf(line, sizeof line, "\n%-26s %6s %8s %12s  %s\n", "experiment", "runs", "pending",
                "core-hours", "longest pending run");
  o << line;
  for (const auto& id : order) {
    const ExperimentCost& e = by_experiment[id];
    std::snprintf(line, sizeof line, "%-26s %6d %8d %12s  %s\n", id.c_str(), e.runs, e.pending,
                  Fixed(e.seconds / 3600.0, 1).c_str(),
                  e.longest > 0 ? (e.longest_name + " " + FormatDuration(e.longest)).c_str() : "");
    o << line;
  }
  // Where the core-hours go: (algorithm, MDP) pairs by their pending total, largest first.
  std::vector<std::pair<double, std::string>> pairs;
  for (const auto& [key, c] : by_pair) pairs.push_back({c.seconds[0] + c.seconds[1] + c.seconds[2], key});
  std::sort(pairs.begin(), pairs.end(), std::greater<>());
  std::snprintf(line, sizeof line, "\n%-36s %7s %10s %10s %10s %10s %6s\n",
                "core-hours by algorithm, MDP and stage", "pending", kStageNames[0],
                kStageNames[1], kStageNames[2], "total", "share");
  o << line;
  for (const auto& [seconds, key] : pairs) {
    const PairCost& c = by_pair[key];
    std::snprintf(line, sizeof line, "%-36s %7d %10s %10s %10s %10s %5s%%\n", key.c_str(),
                  c.pending, Fixed(c.seconds[0] / 3600.0, 1).c_str(),
                  Fixed(c.seconds[1] / 3600.0, 1).c_str(), Fixed(c.seconds[2] / 3600.0, 1).c_str(),
                  Fixed(seconds / 3600.0, 1).c_str(),
                  Fixed(total > 0 ? 100.0 * seconds / total : 0.0, 1).c_str());
    o << line;
  }
  // Longest processing time first onto the least-loaded slot.
  std::sort(pending_seconds.begin(), pending_seconds.end(), std::greater<>());
  std::priority_queue<double, std::vector<double>, std::greater<>> load;
  for (int i = 0; i < std::max(1, slots); ++i) load.push(0.0);
  double wall = 0.0;
  for (double s : pending_seconds) {
    const double t = load.top() + s;
    load.pop();
    load.push(t);
    wall = std::max(wall, t);
  }
  o << "\ntotal: " << Fixed(total / 3600.0, 1) << " core-hours over " << pending_seconds.size()
    << " pending runs (one thread each); on " << std::max(1, slots) << " slot(s), longest first: "
    << FormatDuration(wall) << " of wall time\n";
  if (!unknown.empty()) {
    std::map<std::string, int> count;
    for (const auto& u : unknown) ++count[u];
    o << unknown.size() << " pending runs have no timings to fit here (not counted):";
    for (const auto& [what, c] : count) o << " " << what << " ×" << c << ";";
    o << "\n";
  }
  // Validation: the largest measured run whose (algorithm, MDP) has another run to fit on.
  std::string best_dir, best_key;
  double best_measured = 0.0;
  for (const auto& [key, dirs] : model.runs) {
    if (dirs.size() < 2) continue;
    for (const auto& d : dirs) {
      CsvTable t;
      std::string ignored;
      if (!CsvTable::Read(d + "/timings.csv", &t, &ignored)) continue;
      double measured = 0.0;
      for (int r = 0; r < t.rows(); ++r) measured += t.Number("iteration_seconds", r);
      if (measured > best_measured) best_measured = measured, best_dir = d, best_key = key;
    }
  }
  if (!best_dir.empty()) {
    CostModel without;
    CsvTable t;
    std::string ignored;
    double predicted = 0.0;
    const size_t space = best_key.find(' ');
    if (FitCostModel(dirs, best_dir, &without, error) &&
        CsvTable::Read(best_dir + "/timings.csv", &t, &ignored) &&
        PredictRunSeconds(without, best_key.substr(0, space), best_key.substr(space + 1),
                          t.rows(), t.Count("samples", 0), &predicted))
      o << "validation: " << best_dir << " measured " << Fixed(best_measured, 0)
        << " s; fitted without it, the model predicts " << Fixed(predicted, 0) << " s ("
        << Fixed(predicted / best_measured) << "×)\n";
  }
  return o.str();
}

}  // namespace cmerl
