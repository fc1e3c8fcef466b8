#pragma once
// Ridge-regularised linear least squares with many independent right-hand sides, the F step of
// FLAM-ADMM (Yao et al. 2014; thesis §2.6.2, §3.1.3):
//   minimise_F  ½‖F A − T‖²_F + ½ ridge ‖F‖²_F,   A: d × N (columns are observations),
//                                                  T: m × N targets, F: m × d.
// Each row of F is an independent problem with the same design, so Setup() sees A once and
// Solve() serves any number of target matrices. Implementations, by name:
//   eigen  the normal equations F (A Aᵀ + ridge I) = T Aᵀ, Cholesky-factored once (Eigen LLT);
//   ceres  each row as a Ceres problem with residuals [Aᵀf − t; √ridge f], solved by Ceres's
//          DENSE_QR linear solver (one Gauss–Newton step is exact for a linear problem).
#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

namespace cmerl {

enum class LeastSquaresType { kEigen, kCeres };
std::string ToString(LeastSquaresType type);
bool FromString(const std::string& name, LeastSquaresType* type);
std::vector<std::string> LeastSquaresNames();  // what is compiled in

class RidgeLeastSquares {
 public:
  virtual ~RidgeLeastSquares() = default;
  virtual bool Setup(const Eigen::MatrixXd& A, double ridge, std::string* error) = 0;
  virtual bool Solve(const Eigen::MatrixXd& T, Eigen::MatrixXd* F, std::string* error) const = 0;
};

// nullptr (and *error) when the type is not compiled in.
std::unique_ptr<RidgeLeastSquares> CreateRidgeLeastSquares(LeastSquaresType type,
                                                           std::string* error);

}  // namespace cmerl
