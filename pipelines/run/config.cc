#include "pipelines/run/config.h"

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "backends/base/one_line.h"

namespace cmerl {

bool LoopOptions::IsValid(std::string* error) const {
  if (iterations < 1) {
    *error = "iterations must be >= 1";
    return false;
  }
  if (horizon < 1) {
    *error = "loop.horizon must be >= 1, got " + std::to_string(horizon);
    return false;
  }
  if (!(gamma >= 0.0 && gamma < 1.0)) {
    *error = "loop.gamma must be in [0, 1), got " + FormatNumber(gamma);
    return false;
  }
  if (!(epsilon >= 0.0 && epsilon <= 1.0)) {
    *error = "loop.epsilon must be in [0, 1]";
    return false;
  }
  if (eval_episodes < 1) {
    *error = "loop.eval_episodes must be >= 1";
    return false;
  }
  return true;
}

bool ApplyOverride(const std::string& assignment, YAML::Node* root, std::string* error) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    *error = "--set expects key=value, got '" + assignment + "'";
    return false;
  }
  const std::string key = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  std::vector<std::string> path;
  std::stringstream ss(key);
  for (std::string part; std::getline(ss, part, '.');) path.push_back(part);
  YAML::Node parsed;
  try {
    parsed = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    *error = "--set " + key + ": cannot parse value '" + value + "'";
    return false;
  }
  // yaml-cpp nodes are handles: walk by reassigning copies of child handles.
  std::vector<YAML::Node> chain{*root};
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    YAML::Node child = chain.back()[path[i]];
    if (!child.IsDefined() || child.IsNull()) {
      chain.back()[path[i]] = YAML::Node(YAML::NodeType::Map);
      child = chain.back()[path[i]];
    }
    if (!child.IsMap()) {
      *error = "--set " + key + ": '" + path[i] + "' is not a map";
      return false;
    }
    chain.push_back(child);
  }
  chain.back()[path.back()] = parsed;
  return true;
}

bool YamlToParams(const YAML::Node& node, const std::string& where, Params* out,
                  std::string* error) {
  if (!node.IsDefined() || node.IsNull()) return true;
  if (!node.IsMap()) {
    *error = where + " must be a map";
    return false;
  }
  auto scalar = [&](const YAML::Node& n, const std::string& key, double* v) {
    const std::string text = n.as<std::string>();
    if (text == "true" || text == "on") {
      *v = 1.0;
      return true;
    }
    if (text == "false" || text == "off") {
      *v = 0.0;
      return true;
    }
    char* end = nullptr;
    *v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || !std::isfinite(*v)) {
      *error = where + "." + key + ": expected a number, got '" + text + "'";
      return false;
    }
    return true;
  };
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const YAML::Node& v = kv.second;
    std::vector<double> values;
    if (v.IsScalar()) {
      double x;
      if (!scalar(v, key, &x)) return false;
      values.push_back(x);
    } else if (v.IsSequence()) {
      for (const auto& e : v) {
        double x;
        if (!e.IsScalar() || !scalar(e, key, &x)) {
          if (error->empty()) *error = where + "." + key + ": expected a list of numbers";
          return false;
        }
        values.push_back(x);
      }
    } else {
      *error = where + "." + key + ": expected a number or a list of numbers";
      return false;
    }
    out->Set(key, std::move(values));
  }
  return true;
}

namespace {

bool RequireString(const YAML::Node& root, const std::string& key, std::string* out,
                   std::string* error) {
  const YAML::Node n = root[key];
  if (!n.IsDefined() || n.IsNull()) {
    *error = "missing key '" + key + "'";
    return false;
  }
  if (!n.IsScalar()) {
    *error = "'" + key + "' must be a string";
    return false;
  }
  *out = n.as<std::string>();
  return true;
}

bool CheckKeys(const YAML::Node& node, const std::string& where,
               const std::set<std::string>& allowed, std::string* error) {
  if (!node.IsDefined() || node.IsNull()) return true;
  if (!node.IsMap()) {
    *error = where + " must be a map";
    return false;
  }
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (!allowed.count(key)) {
      *error = "unknown key '" + (where.empty() ? "" : where + ".") + key + "'";
      return false;
    }
  }
  return true;
}

// Top level: the run's identity, seed and length.
bool ParseTopLevel(const YAML::Node& root, RunConfig* c, std::string* error) {
  if (!CheckKeys(root, "",
                 {"experiment", "algorithm", "seed", "iterations", "mdp", "kernel", "model", "loop",
                  "planner", "backend", "data", "label"},
                 error))
    return false;
  if (root["experiment"]) c->experiment = root["experiment"].as<std::string>();
  if (!RequireString(root, "algorithm", &c->algorithm, error)) return false;
  Params top;
  YAML::Node scalars(YAML::NodeType::Map);
  for (const char* k : {"seed", "iterations"})
    if (root[k]) scalars[k] = root[k];
  if (!YamlToParams(scalars, "config", &top, error)) return false;
  double seed = 1.0;
  if (!top.Get("seed", &seed, error) || !top.Get("iterations", &c->loop.iterations, error))
    return false;
  // Up to 2^53, where doubles stop holding every integer (and far below the uint64 range, whose
  // overflow in the conversion would be undefined).
  if (!(seed >= 0 && seed <= 9007199254740992.0) || seed != std::floor(seed)) {
    *error = "seed must be a non-negative integer up to 2^53, got " + FormatNumber(seed);
    return false;
  }
  c->seed = static_cast<std::uint64_t>(seed);
  return true;
}

