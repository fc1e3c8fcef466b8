#pragma once
// Model-based approximate policy evaluation for the parametric CME (thesis §4.2.1, Alg 12–14):
// the value v(s) = φ(s)ᵀw of a policy π, from the features Φ (n × m) of the data's states, the
// model's expected next features E[φ(s′) | s_i, π(s_i)] as the rows of P (n × m) and the
// rewards r_i = r(s_i, π(s_i)). With C = Φ − γ_fit P (the Bellman residual r − Cw is linear
// in w):
//   BRM  (eq. 4.12)  w = (CᵀC + λI)⁻¹ Cᵀ r   (minimises the model-based Bellman residual)
//   LSTD (eq. 4.13)  w = (ΦᵀC + λI)⁻¹ Φᵀ r   (its projection onto the span of Φ vanishes)
// The model gives the expectation, so BRM needs no double sampling. λ is chosen by Alg 12:
// folds' held-out mean squared Bellman residual ‖r + γ_fit P w − Φ w‖².
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace cmerl {

enum class ValueFit { kLstd, kBrm };

struct ValueProblem {
  Eigen::MatrixXd features;       // Φ
  Eigen::MatrixXd next_features;  // P
  Eigen::VectorXd rewards;        // r
  double gamma = 0.96;            // γ_fit
};

// Returns false with a one-line message when the system is singular or the result not finite.
bool FitValueWeights(ValueFit method, const ValueProblem& problem, double lambda,
                     Eigen::VectorXd* w, std::string* error);

// Alg 12's held-out loss of each λ (folds from fold_of, values 0 … folds − 1).
bool CrossValidateValueLambda(ValueFit method, const ValueProblem& problem,
                              const Eigen::VectorXd& lambdas, const std::vector<int>& fold_of,
                              int folds, Eigen::VectorXd* losses, std::string* error);

}  // namespace cmerl
