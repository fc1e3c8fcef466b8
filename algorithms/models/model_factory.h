#pragma once
// What a registry line (algorithms/learners/registry.cc) hands a transition model's factory:
// the kernel: and model: sections already checked against their declarations (defaults filled
// in), and the backend: section as written, which the model family checks itself because only
// it knows its backends. Each family's folder defines its factory with this signature.
#include <memory>
#include <string>

#include "algorithms/models/transition_model.h"
#include "backends/base/params.h"
#include "data/mdps/mdp.h"

namespace cmerl {

struct ModelInputs {
  const std::string& name;  // the registry name, e.g. "cme_schur_l1proj"
  const Mdp& mdp;
  const Params& kernel;               // validated kernel: section
  const Params& model;                // validated model: section
  const std::string& backend;         // backend: name as written ("" = the family's default)
  const Params& backend_options;      // backend: options as written
  std::string* effective_backend;     // out: the backend in use ("none" if no system)
  Params* effective_backend_options;  // out: its options, defaults filled in
};

using ModelFactory = std::unique_ptr<TransitionModel> (*)(const ModelInputs&, std::string*);

}  // namespace cmerl
