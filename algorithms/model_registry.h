#pragma once
// Transition models by name ("ks", "kbrl", "cme", ...): one registry line per model.
#include <memory>
#include <string>
#include <vector>

#include "algorithms/transition_model.h"
#include "backends/params.h"
#include "data/mdps/mdp.h"

namespace cmerl {

struct AlgorithmInfo {
  std::string name, description;
};
std::vector<AlgorithmInfo> Algorithms();
std::vector<std::string> AlgorithmNames();

// `params` holds the kernel's and the model's parameters; `backend` names the linear-algebra
// backend (`cmerl list backends`), empty for the model's default. Returns nullptr and sets
// *error for an unknown name, a missing or unknown parameter, or an out-of-range value.
std::unique_ptr<TransitionModel> MakeModel(const std::string& name, const Mdp& mdp,
                                           const Params& params, const std::string& backend,
                                           std::string* error);

}  // namespace cmerl
