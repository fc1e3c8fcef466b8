#pragma once
// A flat bag of named numeric parameters, the common currency between a YAML config (parsed in
// pipelines/) and the option structs of MDPs, models and planners, so that lower layers need
// no YAML. Every read marks the key as used; Unused() names keys nobody read (typos in configs).
#include <Eigen/Dense>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace cmerl {

class Params {
 public:
  void Set(const std::string& key, std::vector<double> values) { values_[key] = std::move(values); }
  void Set(const std::string& key, double value) { values_[key] = {value}; }
  bool Has(const std::string& key) const { return values_.count(key) > 0; }

  // Each getter leaves *out unchanged when the key is absent and returns false with a message
  // when the key is present but has the wrong shape.
  bool Get(const std::string& key, double* out, std::string* error) const;
  bool Get(const std::string& key, int* out, std::string* error) const;
  bool Get(const std::string& key, bool* out, std::string* error) const;
  bool Get(const std::string& key, Eigen::VectorXd* out, std::string* error) const;
  template <int N>
  bool Get(const std::string& key, Eigen::Matrix<double, N, 1>* out, std::string* error) const {
    Eigen::VectorXd v = *out;
    if (!Get(key, &v, error)) return false;
    if (v.size() != N) {
      *error = key + ": expected " + std::to_string(N) + " values";
      return false;
    }
    *out = v;
    return true;
  }

  // Keys never read by a getter, in sorted order.
  std::vector<std::string> Unused() const;
  const std::map<std::string, std::vector<double>>& values() const { return values_; }

 private:
  std::map<std::string, std::vector<double>> values_;
  mutable std::set<std::string> used_;
};

// Returns false with "<context>: unknown parameter 'k'" when `params` holds a key nobody read.
bool CheckAllUsed(const Params& params, const std::string& context, std::string* error);

}  // namespace cmerl

namespace cmerl {
// A number as a user wrote it (%g), for error messages.
std::string FormatNumber(double x);
}  // namespace cmerl
