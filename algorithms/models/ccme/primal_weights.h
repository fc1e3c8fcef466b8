#pragma once
// The sparse CME regressor in the primal (thesis Lemma 6, Alg 21): with compression set C,
// state-action basis B, training pairs Z and successors S′ (n of them),
//   W = (L_CC + εI)⁻¹ L_CS′ Υ_ZB (Υ_ZBᵀ Υ_ZB + nλ K_BB)⁻¹        (m × d),
// so that α(s, a) = W ψ_B(s, a) weighs the successor features of C. `projected` is the first
// factor T = (L_CC + εI)⁻¹ L_CS′ (m × n), shared by every λ and fold. λ is chosen (Alg 21) by
// the held-out RKHS loss over the folds,
//   Σᵢ ‖Σⱼ αⱼ φ(cⱼ) − φ(s′ᵢ)‖² = Σᵢ αᵢᵀ L_CC αᵢ − 2 αᵢᵀ L_Cs′ᵢ + L(s′ᵢ, s′ᵢ).
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace cmerl {

struct PrimalProblem {
  Eigen::MatrixXd projected;   // T = (L_CC + εI)⁻¹ L_CS′, m × n
  Eigen::MatrixXd cross;       // L_CS′, m × n
  Eigen::MatrixXd factor;      // lower R, R Rᵀ = L_CC + εI (m × m)
  Eigen::MatrixXd features;    // Υ_ZB, n × d
  Eigen::MatrixXd basis_gram;  // K_BB, d × d
};

// W for ridge κ = n_rows · λ over the rows `rows` of the problem (all rows when empty).
bool SolvePrimalWeights(const PrimalProblem& p, double lambda, const std::vector<int>& rows,
                        Eigen::MatrixXd* W, std::string* error);

// Mean held-out RKHS loss per λ (L(s′, s′) = 1 for the Gaussian kernel), its n-dependent
// products formed once per fold so that each λ costs O(d³ + m²d); +∞ where the system
// is numerically singular in some fold (fails only when every λ is).
bool CrossValidatePrimalLambda(const PrimalProblem& p, const Eigen::VectorXd& lambdas,
                               const std::vector<int>& fold_of, int folds,
                               Eigen::VectorXd* losses, std::string* error);

}  // namespace cmerl
