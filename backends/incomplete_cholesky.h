#pragma once
// The `incomplete_cholesky` kernel system: pivoted low-rank Cholesky K ≈ G Gᵀ (Shawe-Taylor &
// Cristianini 2004, code fragment 5.4: greedily pivot on the largest residual diagonal) with
// A ≈ G Gᵀ + κI solved by the Woodbury identity
//   (G Gᵀ + κI)⁻¹ B = (B − G (κI + GᵀG)⁻¹ Gᵀ B) / κ.
// It stops at rank_cap pivots or when the largest residual diagonal of E = K − GGᵀ is
// ≤ tolerance · max diag K. Approximate: with x = A⁻¹b and x̂ its solve, A(x̂ − x) = E x̂, so
// ‖x̂ − x‖ ≤ ‖E‖₂ ‖x̂‖ / κ ≤ tr(E) ‖x̂‖ / κ (E is positive semi-definite).
// Costs: n·r kernel evaluations and n r² flops to factor, 4 n r q to solve q right-hand sides.
// Appending rows extends G's rows through the existing pivots (what refactorising would compute
// while the pivots stay the same) and then pivots further; a new point that would have been
// pivoted earlier makes the two differ, so they agree exactly only once the tolerance is met.
#include <functional>
#include <vector>

#include "backends/kernel_system.h"

namespace cmerl {

class IncompleteCholeskySystem final : public KernelSystem {
 public:
  explicit IncompleteCholeskySystem(const KernelSystemOptions& options) : options_(options) {}
  KernelSystemType type() const override { return KernelSystemType::kIncompleteCholesky; }
  int size() const override { return static_cast<int>(g_.rows()); }

  bool Factor(const Eigen::MatrixXd& K, double ridge, std::string* error) override;
  bool Append(const Eigen::MatrixXd& B, const Eigen::MatrixXd& D, std::string* error) override;
  void Solve(const Eigen::MatrixXd& B, Eigen::MatrixXd* X) const override;
  bool FactorKernel(const GaussianKernel& kernel, const RowMatrix& X, double ridge,
                    std::string* error) override;
  bool AppendKernel(const RowMatrix& X_new, std::string* error) override;
  double FactorFlops() const override;  // pivoting n r² + GᵀG n r² + core r³/3
  double SolveFlops(int rhs) const override { return 4.0 * size() * pivots_.size() * rhs; }

  // G (n × r, rows in the points' order) and the pivots, for tests and summaries.
  const Eigen::MatrixXd& factor() const { return g_; }
  const std::vector<int>& pivots() const { return pivots_; }

 private:
  // Column p of K over all current points.
  using Column = std::function<void(int p, Eigen::VectorXd* column)>;
  // Rows n_old.. of G through the existing pivots, then more pivots; then the Woodbury core.
  bool Extend(int n_old, const Eigen::VectorXd& new_diagonal, const Column& column,
              std::string* error);

  KernelSystemOptions options_;
  Eigen::MatrixXd g_;         // n × r
  Eigen::VectorXd residual_;  // diag(K − GGᵀ)
  double max_diagonal_ = 0.0;
  std::vector<int> pivots_;
  Eigen::LLT<Eigen::MatrixXd> core_;  // κI + GᵀG
  Eigen::MatrixXd dense_;             // the matrix path's K (full symmetric)
};

// The low-rank coordinates of a kernel over `points`: G (n × r, r ≤ rank) with K ≈ G Gᵀ, by the
// pivoted factor above (tolerance 1e-10), and its pivots. CCME's targets and contraction
// features (§5.1.1) and figure A.1's.
bool IncompleteCholeskyFeatures(const GaussianKernel& kernel, const RowMatrix& points, int rank,
                                Eigen::MatrixXd* G, std::vector<int>* pivots, std::string* error);

}  // namespace cmerl
