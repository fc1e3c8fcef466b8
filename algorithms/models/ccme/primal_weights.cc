#include "algorithms/models/ccme/primal_weights.h"

#include <limits>

namespace cmerl {

bool SolvePrimalWeights(const PrimalProblem& p, double lambda, const std::vector<int>& rows,
                        Eigen::MatrixXd* W, std::string* error) {
  const bool all = rows.empty();
  const Eigen::MatrixXd U = all ? p.features : Eigen::MatrixXd(p.features(rows, Eigen::all));
  const Eigen::MatrixXd T = all ? p.projected : Eigen::MatrixXd(p.projected(Eigen::all, rows));
  const double n = static_cast<double>(U.rows());
  // W (ΥᵀΥ + nλK_BB) = T Υ  ⇔  (ΥᵀΥ + nλK_BB) Wᵀ = Υᵀ Tᵀ (the system is symmetric).
  Eigen::MatrixXd system = Eigen::MatrixXd::Zero(U.cols(), U.cols());
  system.selfadjointView<Eigen::Lower>().rankUpdate(U.transpose());
  system = system.selfadjointView<Eigen::Lower>();
  system += n * lambda * p.basis_gram;
  const Eigen::LLT<Eigen::MatrixXd> llt(system);
  if (llt.info() != Eigen::Success) {
    *error = "ccme: the primal system is not positive definite (lambda " + std::to_string(lambda) +
             ", basis " + std::to_string(U.cols()) + ")";
    return false;
  }
  *W = llt.solve(U.transpose() * T.transpose()).transpose();
  return true;
}

bool CrossValidatePrimalLambda(const PrimalProblem& p, const Eigen::VectorXd& lambdas,
                               const std::vector<int>& fold_of, int folds,
                               Eigen::VectorXd* losses, std::string* error) {
  *losses = Eigen::VectorXd::Zero(lambdas.size());
  const int n = static_cast<int>(fold_of.size());
  for (int f = 0; f < folds; ++f) {
    std::vector<int> tr, te;
    for (int i = 0; i < n; ++i) (fold_of[i] == f ? te : tr).push_back(i);
    if (tr.empty() || te.empty()) continue;
    const Eigen::MatrixXd U_te = p.features(te, Eigen::all);
    const Eigen::MatrixXd cross_te = p.cross(Eigen::all, te);
    for (Eigen::Index l = 0; l < lambdas.size(); ++l) {
      Eigen::MatrixXd W;
      std::string singular;
      if (!SolvePrimalWeights(p, lambdas[l], tr, &W, &singular)) {
        (*losses)[l] = std::numeric_limits<double>::infinity();  // too small a λ for this basis
        continue;
      }
      const Eigen::MatrixXd alpha = W * U_te.transpose();  // m × n_te
      // αᵀ L_CC α with L_CC ≈ R Rᵀ (the ε on its diagonal is below the losses' resolution).
      const Eigen::MatrixXd root = p.factor.triangularView<Eigen::Lower>().transpose() * alpha;
      (*losses)[l] += root.squaredNorm() - 2.0 * alpha.cwiseProduct(cross_te).sum() +
                      static_cast<double>(te.size());
    }
  }
  *losses /= n;
  if (!(losses->minCoeff() < std::numeric_limits<double>::infinity())) {
    *error = "ccme: the primal system is singular at every lambda of the grid";
    return false;
  }
  return true;
}

}  // namespace cmerl
