#include "pipelines/reproduce.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "algorithms/grid_dp.h"
#include "data/mdps/registry.h"
#include "pipelines/config.h"
#include "pipelines/run_loop.h"
#include "pipelines/run_output.h"
#include "reports/report.h"

namespace cmerl {

namespace fs = std::filesystem;

std::string ExperimentsDir() {
  if (const char* env = std::getenv("CMERL_EXPERIMENTS")) return env;
  return std::string(CMERL_SOURCE_DIR) + "/pipelines/experiments";
}

namespace {

// b merged over a (maps recursively, anything else replaced).
YAML::Node Merge(const YAML::Node& a, const YAML::Node& b) {
  if (!b.IsDefined() || b.IsNull()) return YAML::Clone(a);
  if (!a.IsDefined() || !a.IsMap() || !b.IsMap()) return YAML::Clone(b);
  YAML::Node out = YAML::Clone(a);
  for (const auto& kv : b) {
    const std::string key = kv.first.as<std::string>();
    out[key] = Merge(a[key], kv.second);
  }
  return out;
}

bool ParseExperiment(const fs::path& path, Experiment* e, std::string* error) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
    e->id = root["id"].as<std::string>();
    e->title = root["title"].as<std::string>();
    e->thesis_figure = root["thesis_figure"].as<std::string>();
    e->caption = root["caption"].as<std::string>("");
    e->reference_return = root["reference_return"].as<double>();
    if (root["reference_grid_points"]) e->reference_grid_points = root["reference_grid_points"].as<int>();
    e->base = root["base"];
    for (const auto& r : root["runs"]) {
      ExperimentRun run;
      run.name = r["name"].as<std::string>();
      run.label = r["label"].as<std::string>(run.name);
      run.config = r["config"];
      for (const auto& p : r["profiles"])
        run.profiles[p.first.as<std::string>()] = {p.second["seeds"].as<int>(),
                                                   p.second["iterations"].as<int>()};
      e->runs.push_back(run);
    }
    for (const auto& p : root["profiles"])
      e->profiles[p.first.as<std::string>()] = {p.second["seeds"].as<int>(),
                                                p.second["iterations"].as<int>()};
  } catch (const YAML::Exception& ex) {
    *error = path.string() + ": " + ex.what();
    return false;
  }
  if (e->runs.empty()) {
    *error = path.string() + ": no runs";
    return false;
  }
  return true;
}

}  // namespace

bool LoadExperiments(const std::string& dir, std::vector<Experiment>* out, std::string* error) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  if (ec) {
    *error = "cannot read experiments directory " + dir;
    return false;
  }
  std::sort(files.begin(), files.end());
  out->clear();
  for (const auto& f : files) {
    Experiment e;
    if (!ParseExperiment(f, &e, error)) return false;
    out->push_back(std::move(e));
  }
  return true;
}

const Profile& RunProfile(const Experiment& e, const ExperimentRun& run,
                          const std::string& profile) {
  const auto own = run.profiles.find(profile);
  return own != run.profiles.end() ? own->second : e.profiles.at(profile);
}

YAML::Node RunConfigNode(const Experiment& e, const ExperimentRun& run, int seed, int iterations) {
  YAML::Node node = Merge(e.base, run.config);
  node["experiment"] = e.id;
  node["seed"] = seed;
  node["iterations"] = iterations;
  return node;
}

namespace {

struct Job {
  std::string label;
  std::string dir;
  RunConfig config;
};

bool UpToDate(const Job& job) {
  std::ifstream in(fs::path(job.dir) / "manifest.json");
  if (!in) return false;
  try {
    const auto m = nlohmann::json::parse(in);
    return m.at("config_hash") == job.config.hash && m.at("code_version") == CodeVersion();
  } catch (...) {
    return false;
  }
}

std::string Duration(double s) {
  char buf[32];
  if (s < 120) std::snprintf(buf, sizeof buf, "%.0fs", s);
  else std::snprintf(buf, sizeof buf, "%.1fmin", s / 60);
  return buf;
}

bool WriteExperimentJson(const Experiment& e, const std::string& profile, const fs::path& dir,
                         std::string* error) {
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
  nlohmann::ordered_json j;
  j["id"] = e.id;
  j["title"] = e.title;
  j["thesis_figure"] = e.thesis_figure;
  j["caption"] = e.caption;
  j["profile"] = profile;
  j["mdp"] = probe.mdp;
  j["reference_return"] = e.reference_return;
  if (has_optimum) {
    j["optimal_return"] = optimum.start_return;
    j["optimal_return_method"] = "finite-horizon DP, noise off, " + std::to_string(grid.points) +
                                 " points per dimension, horizon " + std::to_string(grid.horizon);
  }
  j["runs"] = nlohmann::json::array();
  for (const auto& r : e.runs) {
    const Profile& p = RunProfile(e, r, profile);
    j["runs"].push_back({{"name", r.name}, {"label", r.label}, {"seeds", p.seeds},
                         {"iterations", p.iterations}});
  }
  fs::create_directories(dir);
  if (has_optimum)
    std::printf("%s: grid-DP optimum of %s from the start state = %.2f (thesis line %.0f)\n",
                e.id.c_str(), probe.mdp.c_str(), optimum.start_return, e.reference_return);
  return WriteFileAtomically((dir / "experiment.json").string(), j.dump(2) + "\n", error);
}

}  // namespace

