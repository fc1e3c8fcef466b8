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
  ParamSpecs s = {{"cv_folds",
                   ParamKind::kInteger,
                   {double(d.folds)},
                   2,
                   false,
                   kNoBound,
                   "cross-validation folds"},
                  {"cv_bandwidth_min",
                   ParamKind::kNumber,
                   {d.bandwidth_min},
                   0,
                   true,
                   kNoBound,
                   "smallest σ_SA of the log-spaced CV grid"},
                  {"cv_bandwidth_max",
                   ParamKind::kNumber,
                   {d.bandwidth_max},
                   0,
                   true,
                   kNoBound,
                   "largest σ_SA of the CV grid"},
                  {"cv_bandwidth_count",
                   ParamKind::kInteger,
                   {double(d.bandwidth_count)},
                   1,
                   false,
                   kNoBound,
                   "σ_SA values in the CV grid"}};
  if (with_lambda) {
    s.push_back({"cv_lambda_min",
                 ParamKind::kNumber,
                 {d.lambda_min},
                 0,
                 true,
                 kNoBound,
                 "smallest λ of the log-spaced CV grid"});
    s.push_back({"cv_lambda_max",
                 ParamKind::kNumber,
                 {d.lambda_max},
                 0,
                 true,
                 kNoBound,
                 "largest λ of the CV grid"});
    s.push_back({"cv_lambda_count",
                 ParamKind::kInteger,
                 {double(d.lambda_count)},
                 1,
                 false,
                 kNoBound,
                 "λ values in the CV grid"});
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
