#pragma once
// The kernels every non-parametric model here shares (thesis §3.1.3): the scaling M_SA of the
// state-action kernel (its bandwidth σ_SA is the model's, usually cross-validated) and the
// state kernel L (M_S, σ_S) that embeds successors in the cross-validation loss. Config keys:
// kernel.state_action_scaling (state dims, then action dims), kernel.state_scaling,
// kernel.state_bandwidth.
#include <Eigen/Dense>
#include <string>

#include "backends/base/param_spec.h"

namespace cmerl {

struct KernelConfig {
  Eigen::VectorXd state_action_scaling;  // diag(M_SA)
  Eigen::VectorXd state_scaling;         // diag(M_S)
  double state_bandwidth = 0.5;          // σ_S
  bool IsValid(int state_dim, int action_dim, std::string* error) const;
};

// The kernel: section's parameters.
ParamSpecs KernelParamSpecs();

// Reads the three keys (the scalings are required) and validates them against the dimensions.
bool ReadKernelConfig(const Params& params, int state_dim, int action_dim, KernelConfig* out,
                      std::string* error);

}  // namespace cmerl
