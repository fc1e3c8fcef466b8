#pragma once
// The exact finish of a constrained lasso solution (backends/lasso.h): an iterative solver
// finds the support S and the signs s; on them the optimum of
//   minimise_b ½‖Xb − y‖²  subject to  ‖b‖₁ ≤ radius
// with the constraint binding solves the KKT system of size |S| + 1
//   G_SS b_S + λ s = c_S,   sᵀ b_S = radius,        G = XᵀX, c = Xᵀy,
// and the problem being convex, b is the optimum when its signs are s, λ ≥ 0, and every
// coordinate off S has |c_j − (Gb)_j| ≤ λ. When the iterative solution's support fails these
// conditions (coordinate descent on strongly correlated atoms can stop with 45 atoms where the
// optimum has 8), the support comes from the lasso path instead: the homotopy from λ_max
// (Osborne, Presnell & Turlach 2000), exact, with one |S| × |S| solve per event on the path.
#include <Eigen/Dense>

namespace cmerl {

// Replaces *b by the exact optimum and returns true when the conditions above hold for it;
// returns false and leaves *b as it was otherwise (a constraint that does not bind, or a
// support whose atoms are linearly dependent).
bool FinishLassoExactly(const Eigen::MatrixXd& G, const Eigen::VectorXd& c, double radius,
                        Eigen::VectorXd* b);

// The optimum by the homotopy alone, from b = 0 (the `homotopy` lasso, backends/lasso.h): true,
// with *b, when the path reaches the radius on linearly independent atoms and its support meets
// the conditions above; false, *b untouched, otherwise. When it finds the support an iterative
// solution has, *b equals FinishLassoExactly's bit for bit.
bool SolveLassoByHomotopy(const Eigen::MatrixXd& G, const Eigen::VectorXd& c, double radius,
                          Eigen::VectorXd* b);

}  // namespace cmerl
