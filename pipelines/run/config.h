#pragma once
// A run's configuration: one YAML file (plus --set overrides) → RunConfig, checked in full before
// anything runs, so a bad config costs one line and no partial results. Example (mountain car):
//
//   experiment: fig3_1          # label copied into results
//   algorithm: ks               # `cmerl list algorithms`
//   seed: 1
//   iterations: 10              # policy iterations K
//   mdp:    {name: mountain_car, noise: true, action_repeat: 5}
//   kernel: {state_scaling: [1, 100], state_action_scaling: [1, 100, 0.04], state_bandwidth: 0.5}
//   model:  {}                  # algorithm parameters (e.g. bandwidth: 0.2 fixes σ_SA, no CV)
//   loop:   {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 20}
//   planner: {evaluation: tolerance, improvements: 10, tolerance: 1.0e-6}
//   backend: lapack             # optional: `cmerl list backends`; default: the model's own
//                               # or {name: cholmod, taper_radius: 3} with backend options
//   data:   {initial: file.csv}  # optional transitions to start from (Dataset CSV)
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "algorithms/planning/finite_mdp.h"
#include "backends/base/params.h"
#include "backends/base/text_hash.h"

namespace cmerl {

// Alg 8's outer loop (thesis §3.1.1).
struct LoopOptions {
  int iterations = 10;     // K
  int horizon = 100;       // H, decisions per trajectory (collection and evaluation)
  double gamma = 0.99;
  double epsilon = 0.3;    // exploration of the second trajectory of each iteration (ν^π)
  int eval_episodes = 20;  // trajectories averaged for the reported return
  bool IsValid(std::string* error) const;
};

struct RunConfig {
  std::string experiment = "adhoc";
  std::string algorithm;
  std::uint64_t seed = 1;
  std::string mdp;
  bool noise = true;
  Params mdp_params;
  Params kernel_params;   // kernel: (each section is checked by its own declaration,
  Params model_params;    // model:   algorithms/learners/registry.h)
  Params backend_params;  // backend: {name: …, options}
  LoopOptions loop;
  PolicyIterationOptions planner;
  std::string backend;  // linear-algebra backend by name; empty: the model's default
  std::string initial_data;  // optional dataset file
  std::string canonical_yaml;  // the effective config, as YAML, for the manifest
  std::string hash;            // FNV-1a 64 of canonical_yaml, hex
};

// Applies `key.path=value` overrides (value parsed as YAML) to a config tree.
bool ApplyOverride(const std::string& assignment, YAML::Node* root, std::string* error);
// Parses and validates; every error message is one line naming the problem.
bool ParseRunConfig(const YAML::Node& root, RunConfig* out, std::string* error);
bool LoadRunConfig(const std::string& path, const std::vector<std::string>& overrides,
                   RunConfig* out, std::string* error);

// Converts a YAML map of numbers, booleans and number lists into Params under a prefix.
bool YamlToParams(const YAML::Node& node, const std::string& where, Params* out,
                  std::string* error);

}  // namespace cmerl
