#include "pipelines/reproduce/experiment.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "backends/base/one_line.h"
#include "data/atomic_file.h"
#include "pipelines/run/data_root.h"

namespace cmerl {

namespace fs = std::filesystem;

std::string ExperimentsDir() {
  if (const char* env = std::getenv("CMERL_EXPERIMENTS")) return env;
  return DataRoot() + "/pipelines/experiments";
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

// One entry `name: {seeds, iterations}` of a profiles map; both at least 1.
bool ReadProfile(const std::pair<YAML::Node, YAML::Node>& entry, const std::string& where,
                 std::map<std::string, Profile>* profiles, std::string* error) {
  const std::string name = entry.first.as<std::string>();
  const Profile p{entry.second["seeds"].as<int>(), entry.second["iterations"].as<int>()};
  if (p.seeds < 1 || p.iterations < 1) {
    *error = where + ": profile " + name + " needs seeds >= 1 and iterations >= 1, got " +
             std::to_string(p.seeds) + " and " + std::to_string(p.iterations);
    return false;
  }
  (*profiles)[name] = p;
  return true;
}

bool ParseExperiment(const fs::path& path, Experiment* e, std::string* error) {
  YAML::Node root;
  try {
    e->source = ReadFileText(path);  // an unreadable file fails in the parse below
    root = YAML::Load(e->source);
    e->id = root["id"].as<std::string>();
    e->title = root["title"].as<std::string>();
    e->thesis_figure = root["thesis_figure"].as<std::string>();
    e->caption = root["caption"].as<std::string>("");
    e->reference_return = root["reference_return"].as<double>();
    if (root["reference_grid_points"]) e->reference_grid_points = root["reference_grid_points"].as<int>();
    e->layout = root["layout"].as<std::string>("figure");
    if (e->layout != "figure" && e->layout != "table" && e->layout != "grid") {
      *error = path.string() + ": layout must be figure, table or grid, got '" + e->layout + "'";
      return false;
    }
    for (const auto& t : root["grid_rows"]) e->grid_rows.push_back(t.as<std::string>());
    for (const auto& t : root["grid_columns"]) e->grid_columns.push_back(t.as<std::string>());
    e->panel_c = root["panel_c"].as<std::string>("model_seconds");
    e->comparison = root["comparison"].as<bool>(false);
    if (e->panel_c != "model_seconds" && e->panel_c != "support_size") {
      *error = path.string() + ": panel_c must be model_seconds or support_size, got '" +
               e->panel_c + "'";
      return false;
    }
    e->base = root["base"];
    for (const auto& r : root["runs"]) {
      ExperimentRun run;
      run.name = r["name"].as<std::string>();
      run.label = r["label"].as<std::string>(run.name);
      run.claim = r["claim"].as<std::string>("");
      if (r["config"]) run.config = r["config"];
      if (r["same_as"]) {
        const std::string ref = r["same_as"].as<std::string>();
        const size_t slash = ref.find('/');
        if (slash == std::string::npos || slash == 0 || slash + 1 == ref.size() || r["config"]) {
          *error = path.string() + ": run " + run.name +
                   ": same_as takes <experiment>/<run>, and no config of its own";
          return false;
        }
        run.same_as_experiment = ref.substr(0, slash);
        run.same_as_run = ref.substr(slash + 1);
      }
      if (r["panel"]) {
        run.panel_row = r["panel"][0].as<int>();
        run.panel_column = r["panel"][1].as<int>();
      }
      run.colour = r["colour"].as<int>(0);
      run.dashed = r["dashed"].as<bool>(false);
      if (e->layout == "grid" &&
          (e->grid_rows.empty() || e->grid_columns.empty() || run.panel_row < 0 ||
           run.panel_column < 0 || run.panel_row >= static_cast<int>(e->grid_rows.size()) ||
           run.panel_column >= static_cast<int>(e->grid_columns.size()))) {
        *error = path.string() + ": run " + run.name +
                 ": a grid layout needs grid_rows, grid_columns and a panel [row, column] "
                 "inside them";
        return false;
      }
      for (const auto& p : r["profiles"])
        if (!ReadProfile(p, path.string() + ": run " + run.name, &run.profiles, error))
          return false;
      e->runs.push_back(run);
    }
    for (const auto& p : root["profiles"])
      if (!ReadProfile(p, path.string(), &e->profiles, error)) return false;
  } catch (const YAML::Exception& ex) {
    *error = path.string() + ": " + OneLine(ex.what());
    return false;
  }
  if (e->runs.empty()) {
    *error = path.string() + ": no runs";
    return false;
  }
  return true;
}

// A same_as run takes the other run's whole config (over that experiment's base) and its
// seeds and iterations in every profile that experiment has.
bool ResolveSameAs(std::vector<Experiment>* experiments, std::string* error) {
  for (auto& e : *experiments)
    for (auto& run : e.runs) {
      if (run.same_as_experiment.empty()) continue;
      const Experiment* other = nullptr;
      const ExperimentRun* ref =
          FindRun(*experiments, run.same_as_experiment, run.same_as_run, &other);
      if (!ref || !ref->same_as_experiment.empty()) {
        *error = e.id + ": run " + run.name + ": same_as " + run.same_as_experiment + "/" +
                 run.same_as_run + (ref ? " is itself a same_as run" : " does not exist");
        return false;
      }
      run.config = Merge(other->base, ref->config);
      for (const auto& [profile, p] : other->profiles)
        run.profiles[profile] = RunProfile(*other, *ref, profile);
    }
  return true;
}

}  // namespace

bool LoadExperiments(const std::string& dir, std::vector<Experiment>* out, std::string* error) {
  // Every .yaml below `dir` (thesis/: one per thesis figure; studies/: investigations), except
  // examples/, which holds run configs for `cmerl run`, not experiments.
  std::vector<fs::path> files;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    if (it->is_directory() && it->path().filename() == "examples") it.disable_recursion_pending();
    else if (it->path().extension() == ".yaml") files.push_back(it->path());
  }
  if (ec) {
    *error = "cannot read experiments directory " + dir;
    return false;
  }
  // By file name, whatever the folder: the DAG's order (and so --shard's split) follows it.
  std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) {
    return a.filename() != b.filename() ? a.filename() < b.filename() : a < b;
  });
  out->clear();
  std::set<std::string> ids;
  for (const auto& f : files) {
    Experiment e;
    if (!ParseExperiment(f, &e, error)) {
      *error = OneLine(*error);  // messages quote keys and values of the file
      return false;
    }
    if (!ids.insert(e.id).second) {
      *error = OneLine(f.string() + ": experiment id '" + e.id + "' is defined twice");
      return false;
    }
    out->push_back(std::move(e));
  }
  if (ResolveSameAs(out, error)) return true;
  *error = OneLine(*error);
  return false;
}

const ExperimentRun* FindRun(const std::vector<Experiment>& experiments, const std::string& id,
                             const std::string& run_name, const Experiment** experiment) {
  for (const auto& e : experiments) {
    if (e.id != id) continue;
    for (const auto& r : e.runs)
      if (r.name == run_name) {
        if (experiment) *experiment = &e;
        return &r;
      }
  }
  return nullptr;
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

}  // namespace cmerl
