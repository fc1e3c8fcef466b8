#pragma once
// What a registry line (registry.cc) hands the factory of a learner that is not a transition
// model planned as a pseudo-MDP (PCME, DQN): the kernel: and model: sections already checked
// against their declarations (defaults filled in), the backend: section as written, and the
// loop's discount and planner: settings. Each such learner's folder defines its factory.
#include <memory>
#include <string>

#include "algorithms/learners/learner.h"
#include "algorithms/planning/finite_mdp.h"
#include "backends/base/params.h"
#include "data/mdps/mdp.h"

namespace cmerl {

struct LearnerInputs {
  const std::string& name;
  const Mdp& mdp;
  const Params& kernel;                   // validated kernel: section
  const Params& model;                    // validated model: section
  const std::string& backend;             // backend: name as written ("" = none given)
  double gamma;                           // the loop's discount
  const PolicyIterationOptions& planner;  // planner: (J_imp as max_improvements)
};

using LearnerFactory = std::unique_ptr<Learner> (*)(const LearnerInputs&, std::string*);

}  // namespace cmerl
