#include "algorithms/common/kernel_config.h"

#include "backends/kernel.h"

namespace cmerl {

bool KernelConfig::IsValid(int state_dim, int action_dim, std::string* error) const {
  if (state_action_scaling.size() != state_dim + action_dim) {
    *error = "state_action_scaling must have " + std::to_string(state_dim + action_dim) +
             " entries (state then action)";
    return false;
  }
  if (state_scaling.size() != state_dim) {
    *error = "state_scaling must have " + std::to_string(state_dim) + " entries";
    return false;
  }
  if (!GaussianKernel{state_scaling, state_bandwidth}.IsValid(error) ||
      !GaussianKernel{state_action_scaling, 1.0}.IsValid(error))
    return false;
  // Within their bound (>= 0) but meaningless: with every state entry 0, the kernel is 1
  // between any two states, and no model can tell one state from another.
  for (const auto& [key, scaling] :
       {std::pair{"state_scaling", state_scaling.head(state_dim)},
        std::pair{"state_action_scaling", state_action_scaling.head(state_dim)}})
    if ((scaling.array() == 0.0).all()) {
      *error = std::string("kernel.") + key + ": every state entry is 0, so the kernel is 1 "
               "between any two states and cannot tell them apart";
      return false;
    }
  return true;
}

ParamSpecs KernelParamSpecs() {
  return {{.name = "state_action_scaling",
           .kind = ParamKind::kList,
           .required = true,
           .lower = 0,
           .doc = "diag(M_SA) of the state-action kernel: state dimensions, then action dimensions"},
          {.name = "state_scaling",
           .kind = ParamKind::kList,
           .required = true,
           .lower = 0,
           .doc = "diag(M_S) of the state kernel L that embeds successors in the CV loss"},
          {.name = "state_bandwidth",
           .kind = ParamKind::kNumber,
           .fallback = {0.5},
           .lower = 0,
           .lower_open = true,
           .doc = "σ_S of L"}};
}

bool ReadKernelConfig(const Params& p, int state_dim, int action_dim, KernelConfig* out,
                      std::string* error) {
  for (const char* key : {"state_action_scaling", "state_scaling"}) {
    if (!p.Has(key)) {
      *error = std::string("missing key kernel.") + key;
      return false;
    }
  }
  return p.Get("state_action_scaling", &out->state_action_scaling, error) &&
         p.Get("state_scaling", &out->state_scaling, error) &&
         p.Get("state_bandwidth", &out->state_bandwidth, error) &&
         out->IsValid(state_dim, action_dim, error);
}

}  // namespace cmerl
