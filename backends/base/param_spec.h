#pragma once
// Declared parameters (in the manner of OpenSpiel's game parameter specification): each model,
// learner section and backend lists its parameters once, with type, default, range and one line
// of documentation. From that list come the checks of a config section (unknown key, type,
// range, missing required key: one line each), the defaults the manifest records, and
// `cmerl list algorithms --verbose`.
#include <limits>
#include <string>
#include <vector>

#include "backends/base/params.h"

namespace cmerl {

enum class ParamKind { kNumber, kInteger, kFlag, kList };
inline constexpr double kNoBound = std::numeric_limits<double>::infinity();

struct ParamSpec {
  std::string name;
  ParamKind kind = ParamKind::kNumber;
  // The default. Empty: none, and an absent key keeps its stated meaning (e.g. `bandwidth`
  // absent: cross-validate) or, with `required`, is an error.
  std::vector<double> fallback{};
  bool required = false;
  double lower = -kNoBound;  // every value ≥ lower …
  bool lower_open = false;   // … or > lower
  double upper = kNoBound;   // every value ≤ upper …
  bool upper_open = false;   // … or < upper
  std::string doc{};
};
// Declared with designated initialisers, e.g.
//   {.name = "bandwidth", .kind = ParamKind::kNumber, .lower = 0, .lower_open = true,
//    .doc = "σ_SA; absent: cross-validated"}
using ParamSpecs = std::vector<ParamSpec>;

// Checks `given` (one config section, named `section` in messages, e.g. "model") against
// `specs` and writes the effective values, defaults filled in, to *effective. `owner` names who
// declared them ("cme_schur"), for the unknown-key message.
bool ValidateParams(const ParamSpecs& specs, const Params& given, const std::string& section,
                    const std::string& owner, Params* effective, std::string* error);

// One line per parameter: name, kind, default, range and doc, indented by `indent`.
std::string DescribeParams(const ParamSpecs& specs, const std::string& indent);

}  // namespace cmerl
