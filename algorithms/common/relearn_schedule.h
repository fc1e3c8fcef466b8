#pragma once
// When an incremental kernel model relearns in full (cross-validation and a fresh system)
// instead of growing the previous one (CME-Schur, §3.1.2; FLAM-ADMM's bandwidth, §3.1.3): at
// the fits listed, counted from 1 (the thesis: 1, 2, 5). Config key relearn_at.
#include <algorithm>
#include <vector>

#include "backends/base/param_spec.h"

namespace cmerl {

struct RelearnSchedule {
  std::vector<int> at = {1, 2, 5};
  bool RelearnsAt(int fit) const { return std::find(at.begin(), at.end(), fit) != at.end(); }
};

inline ParamSpec RelearnParamSpec() {
  return {.name = "relearn_at",
          .kind = ParamKind::kList,
          .fallback = {1, 2, 5},
          .lower = 1,
          .doc = "fits (from 1) at which an incremental model relearns with CV instead of growing"};
}

inline bool ReadRelearnSchedule(const Params& p, RelearnSchedule* out, std::string* error) {
  Eigen::VectorXd at =
      Eigen::Map<const Eigen::VectorXi>(out->at.data(), out->at.size()).cast<double>();
  if (!p.Get("relearn_at", &at, error)) return false;
  out->at.assign(at.data(), at.data() + at.size());  // integers: the spec's range and kind
  for (double x : at)
    if (x != static_cast<int>(x)) {
      *error = "model.relearn_at must hold integers";
      return false;
    }
  return true;
}

}  // namespace cmerl
