#pragma once
// Kernel settings that pass their bounds but leave the model meaningless on the data, checked
// where the data first meet them (the model's fit), not guessed as thresholds in the parser.
//
// A fixed bandwidth that passes its bound (> 0) but leaves an unnormalised Gaussian kernel
// meaningless on the data: when, for every one of the first (up to 200) training points, the
// kernel value at its nearest other distinct point underflows to 0, every off-diagonal entry of
// the Gram matrix is 0, each point only sees itself, and the CME's weights (K + nλI)⁻¹k(s, a)
// vanish at every state between them. Checked where the data first meet the setting (the
// model's fit), not guessed as a threshold in the config's parser. Kernel smoothing needs no
// such check: it weighs relative to the nearest point, and a narrow σ is its nearest-neighbour
// limit.
#include <string>

#include "backends/kernel.h"

namespace cmerl {

// False with one line naming `knob` ("model.bandwidth") and what the value did.
bool CheckBandwidthResolvesData(const RowMatrix& points, const GaussianKernel& kernel,
                                const std::string& knob, std::string* error);

// A fixed ridge regulariser λ that swamps the kernel: the CME's weights (K + nλI)⁻¹k shrink the
// kernel's by at least λ_max(K)/(λ_max(K) + nλ), and for a Gaussian kernel λ_max(K) ≤ trace K = n,
// so with n·λ above 10⁶ times that bound every weight and prediction is below 10⁻⁶ of the
// data's. False with one line naming `knob` ("model.regulariser") and the shrinkage.
bool CheckRegulariserLeavesKernel(int n, double regulariser, const std::string& knob,
                                  std::string* error);

}  // namespace cmerl
