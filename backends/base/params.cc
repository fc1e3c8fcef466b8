#include "backends/base/params.h"

#include <cmath>
#include <cstdio>

namespace cmerl {

namespace {
const std::vector<double>* Find(const std::map<std::string, std::vector<double>>& values,
                                std::set<std::string>& used, const std::string& key) {
  auto it = values.find(key);
  if (it == values.end()) return nullptr;
  used.insert(key);
  return &it->second;
}
}  // namespace

bool Params::Get(const std::string& key, double* out, std::string* error) const {
  const auto* v = Find(values_, used_, key);
  if (!v) return true;
  if (v->size() != 1) {
    *error = key + ": expected one number";
    return false;
  }
  *out = (*v)[0];
  return true;
}

bool Params::Get(const std::string& key, int* out, std::string* error) const {
  double d = *out;
  if (!Get(key, &d, error)) return false;
  if (d != std::floor(d) || std::abs(d) > 1e9) {
    *error = key + ": expected an integer";
    return false;
  }
  *out = static_cast<int>(d);
  return true;
}

bool Params::Get(const std::string& key, bool* out, std::string* error) const {
  double d = *out ? 1.0 : 0.0;
  if (!Get(key, &d, error)) return false;
  if (d != 0.0 && d != 1.0) {
    *error = key + ": expected true or false";
    return false;
  }
  *out = d == 1.0;
  return true;
}

bool Params::Get(const std::string& key, Eigen::VectorXd* out, std::string* error) const {
  const auto* v = Find(values_, used_, key);
  if (!v) return true;
  *out = Eigen::Map<const Eigen::VectorXd>(v->data(), static_cast<Eigen::Index>(v->size()));
  return true;
}

std::vector<std::string> Params::Unused() const {
  std::vector<std::string> out;
  for (const auto& [k, _] : values_)
    if (!used_.count(k)) out.push_back(k);
  return out;
}

bool CheckAllUsed(const Params& params, const std::string& context, std::string* error) {
  const auto unused = params.Unused();
  if (unused.empty()) return true;
  *error = context + ": unknown parameter '" + unused.front() + "'";
  return false;
}

}  // namespace cmerl

namespace cmerl {
std::string FormatNumber(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}
}  // namespace cmerl
