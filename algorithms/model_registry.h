#pragma once
// Transition models by name ("ks", "kbrl", ...): one registry line per model.
#include <memory>
#include <string>
#include <vector>

#include "algorithms/transition_model.h"
#include "backends/params.h"
#include "data/mdps/mdp.h"

namespace cmerl {

std::vector<std::string> AlgorithmNames();
// `params` holds the kernel's and the model's parameters. Returns nullptr and sets *error for
// an unknown name, a missing or unknown parameter, or an out-of-range value.
std::unique_ptr<TransitionModel> MakeModel(const std::string& name, const Mdp& mdp,
                                           const Params& params, std::string* error);

}  // namespace cmerl
