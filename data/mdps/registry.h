#pragma once
// MDPs by name: "mountain_car", "cart_pole", "quad_navigation", "quad_holding".
// Parameters override the options' defaults;
// an unknown name or parameter, or an out-of-range value, is an error with a message.
#include <memory>
#include <string>
#include <vector>

#include "backends/params.h"
#include "data/mdps/mdp.h"

namespace cmerl {

std::vector<std::string> MdpNames();
// Returns nullptr and sets *error on failure.
std::unique_ptr<Mdp> MakeMdp(const std::string& name, bool noise, const Params& params,
                             std::string* error);

}  // namespace cmerl
