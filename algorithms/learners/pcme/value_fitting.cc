#include "algorithms/learners/pcme/value_fitting.h"

#include <limits>

namespace cmerl {

namespace {

// The normal equations (M + λI) w = b of either method, from rows `rows` of the problem:
// BRM M = CᵀC, b = Cᵀr; LSTD M = ΦᵀC, b = Φᵀr.
struct Normal {
  Eigen::MatrixXd M;
  Eigen::VectorXd b;
};

Normal NormalEquations(ValueFit method, const Eigen::MatrixXd& Phi, const Eigen::MatrixXd& C,
                       const Eigen::VectorXd& r) {
  const Eigen::MatrixXd& left = method == ValueFit::kBrm ? C : Phi;
  return {left.transpose() * C, left.transpose() * r};
}

bool Solve(const Normal& n, double lambda, Eigen::VectorXd* w, std::string* error) {
  Eigen::MatrixXd A = n.M;
  A.diagonal().array() += lambda;
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
  *w = lu.solve(n.b);
  if (!w->allFinite() || !(lu.matrixLU().diagonal().cwiseAbs().minCoeff() > 0.0)) {
    *error = "value fit: singular normal equations (lambda " + std::to_string(lambda) + ")";
    return false;
  }
  return true;
}

}  // namespace

bool FitValueWeights(ValueFit method, const ValueProblem& p, double lambda, Eigen::VectorXd* w,
                     std::string* error) {
  const Eigen::MatrixXd C = p.features - p.gamma * p.next_features;
  return Solve(NormalEquations(method, p.features, C, p.rewards), lambda, w, error);
}

bool CrossValidateValueLambda(ValueFit method, const ValueProblem& p,
                              const Eigen::VectorXd& lambdas, const std::vector<int>& fold_of,
                              int folds, Eigen::VectorXd* losses, std::string* error) {
  const Eigen::MatrixXd C = p.features - p.gamma * p.next_features;
  const Normal all = NormalEquations(method, p.features, C, p.rewards);
  *losses = Eigen::VectorXd::Zero(lambdas.size());
  int used = 0;
  for (int f = 0; f < folds; ++f) {
    std::vector<int> test;
    for (int i = 0; i < static_cast<int>(fold_of.size()); ++i)
      if (fold_of[i] == f) test.push_back(i);
    if (test.empty() || test.size() == fold_of.size()) continue;
    const Eigen::MatrixXd C_test = C(test, Eigen::all);
    const Eigen::VectorXd r_test = p.rewards(test);
    // Training sums = all rows − the held-out fold's.
    const Normal held = NormalEquations(method, p.features(test, Eigen::all), C_test, r_test);
    const Normal train{all.M - held.M, all.b - held.b};
    for (Eigen::Index l = 0; l < lambdas.size(); ++l) {
      Eigen::VectorXd w;
      std::string ignored;
      (*losses)[l] += Solve(train, lambdas[l], &w, &ignored)
                          ? (r_test - C_test * w).squaredNorm() / static_cast<double>(test.size())
                          : std::numeric_limits<double>::infinity();
    }
    ++used;
  }
  if (used == 0) {
    *error = "value fit: cross-validation needs at least two non-empty folds";
    return false;
  }
  *losses /= used;
  return true;
}

}  // namespace cmerl
