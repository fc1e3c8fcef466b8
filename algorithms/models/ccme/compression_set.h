#pragma once
// The δ-lossy compression set of the compressed CME (thesis App. C.1.1, Alg 26; Lever et al.
// 2016): a candidate successor s′ joins C when no combination with ‖b‖₁ ≤ 1 of the features of
// C comes within δ of its own in the state RKHS,
//   min_{‖b‖₁≤1} ‖Σᵢ bᵢ φ(cᵢ) − φ(s′)‖ > δ.
// With the Cholesky factor R Rᵀ = L_CC + εI (ε = 1e-8, the ridge Lemma 6 puts on L_CC) and
// l = R⁻¹ L_Cs′, φ(cᵢ) ↦ row i of R and φ(s′) ↦ [l; √(1 + ε − ‖l‖²)] (App. C.1.1's square root of
// the kernel matrix over C ∪ {s′}), so the squared distance is ‖Rᵀb − l‖² + (1 + ε − ‖l‖²): a
// lasso with design Rᵀ (backends/lasso.h) plus the part outside span C, which alone decides
// when it exceeds δ². A joining state appends the row [lᵀ, √(1 + ε − ‖l‖²)] to R. An empty C
// admits the first candidate (its distance to the zero function is 1). The minimum distance
// cannot grow as C grows, so the set never admits a state it would now reject.
#include <memory>
#include <string>

#include "backends/kernel.h"
#include "backends/lasso.h"

namespace cmerl {

class CompressionSet {
 public:
  CompressionSet(GaussianKernel kernel, double delta, const LassoOptions& lasso)
      : kernel_(std::move(kernel)), delta_(delta), lasso_options_(lasso) {}

  // Offers each row of `candidates` in order; *added counts those that joined.
  bool Augment(const RowMatrix& candidates, int* added, std::string* error);
  // min over ‖b‖₁ ≤ 1 of ‖Σ bᵢ φ(cᵢ) − φ(s)‖ against the current set (1 when it is empty).
  bool Distance(const Eigen::VectorXd& s, double* distance, std::string* error);

  const RowMatrix& states() const { return states_; }
  int size() const { return static_cast<int>(states_.rows()); }
  // Lower-triangular R with R Rᵀ = L_CC + εI.
  const Eigen::MatrixXd& factor() const { return factor_; }
  static constexpr double kRidge = 1e-8;

 private:
  // l = R⁻¹ L_Cs and the squared distance; the lasso runs only when the part outside span C
  // stays within δ² (stop_above: the distance only needs deciding against δ).
  bool Project(const Eigen::VectorXd& s, bool stop_above, Eigen::VectorXd* l, double* squared,
               std::string* error);

  GaussianKernel kernel_;
  double delta_;
  LassoOptions lasso_options_;
  std::unique_ptr<ConstrainedLasso> lasso_;  // set up on Rᵀ for the current size
  int lasso_size_ = -1;
  RowMatrix states_;
  Eigen::MatrixXd factor_;
};

}  // namespace cmerl
