#include "backends/least_squares.h"

#ifdef CMERL_WITH_CERES
#include <ceres/ceres.h>
#endif

namespace cmerl {

std::string ToString(LeastSquaresType type) {
  return type == LeastSquaresType::kEigen ? "eigen" : "ceres";
}

bool FromString(const std::string& name, LeastSquaresType* type) {
  if (name == "eigen") *type = LeastSquaresType::kEigen;
  else if (name == "ceres") *type = LeastSquaresType::kCeres;
  else return false;
  return true;
}

std::vector<std::string> LeastSquaresNames() {
#ifdef CMERL_WITH_CERES
  return {"eigen", "ceres"};
#else
  return {"eigen"};
#endif
}

namespace {

class EigenNormalEquations final : public RidgeLeastSquares {
 public:
  bool Setup(const Eigen::MatrixXd& A, double ridge, std::string* error) override {
    A_ = A;
    Eigen::MatrixXd G = Eigen::MatrixXd::Zero(A.rows(), A.rows());
    G.selfadjointView<Eigen::Lower>().rankUpdate(A);
    G.diagonal().array() += ridge;
    llt_.compute(G);
    if (llt_.info() != Eigen::Success) {
      *error = "least squares: normal equations are not positive definite (ridge too small)";
      return false;
    }
    return true;
  }
  bool Solve(const Eigen::MatrixXd& T, Eigen::MatrixXd* F, std::string*) const override {
    // F G = T Aᵀ  ⇔  G Fᵀ = A Tᵀ.
    *F = llt_.solve(A_ * T.transpose()).transpose();
    return true;
  }

 private:
  Eigen::MatrixXd A_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
};

#ifdef CMERL_WITH_CERES
// r(f) = [Aᵀ f − t; √ridge f], linear in f.
class RowResidual final : public ceres::CostFunction {
 public:
  RowResidual(const Eigen::MatrixXd& A, Eigen::VectorXd t, double ridge)
      : A_(A), t_(std::move(t)), root_ridge_(std::sqrt(ridge)) {
    set_num_residuals(static_cast<int>(A.cols() + A.rows()));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(A.rows()));
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Eigen::Index d = A_.rows(), N = A_.cols();
    Eigen::Map<const Eigen::VectorXd> f(parameters[0], d);
    Eigen::Map<Eigen::VectorXd> r(residuals, N + d);
    r.head(N) = A_.transpose() * f - t_;
    r.tail(d) = root_ridge_ * f;
    if (jacobians && jacobians[0]) {
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J(
          jacobians[0], N + d, d);
      J.topRows(N) = A_.transpose();
      J.bottomRows(d) = root_ridge_ * Eigen::MatrixXd::Identity(d, d);
    }
    return true;
  }

 private:
  const Eigen::MatrixXd& A_;
  Eigen::VectorXd t_;
  double root_ridge_;
};

class CeresLeastSquares final : public RidgeLeastSquares {
 public:
  bool Setup(const Eigen::MatrixXd& A, double ridge, std::string*) override {
    A_ = A;
    ridge_ = ridge;
    return true;
  }
  bool Solve(const Eigen::MatrixXd& T, Eigen::MatrixXd* F, std::string* error) const override {
    F->setZero(T.rows(), A_.rows());
    ceres::Solver::Options options;
    options.linear_solver_type = ceres::DENSE_QR;
    options.max_num_iterations = 5;
    options.function_tolerance = 1e-15;
    options.gradient_tolerance = 1e-15;
    options.parameter_tolerance = 1e-15;
    options.initial_trust_region_radius = 1e16;  // Gauss–Newton: the linear model is exact
    options.num_threads = 1;
    options.logging_type = ceres::SILENT;
    for (Eigen::Index row = 0; row < T.rows(); ++row) {
      Eigen::VectorXd f = Eigen::VectorXd::Zero(A_.rows());
      ceres::Problem problem;
      problem.AddResidualBlock(new RowResidual(A_, T.row(row).transpose(), ridge_), nullptr,
                               f.data());
      ceres::Solver::Summary summary;
      ceres::Solve(options, &problem, &summary);
      if (!summary.IsSolutionUsable()) {
        *error = "ceres least squares: " + summary.message;
        return false;
      }
      F->row(row) = f.transpose();
    }
    return true;
  }

 private:
  Eigen::MatrixXd A_;
  double ridge_ = 0.0;
};
#endif

}  // namespace

std::unique_ptr<RidgeLeastSquares> CreateRidgeLeastSquares(LeastSquaresType type,
                                                           std::string* error) {
  if (type == LeastSquaresType::kEigen) return std::make_unique<EigenNormalEquations>();
#ifdef CMERL_WITH_CERES
  return std::make_unique<CeresLeastSquares>();
#else
  *error = "least-squares backend 'ceres' is not compiled in (configure with -DWITH_CERES=ON)";
  return nullptr;
#endif
}

}  // namespace cmerl
