#include "algorithms/models/ccme/primal_weights.h"

#include <limits>

namespace cmerl {

namespace {

// W = (Υᵀ Tᵀ)ᵀ (ΥᵀΥ + nλK_BB)⁻¹ from the fold's products ΥᵀΥ (d × d) and ΥᵀTᵀ (d × m).
bool SolveFromProducts(const Eigen::MatrixXd& gram, const Eigen::MatrixXd& cross, double n,
                       double lambda, const Eigen::MatrixXd& basis_gram, Eigen::MatrixXd* W,
                       std::string* error) {
  Eigen::MatrixXd system = gram + n * lambda * basis_gram;
  const Eigen::LLT<Eigen::MatrixXd> llt(system);
  if (llt.info() != Eigen::Success) {
    *error = "ccme: the primal system is not positive definite (lambda " + std::to_string(lambda) +
             ", basis " + std::to_string(gram.cols()) + ")";
    return false;
  }
  *W = llt.solve(cross).transpose();
  return true;
}

Eigen::MatrixXd Gram(const Eigen::MatrixXd& U) {
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(U.cols(), U.cols());
  g.selfadjointView<Eigen::Lower>().rankUpdate(U.transpose());
  return g.selfadjointView<Eigen::Lower>();
}

}  // namespace

bool SolvePrimalWeights(const PrimalProblem& p, double lambda, const std::vector<int>& rows,
                        Eigen::MatrixXd* W, std::string* error) {
  const bool all = rows.empty();
  const Eigen::MatrixXd U = all ? p.features : Eigen::MatrixXd(p.features(rows, Eigen::all));
  const Eigen::MatrixXd T = all ? p.projected : Eigen::MatrixXd(p.projected(Eigen::all, rows));
  // W (ΥᵀΥ + nλK_BB) = T Υ  ⇔  (ΥᵀΥ + nλK_BB) Wᵀ = Υᵀ Tᵀ (the system is symmetric).
  return SolveFromProducts(Gram(U), U.transpose() * T.transpose(), static_cast<double>(U.rows()),
                           lambda, p.basis_gram, W, error);
}

bool CrossValidatePrimalLambda(const PrimalProblem& p, const Eigen::VectorXd& lambdas,
                               const std::vector<int>& fold_of, int folds,
                               Eigen::VectorXd* losses, std::string* error) {
  *losses = Eigen::VectorXd::Zero(lambdas.size());
  const int n = static_cast<int>(fold_of.size());
  // L_CC ≈ R Rᵀ (the ε on its diagonal is below the losses' resolution).
  const Eigen::MatrixXd Lcc = p.factor * p.factor.transpose();
  for (int f = 0; f < folds; ++f) {
    std::vector<int> tr, te;
    for (int i = 0; i < n; ++i) (fold_of[i] == f ? te : tr).push_back(i);
    if (tr.empty() || te.empty()) continue;
    // Everything that depends on n is formed once per fold, not per λ: with α_i = W ψ_i,
    //   Σᵢ αᵢᵀ L_CC αᵢ = ⟨WᵀL_CC W, Υ_teᵀΥ_te⟩,   Σᵢ αᵢᵀ L_Cs′ᵢ = ⟨W, L_CS′_te Υ_te⟩.
    const Eigen::MatrixXd U_tr = p.features(tr, Eigen::all), U_te = p.features(te, Eigen::all);
    const Eigen::MatrixXd gram_tr = Gram(U_tr), gram_te = Gram(U_te);
    const Eigen::MatrixXd cross_tr = U_tr.transpose() * p.projected(Eigen::all, tr).transpose();
    const Eigen::MatrixXd target_te = p.cross(Eigen::all, te) * U_te;  // m × d
    for (Eigen::Index l = 0; l < lambdas.size(); ++l) {
      Eigen::MatrixXd W;
      std::string singular;
      if (!SolveFromProducts(gram_tr, cross_tr, static_cast<double>(tr.size()), lambdas[l],
                             p.basis_gram, &W, &singular)) {
        (*losses)[l] = std::numeric_limits<double>::infinity();  // too small a λ for this basis
        continue;
      }
      const Eigen::MatrixXd spread = W.transpose() * (Lcc * W);  // d × d
      (*losses)[l] += spread.cwiseProduct(gram_te).sum() - 2.0 * W.cwiseProduct(target_te).sum() +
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
