#include "algorithms/common/cross_validation.h"

#include <numeric>

#include "backends/kernel.h"

namespace cmerl {

Eigen::VectorXd CrossValidationOptions::Bandwidths() const {
  return LogSpaced(bandwidth_min, bandwidth_max, bandwidth_count);
}

Eigen::VectorXd CrossValidationOptions::Lambdas() const {
  return LogSpaced(lambda_min, lambda_max, lambda_count);
}

bool CrossValidationOptions::IsValid(std::string* error) const {
  if (folds < 2) {
    *error = "cv_folds must be >= 2";
    return false;
  }
  if (!(bandwidth_min > 0.0) || !(bandwidth_max >= bandwidth_min) || bandwidth_count < 1 ||
      !(lambda_min > 0.0) || !(lambda_max >= lambda_min) || lambda_count < 1) {
    *error = "cross-validation grids must satisfy 0 < min <= max and count >= 1";
    return false;
  }
  return true;
}

ParamSpecs CrossValidationParamSpecs(bool with_lambda) {
  const CrossValidationOptions d;
  ParamSpecs s = {{.name = "cv_folds",
                   .kind = ParamKind::kInteger,
                   .fallback = {double(d.folds)},
                   .lower = 2,
                   .doc = "cross-validation folds"},
                  {.name = "cv_bandwidth_min",
                   .kind = ParamKind::kNumber,
                   .fallback = {d.bandwidth_min},
                   .lower = 0,
                   .lower_open = true,
                   .doc = "smallest σ_SA of the log-spaced CV grid"},
                  {.name = "cv_bandwidth_max",
                   .kind = ParamKind::kNumber,
                   .fallback = {d.bandwidth_max},
                   .lower = 0,
                   .lower_open = true,
                   .doc = "largest σ_SA of the CV grid"},
                  {.name = "cv_bandwidth_count",
                   .kind = ParamKind::kInteger,
                   .fallback = {double(d.bandwidth_count)},
                   .lower = 1,
                   .doc = "σ_SA values in the CV grid"}};
  if (with_lambda) {
    s.push_back({.name = "cv_lambda_min",
                 .kind = ParamKind::kNumber,
                 .fallback = {d.lambda_min},
                 .lower = 0,
                 .lower_open = true,
                 .doc = "smallest λ of the log-spaced CV grid"});
    s.push_back({.name = "cv_lambda_max",
                 .kind = ParamKind::kNumber,
                 .fallback = {d.lambda_max},
                 .lower = 0,
                 .lower_open = true,
                 .doc = "largest λ of the CV grid"});
    s.push_back({.name = "cv_lambda_count",
                 .kind = ParamKind::kInteger,
                 .fallback = {double(d.lambda_count)},
                 .lower = 1,
                 .doc = "λ values in the CV grid"});
  }
  return s;
}

bool ReadCrossValidationOptions(const Params& p, bool with_lambda, CrossValidationOptions* o,
                                std::string* error) {
  if (!p.Get("cv_folds", &o->folds, error) ||
      !p.Get("cv_bandwidth_min", &o->bandwidth_min, error) ||
      !p.Get("cv_bandwidth_max", &o->bandwidth_max, error) ||
      !p.Get("cv_bandwidth_count", &o->bandwidth_count, error))
    return false;
  if (with_lambda && (!p.Get("cv_lambda_min", &o->lambda_min, error) ||
                      !p.Get("cv_lambda_max", &o->lambda_max, error) ||
                      !p.Get("cv_lambda_count", &o->lambda_count, error)))
    return false;
  return o->IsValid(error);
}

std::vector<int> AssignFolds(int n, int folds, Rng& rng) {
  std::vector<int> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  // Fisher–Yates with our own draws: std::shuffle's algorithm is not pinned by the standard.
  for (int i = n - 1; i > 0; --i) std::swap(perm[i], perm[UniformInt(rng, 0, i)]);
  std::vector<int> fold_of(n);
  for (int i = 0; i < n; ++i) fold_of[perm[i]] = i % folds;
  return fold_of;
}

}  // namespace cmerl
