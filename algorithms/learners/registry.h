#pragma once
// Learners by name ("ks", "cme_schur_l1proj", ...): one registry line each (registry.cc). Each
// line declares its model: parameters (backends/base/param_spec.h); the kernel: and backend:
// sections have their own declarations, and no key of one section reaches another's code.
#include <memory>
#include <string>
#include <vector>

#include "algorithms/learners/learner.h"
#include "algorithms/models/transition_model.h"
#include "algorithms/planning/finite_mdp.h"
#include "backends/base/param_spec.h"
#include "data/mdps/mdp.h"

namespace cmerl {

// A run config's sections as the learner sees them (pipelines/run/config.h parses them).
struct LearnerSettings {
  Params kernel;                   // kernel: the kernels' scalings and σ_S
  Params model;                    // model: the algorithm's own parameters
  std::string backend;             // backend: its name ("" = the algorithm's default)
  Params backend_options;          // backend: {name: …, options}
  double gamma = 0.99;             // the loop's discount, which planners plan with
  PolicyIterationOptions planner;  // planner: (learners that solve a pseudo-MDP)
};

// What a learner runs with, defaults filled in: for the manifest.
struct EffectiveParameters {
  Params kernel, model, backend_options;
  std::string backend;
};

struct AlgorithmInfo {
  std::string name, description;
  ParamSpecs model;      // its model: section
  std::string backends;  // "" when it solves no system, else the names it accepts
  // A transition model planned as a pseudo-MDP (Learner::PseudoMdpPlan is set after Update),
  // rather than a learner of another shape (PCME, DQN).
  bool plans_pseudo_mdp = false;
  // The conformance suite's settings for a quick run on a small dataset (the registry line's).
  void (*conformance)(const Mdp& mdp, Params* model) = nullptr;
};
std::vector<AlgorithmInfo> Algorithms();
std::vector<std::string> AlgorithmNames();
// The registry's entry for `name`; false when there is none.
bool FindAlgorithm(const std::string& name, AlgorithmInfo* out);

// Builds the learner after checking every section against its declaration. Returns nullptr
// with a one-line *error for an unknown name, an unknown, missing or ill-typed key, or an
// out-of-range value. `effective` (optional) receives the parameters in use.
std::unique_ptr<Learner> MakeLearner(const std::string& name, const Mdp& mdp,
                                     const LearnerSettings& settings,
                                     EffectiveParameters* effective, std::string* error);

// The transition model alone (a learner planned as a pseudo-MDP), for users who fit and query
// models themselves (the Python module). Learners of another shape (PCME, DQN) are an error.
std::unique_ptr<TransitionModel> MakeTransitionModel(const std::string& name, const Mdp& mdp,
                                                     const LearnerSettings& settings,
                                                     EffectiveParameters* effective,
                                                     std::string* error);

}  // namespace cmerl
