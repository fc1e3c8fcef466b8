#pragma once
// MDPs by name: "mountain_car", "cart_pole", "quad_navigation", "quad_holding". Each declares
// its parameters (MdpParamSpecs): they override the options' defaults, and an unknown name or
// parameter, an ill-typed or out-of-range value, is an error with a one-line message.
#include <memory>
#include <string>
#include <vector>

#include "backends/base/param_spec.h"
#include "backends/base/params.h"
#include "data/mdps/mdp.h"

namespace cmerl {

std::vector<std::string> MdpNames();
// The mdp: keys `name` accepts, with their defaults, ranges and docs; empty for an unknown name.
ParamSpecs MdpParamSpecs(const std::string& name);
// Returns nullptr and sets *error on failure.
std::unique_ptr<Mdp> MakeMdp(const std::string& name, bool noise, const Params& params,
                             std::string* error);

}  // namespace cmerl
