#include "backends/lasso.h"

#include <cmath>

namespace cmerl {

std::unique_ptr<ConstrainedLasso> MakeCoordinateDescentLasso(const LassoOptions& options);
std::unique_ptr<ConstrainedLasso> MakeAdmmLasso(const LassoOptions& options, std::string* error);

std::string ToString(LassoType type) {
  switch (type) {
    case LassoType::kCoordinateDescent: return "coordinate_descent";
    case LassoType::kHomotopy: return "homotopy";
    case LassoType::kAdmm: return "admm";
    case LassoType::kAdmmCeres: return "admm_ceres";
  }
  return "";
}

bool FromString(const std::string& name, LassoType* type) {
  for (LassoType t : {LassoType::kCoordinateDescent, LassoType::kHomotopy, LassoType::kAdmm,
                     LassoType::kAdmmCeres})
    if (name == ToString(t)) {
      *type = t;
      return true;
    }
  return false;
}

std::vector<std::string> LassoNames() {
  std::vector<std::string> names = {"coordinate_descent", "homotopy", "admm"};
  for (const auto& ls : LeastSquaresNames())
    if (ls == "ceres") names.push_back("admm_ceres");
  return names;
}

bool LassoOptions::IsValid(std::string* error) const {
  if (!(tolerance > 0.0 && tolerance < 1.0) || max_iterations < 1 ||
      !(path_ratio > 0.0 && path_ratio < 1.0) || !(path_min_ratio > 0.0 && path_min_ratio < 1.0) ||
      !(admm_rho > 0.0)) {
    *error = "lasso: tolerance and path ratios must lie in (0, 1), max_iterations >= 1, rho > 0";
    return false;
  }
  return true;
}

namespace {

// Both kinds of lasso finish on the support they found (backends/lasso_exact_finish.h).
ParamSpec ExactFinishSpec() {
  return {.name = "exact_finish",
          .kind = ParamKind::kFlag,
          .fallback = {double(LassoOptions().exact_finish)},
          .lower = 0,
          .upper = 1,
          .doc = "finish with the KKT solve on the support and signs found, kept when it is optimal"};
}

}  // namespace

ParamSpecs LassoParamSpecs(LassoType type) {
  const LassoOptions d;
  if (type == LassoType::kCoordinateDescent || type == LassoType::kHomotopy)  // its fallback's
    return {{.name = "tolerance",
             .kind = ParamKind::kNumber,
             .fallback = {d.tolerance},
             .lower = 0,
             .lower_open = true,
             .upper = 1,
             .upper_open = true,
             .doc = "a penalised solve stops when no coordinate moves the objective by more than this "
                    "times 1/2 |y|^2"},
            {.name = "max_iterations",
             .kind = ParamKind::kInteger,
             .fallback = {double(d.max_iterations)},
             .lower = 1,
             .doc = "coordinate sweeps per column at most"},
            {.name = "path_ratio",
             .kind = ParamKind::kNumber,
             .fallback = {d.path_ratio},
             .lower = 0,
             .lower_open = true,
             .upper = 1,
             .upper_open = true,
             .doc = "lambda_{k+1} = path_ratio * lambda_k down the penalised path"},
            {.name = "path_min_ratio",
             .kind = ParamKind::kNumber,
             .fallback = {d.path_min_ratio},
             .lower = 0,
             .lower_open = true,
             .upper = 1,
             .upper_open = true,
             .doc = "the path ends at lambda_max * this (the constraint does not bind there)"},
            ExactFinishSpec()};
  return {{.name = "tolerance",
           .kind = ParamKind::kNumber,
           .fallback = {1e-6},
           .lower = 0,
           .lower_open = true,
           .upper = 1,
           .upper_open = true,
           .doc = "primal and dual residuals at most this (relative, Boyd et al. 2011 §3.3.1)"},
          {.name = "max_iterations",
           .kind = ParamKind::kInteger,
           .fallback = {double(d.max_iterations)},
           .lower = 1,
           .doc = "ADMM iterations at most"},
          {.name = "rho",
           .kind = ParamKind::kNumber,
           .fallback = {d.admm_rho},
           .lower = 0,
           .lower_open = true,
           .doc = "ADMM penalty, in units of the mean squared column norm of X"},
          ExactFinishSpec()};
}

bool ReadLassoOptions(const Params& p, LassoOptions* o, std::string* error) {
  if (!p.Get("tolerance", &o->tolerance, error) ||
      !p.Get("max_iterations", &o->max_iterations, error) ||
      !p.Get("path_ratio", &o->path_ratio, error) ||
      !p.Get("path_min_ratio", &o->path_min_ratio, error) || !p.Get("rho", &o->admm_rho, error) ||
      !p.Get("exact_finish", &o->exact_finish, error))
    return false;
  return o->IsValid(error);
}

std::unique_ptr<ConstrainedLasso> CreateConstrainedLasso(const LassoOptions& options,
                                                         std::string* error) {
  if (!options.IsValid(error)) return nullptr;
  if (options.type == LassoType::kCoordinateDescent || options.type == LassoType::kHomotopy)
    return MakeCoordinateDescentLasso(options);
  return MakeAdmmLasso(options, error);
}

}  // namespace cmerl
