#pragma once
// The L1-constrained least squares (lasso, Tibshirani 1996) of the compressed CME (thesis
// App. C.1): for each column y of Y,
//   minimise_b  ½‖X b − y‖²   subject to  ‖b‖₁ ≤ radius,          X: p × m, columns are atoms.
// CCME solves it for the δ-lossy compression set (Alg 26: y = φ(s′), atoms φ(c)) and for the
// LassoSparse contraction (eq. C.5: y = Φᵀα, atoms the Cholesky features of C), with one
// design and many targets, so Setup() sees X once and Solve() serves any number of columns
// (OpenMP over them). Implementations, by name:
//   coordinate_descent  glmnet-style (Friedman, Hastie & Tibshirani 2010): the penalised lasso
//                       ½‖Xb − y‖² + λ‖b‖₁ by cyclic coordinate descent with warm starts and
//                       active-set sweeps, down a geometric λ path from λ_max = ‖Xᵀy‖∞ until
//                       ‖b(λ)‖₁ crosses the radius, then regula falsi on λ to meet it;
//   homotopy            the lasso path from λ_max by homotopy (LARS with the lasso modification;
//                       Osborne, Presnell & Turlach 2000), exact: one |S| × |S| solve per event
//                       on the path, until ‖b‖₁ meets the radius, then the KKT solve below on
//                       the support it reached. Columns where the path certifies no optimum
//                       (the constraint does not bind, dependent atoms) fall back to
//                       coordinate descent, whose options it takes. On CCME's LassoSparse
//                       problems on the quadrocopter (optima of about 9 of |C| ≈ 110 atoms)
//                       it is about 7x faster, with coordinate descent's bits wherever both
//                       find the same support;
//   admm                the constrained form by ADMM (Boyd et al. 2011, §6.4 with the ℓ1-ball
//                       indicator): its b-step is a ridge least squares solved by the
//                       least-squares backend (backends/least_squares.h, `eigen`: one Cholesky
//                       of XᵀX + ρI), its z-step the Euclidean L1-ball projection
//                       (backends/l1_projection.h);
//   admm_ceres          the same ADMM with the b-step solved by Ceres (`ceres`: DENSE_QR per
//                       column and iteration; slow, there to compare a library solver).
// All return feasible b (‖b‖₁ ≤ radius(1 + 1e-12)). Coordinate descent and ADMM then finish
// exactly by default: where the constraint binds, the support and signs they found give the
// optimum by a KKT solve of size |S| + 1, kept when it satisfies every optimality condition
// (backends/lasso_exact_finish.h).
#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "backends/base/param_spec.h"
#include "backends/least_squares.h"

namespace cmerl {

enum class LassoType { kCoordinateDescent, kHomotopy, kAdmm, kAdmmCeres };
std::string ToString(LassoType type);
bool FromString(const std::string& name, LassoType* type);
std::vector<std::string> LassoNames();  // what is compiled in

struct LassoOptions {
  LassoType type = LassoType::kCoordinateDescent;
  // Coordinate descent: a penalised solve stops when no coordinate moves the objective by more
  // than tolerance·½‖y‖² (glmnet's criterion, whose default is 1e-7; on correlated kernel atoms
  // 1e-8 left the objective 1e-6 relative above the optimum, 1e-12 left 1e-11 at 4x the sweeps).
  // ADMM: primal and dual residuals ≤ tolerance (relative, Boyd et al. §3.3.1).
  double tolerance = 1e-8;
  int max_iterations = 10000;   // sweeps (coordinate descent) or ADMM iterations per column
  double path_ratio = 0.7;      // coordinate descent: λ_{k+1} = ratio · λ_k down the path
  double path_min_ratio = 1e-6;  // ... to λ_max · this; below it the constraint does not bind
  double admm_rho = 1.0;        // ADMM penalty ρ, relative to the mean ‖x_j‖²
  // The KKT solve on the found support (backends/lasso_exact_finish.h): coordinate descent at
  // tolerance 1e-8 was off by up to 2.6e-2 in a coefficient on kernel designs of 200 × 50 atoms.
  bool exact_finish = true;
  bool IsValid(std::string* error) const;
};

// The backend: options of the lasso (`cmerl list backends`).
ParamSpecs LassoParamSpecs(LassoType type);
bool ReadLassoOptions(const Params& params, LassoOptions* out, std::string* error);

struct LassoStats {
  long long iterations = 0;  // coordinate sweeps or ADMM iterations, summed over columns
  int not_converged = 0;     // columns that hit max_iterations
  int not_exact = 0;         // binding columns whose exact finish failed its conditions
};

class ConstrainedLasso {
 public:
  virtual ~ConstrainedLasso() = default;
  virtual LassoType type() const = 0;
  // X: p × m. Fails on non-finite entries (and, for ADMM, a failed b-step factorisation).
  virtual bool Setup(const Eigen::MatrixXd& X, std::string* error) = 0;
  // B (m × q) from Y (p × q). Columns are independent (OpenMP over them).
  virtual bool Solve(const Eigen::MatrixXd& Y, double radius, Eigen::MatrixXd* B,
                     LassoStats* stats, std::string* error) const = 0;
};

// nullptr (and *error) when options are invalid or the type is not compiled in.
std::unique_ptr<ConstrainedLasso> CreateConstrainedLasso(const LassoOptions& options,
                                                         std::string* error);

// The penalised problem ½‖Xb − y‖² + λ‖b‖₁ by coordinate descent from *b (warm start), to the
// tolerance above: the building block of the constrained solver, exposed for tests of the
// constrained ↔ penalised correspondence. Returns the sweeps run (max_sweeps if it stopped).
int PenalisedLassoCoordinateDescent(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                                    double lambda, double tolerance, int max_sweeps,
                                    Eigen::VectorXd* b);

}  // namespace cmerl
