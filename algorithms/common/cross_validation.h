#pragma once
// The thesis's cross-validation of kernel models (§3.1.3): 5 folds over log-spaced grids of the
// state-action bandwidth σ_SA (2^linspace(log₂ 0.01, log₂ 25, 10)) and, for the CME family, of
// λ (2^linspace(log₂ 1e-7, log₂ 1000, 20)). Config keys cv_folds, cv_bandwidth_{min,max,count},
// cv_lambda_{min,max,count}.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "backends/base/param_spec.h"
#include "backends/base/random.h"

namespace cmerl {

struct CrossValidationOptions {
  int folds = 5;
  double bandwidth_min = 0.01, bandwidth_max = 25.0;
  int bandwidth_count = 10;
  double lambda_min = 1e-7, lambda_max = 1000.0;  // models with a λ only
  int lambda_count = 20;
  Eigen::VectorXd Bandwidths() const;
  Eigen::VectorXd Lambdas() const;
  bool IsValid(std::string* error) const;
};

// The keys above (with_lambda: the λ grid's too), their defaults those of the struct.
ParamSpecs CrossValidationParamSpecs(bool with_lambda);
bool ReadCrossValidationOptions(const Params& params, bool with_lambda, CrossValidationOptions* out,
                                std::string* error);

// Assigns each of n points to one of `folds` folds from a seeded shuffle (sizes differ by ≤ 1).
std::vector<int> AssignFolds(int n, int folds, Rng& rng);

}  // namespace cmerl