// mdp: {name, noise, the MDP's own parameters}.
bool ParseMdpSection(const YAML::Node& root, RunConfig* c, std::string* error) {
  const YAML::Node mdp = root["mdp"];
  if (!mdp.IsDefined() || !mdp.IsMap()) {
    *error = "missing key 'mdp' (a map with at least 'name')";
    return false;
  }
  if (!RequireString(mdp, "name", &c->mdp, error)) {
    *error = "missing key 'mdp.name'";
    return false;
  }
  Params mdp_params;
  YAML::Node rest = YAML::Clone(mdp);
  rest.remove("name");
  if (!YamlToParams(rest, "mdp", &mdp_params, error)) return false;
  if (mdp_params.Has("noise") && !mdp_params.Get("noise", &c->noise, error)) return false;
  for (const auto& [k, v] : mdp_params.values())  // the MDP's own, without the noise switch
    if (k != "noise") c->mdp_params.Set(k, v);
  return true;
}

// kernel:, model:, backend: and data:, each kept apart (the learner checks each against its
// own declaration).
bool ParseLearnerSections(const YAML::Node& root, RunConfig* c, std::string* error) {
  if (!YamlToParams(root["kernel"], "kernel", &c->kernel_params, error) ||
      !YamlToParams(root["model"], "model", &c->model_params, error))
    return false;
  // `backend: NAME` or `backend: {name: NAME, option: value...}`.
  if (root["backend"] && root["backend"].IsMap()) {
    if (!RequireString(root["backend"], "name", &c->backend, error)) {
      *error = "missing key 'backend.name'";
      return false;
    }
    YAML::Node options = YAML::Clone(root["backend"]);
    options.remove("name");
    if (!YamlToParams(options, "backend", &c->backend_params, error)) return false;
  } else if (root["backend"]) {
    c->backend = root["backend"].as<std::string>();
  }
  if (!CheckKeys(root["data"], "data", {"initial"}, error)) return false;
  if (root["data"] && root["data"]["initial"])
    c->initial_data = root["data"]["initial"].as<std::string>();
  return true;
}

bool ParseLoopSection(const YAML::Node& root, RunConfig* c, std::string* error) {
  if (!CheckKeys(root["loop"], "loop", {"horizon", "gamma", "epsilon", "eval_episodes"}, error))
    return false;
  Params loop;
  return YamlToParams(root["loop"], "loop", &loop, error) &&
         loop.Get("horizon", &c->loop.horizon, error) &&
         loop.Get("gamma", &c->loop.gamma, error) &&
         loop.Get("epsilon", &c->loop.epsilon, error) &&
         loop.Get("eval_episodes", &c->loop.eval_episodes, error) && c->loop.IsValid(error);
}

bool ParsePlannerSection(const YAML::Node& root, RunConfig* c, std::string* error) {
  const YAML::Node planner = root["planner"];
  if (!CheckKeys(planner, "planner",
                 {"evaluation", "improvements", "sweeps", "tolerance", "max_sweeps", "warm_start"},
                 error))
    return false;
  if (planner && planner["evaluation"]) {
    const std::string mode = planner["evaluation"].as<std::string>();
    if (!FromString(mode, &c->planner.evaluation.mode)) {
      *error = "planner.evaluation must be sweeps, tolerance, direct, krylov or auto, got '" + mode + "'";
      return false;
    }
  }
  Params plan;
  YAML::Node rest = planner ? YAML::Clone(planner) : YAML::Node(YAML::NodeType::Map);
  rest.remove("evaluation");
  return YamlToParams(rest, "planner", &plan, error) &&
         plan.Get("improvements", &c->planner.max_improvements, error) &&
         plan.Get("sweeps", &c->planner.evaluation.sweeps, error) &&
         plan.Get("tolerance", &c->planner.evaluation.tolerance, error) &&
         plan.Get("max_sweeps", &c->planner.evaluation.max_sweeps, error) &&
         plan.Get("warm_start", &c->planner.warm_start, error) && c->planner.IsValid(error);
}

}  // namespace

bool ParseRunConfig(const YAML::Node& root, RunConfig* out, std::string* error) {
  error->clear();
  if (!root.IsMap()) {
    *error = "config must be a YAML map";
    return false;
  }
  RunConfig c;
  if (!ParseTopLevel(root, &c, error) || !ParseMdpSection(root, &c, error) ||
      !ParseLearnerSections(root, &c, error) || !ParseLoopSection(root, &c, error) ||
      !ParsePlannerSection(root, &c, error)) {
    *error = OneLine(*error);  // messages quote keys and values of the input
    return false;
  }
  YAML::Emitter emitter;
  emitter << root;
  c.canonical_yaml = std::string(emitter.c_str()) + "\n";
  c.hash = Fnv1aHex(c.canonical_yaml);
  *out = std::move(c);
  return true;
}

bool LoadRunConfig(const std::string& path, const std::vector<std::string>& overrides,
                   RunConfig* out, std::string* error) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    *error = "cannot read config " + path;
    return false;
  } catch (const YAML::Exception& e) {
    *error = path + ": malformed YAML at line " + std::to_string(e.mark.line + 1) + ": " +
             OneLine(e.msg);
    return false;
  }
  for (const auto& o : overrides)
    if (!ApplyOverride(o, &root, error)) {
      *error = OneLine(*error);
      return false;
    }
  try {
    if (!ParseRunConfig(root, out, error)) {
      *error = path + ": " + *error;
      return false;
    }
  } catch (const YAML::Exception& e) {
    *error = path + ": " + OneLine(e.msg);
    return false;
  }
  return true;
}

}  // namespace cmerl
