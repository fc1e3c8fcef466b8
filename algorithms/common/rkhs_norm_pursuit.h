#pragma once
// Matching pursuit in the RKHS norm (thesis App. A.1.4, Lemma A.4, Alg 24): sparsify a known
// vector-valued function h(·) = Σ_j W_j K(b_j, ·) (W_j ∈ R^p, the rows of W) to
// f(·) = Σ_ℓ w_ℓ K(b_ℓ, ·) over a subset of its own centres, greedily minimising ‖h − f‖²_H.
// It needs no data: with the residue r(x) = h(x) − f(x) kept at the dictionary's centres, the
// next centre maximises ‖r(b)‖² / K(b, b) (eq. A.9), takes w = r(b)/K(b, b) (eq. A.8), and
// every residue loses w K(b, b_j) (Alg 24 line 11). App. A.1.5 applies it to an embedding's
// basis B, with h's values in the incomplete-Cholesky coordinates of the state kernel.
#include <Eigen/Dense>
#include <vector>

namespace cmerl {

struct RkhsNormPursuit {
  std::vector<int> basis;        // centres chosen, in order (indices into h's centres)
  Eigen::MatrixXd weights;       // |basis| × p: w_ℓ as chosen (before any backfit)
  std::vector<double> residual;  // ‖h − f‖²_H after each choice (Alg 24 line 13)
};

// K: the Gram matrix of h's centres (d × d, positive semi-definite); W: h's weights (d × p).
// Stops at max_basis centres or when no centre lowers ‖h − f‖²_H.
RkhsNormPursuit RkhsNormMatchingPursuit(const Eigen::MatrixXd& K, const Eigen::MatrixXd& W,
                                        int max_basis);

}  // namespace cmerl
