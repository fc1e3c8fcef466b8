#include "backends/base/param_spec.h"

#include <cmath>

#include "backends/base/backend_names.h"

namespace cmerl {

namespace {

const char* KindName(ParamKind kind) {
  switch (kind) {
    case ParamKind::kNumber:
      return "number";
    case ParamKind::kInteger:
      return "integer";
    case ParamKind::kFlag:
      return "true|false";
    case ParamKind::kList:
      return "list";
  }
  return "?";
}

std::string Values(const std::vector<double>& v) {
  if (v.size() == 1) return FormatNumber(v[0]);
  std::string out = "[";
  for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + FormatNumber(v[i]);
  return out + "]";
}

std::string Range(const ParamSpec& s) {
  const bool lo = std::isfinite(s.lower), hi = std::isfinite(s.upper);
  if (lo && hi)
    return (s.lower_open ? "(" : "[") + FormatNumber(s.lower) + ", " + FormatNumber(s.upper) +
           (s.upper_open ? ")" : "]");
  if (lo) return (s.lower_open ? "> " : ">= ") + FormatNumber(s.lower);
  if (hi) return (s.upper_open ? "< " : "<= ") + FormatNumber(s.upper);
  return "";
}

bool CheckValue(const ParamSpec& s, double x, const std::string& key, std::string* error) {
  auto fail = [&](const std::string& what) {
    *error = key + " must be " + what + ", got " + FormatNumber(x);
    return false;
  };
  if (s.kind == ParamKind::kInteger && (x != std::floor(x) || std::abs(x) > 1e9))
    return fail("an integer");
  if (s.kind == ParamKind::kFlag && x != 0.0 && x != 1.0) return fail("true or false");
  const std::string range =
      (std::isfinite(s.lower) && std::isfinite(s.upper) ? "in " : "") + Range(s);
  if (s.lower_open ? !(x > s.lower) : !(x >= s.lower)) return fail(range);
  if (s.upper_open ? !(x < s.upper) : !(x <= s.upper)) return fail(range);
  return true;
}

}  // namespace

bool ValidateParams(const ParamSpecs& specs, const Params& given, const std::string& section,
                    const std::string& owner, Params* effective, std::string* error) {
  *effective = Params();
  for (const auto& [key, values] : given.values()) {
    const ParamSpec* spec = nullptr;
    for (const auto& s : specs)
      if (s.name == key) spec = &s;
    if (!spec) {
      std::vector<std::string> known;
      for (const auto& s : specs) known.push_back(s.name);
      *error = "unknown key '" + section + "." + key + "' for " + owner + " (known: " +
               JoinNames(known) + ")";
      return false;
    }
    if (spec->kind != ParamKind::kList && values.size() != 1) {
      *error = section + "." + key + ": expected one " + KindName(spec->kind);
      return false;
    }
    for (double x : values)
      if (!CheckValue(*spec, x, section + "." + key, error)) return false;
  }
  for (const auto& s : specs) {
    if (given.Has(s.name)) {
      effective->Set(s.name, given.values().at(s.name));
    } else if (s.required) {
      *error = "missing key " + section + "." + s.name + " (" + s.doc + ")";
      return false;
    } else if (!s.fallback.empty()) {
      effective->Set(s.name, s.fallback);
    }
  }
  return true;
}

std::string DescribeParams(const ParamSpecs& specs, const std::string& indent) {
  std::string out;
  for (const auto& s : specs) {
    out += indent + s.name + " (" + KindName(s.kind);
    if (s.required)
      out += ", required";
    else if (!s.fallback.empty())
      out += ", default " + Values(s.fallback);
    else
      out += ", no default";
    const std::string range = Range(s);
    if (!range.empty()) out += ", " + range;
    out += "): " + s.doc + "\n";
  }
  return out;
}

}  // namespace cmerl