bool Reproduce(const ReproduceOptions& options, std::string* error) {
  if (options.jobs < 1) {
    *error = "--jobs must be >= 1";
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
  const fs::path root = fs::path(options.results_dir) / options.profile;
  std::vector<Job> jobs;
  std::vector<const Experiment*> selected;
  for (const auto& e : experiments) {
    if (!options.only.empty() &&
        std::find(options.only.begin(), options.only.end(), e.id) == options.only.end())
      continue;
    auto p = e.profiles.find(options.profile);
    if (p == e.profiles.end()) {
      *error = e.id + ": no profile '" + options.profile + "'";
      return false;
    }
    selected.push_back(&e);
    for (const auto& run : e.runs) {
      const Profile& profile = RunProfile(e, run, options.profile);
      for (int seed = 1; seed <= profile.seeds; ++seed) {
        Job job;
        job.label = e.id + " " + run.name + " seed " + std::to_string(seed);
        job.dir = (root / e.id / run.name / ("seed_" + std::to_string(seed))).string();
        if (!ParseRunConfig(RunConfigNode(e, run, seed, profile.iterations), &job.config,
                            error) ||
            !ValidateRunConfig(job.config, error)) {
          *error = e.id + "/" + run.name + ": " + *error;
          return false;
        }
        jobs.push_back(std::move(job));
      }
    }
  }
  for (const Experiment* e : selected)
    if (!WriteExperimentJson(*e, options.profile, root / e->id, error)) return false;

  std::vector<const Job*> todo;
  for (const auto& j : jobs)
    if (!UpToDate(j)) todo.push_back(&j);
  std::printf("reproduce --profile %s: %zu runs, %zu up to date, %zu to run on %d worker(s)\n",
              options.profile.c_str(), jobs.size(), jobs.size() - todo.size(), todo.size(),
              options.jobs);
  std::fflush(stdout);

  const auto start = std::chrono::steady_clock::now();
  std::atomic<size_t> next{0};
  std::atomic<size_t> done{0};
  std::mutex mu;
  std::string first_error;
  const int threads_per_job = std::max(1, omp_get_max_threads() / options.jobs);
  auto worker = [&] {
    omp_set_num_threads(threads_per_job);
    for (size_t i; (i = next++) < todo.size();) {
      const Job& job = *todo[i];
      RunResult result;
      std::string err;
      const bool ok = RunExplorativePseudoPi(job.config, nullptr, &result, &err) &&
                      WriteRunOutputs(job.dir, job.config, result, &err);
      std::lock_guard<std::mutex> lock(mu);
      const size_t n = ++done;
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (!ok) {
        if (first_error.empty()) first_error = job.label + ": " + err;
        std::printf("[%zu/%zu] %s FAILED: %s\n", n, todo.size(), job.label.c_str(), err.c_str());
      } else {
        std::printf("[%zu/%zu] %s: final return %.2f at %d samples; elapsed %s, ETA %s\n", n,
                    todo.size(), job.label.c_str(), result.iterations.back().mean_return,
                    result.iterations.back().samples, Duration(elapsed).c_str(),
                    Duration(elapsed / n * (todo.size() - n)).c_str());
      }
      std::fflush(stdout);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < options.jobs; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (!first_error.empty()) {
    *error = first_error;
    return false;
  }
  if (!BuildReport(root.string(), options.reports_dir, error)) return false;
  std::printf("report: %s/index.html\n", options.reports_dir.c_str());
  return true;
}

}  // namespace cmerl
