#pragma once
// Euclidean projection onto the L1 ball {x : ‖x‖₁ ≤ z} (thesis §3.1.2, App. B.4.5):
//   minimise ½‖x − y‖²  subject to ‖x‖₁ ≤ z.
// Outside the ball the solution is sign(y)·max(|y| − τ, 0) with τ the simplex threshold of |y|;
// zeros appear wherever |y| ≤ τ, which is what makes projected weights sparse.
// The threshold is found by Michelot's algorithm (1986) from two lower bounds, O(n) in practice
// and deterministic, τ summed in a fixed order over the entries kept (l1_projection.cc); the
// sort-based method of Duchi et al. (2008, Fig. 1) is the tests' reference.
#include <Eigen/Dense>
#include <cmath>

namespace cmerl {

// τ ≥ 0 such that Σ max(|yᵢ| − τ, 0) = z, for ‖y‖₁ > z > 0 (returns 0 when ‖y‖₁ ≤ z).
double L1BallThreshold(const Eigen::Ref<const Eigen::VectorXd>& y, double z);

// x = argmin_{‖x‖₁ ≤ z} ‖x − y‖ in place.
void ProjectOntoL1Ball(double z, Eigen::Ref<Eigen::VectorXd> y);

// The thesis's contraction step for CME weights (§3.1.2): project onto the unit L1 ball when
// outside it, and normalise to ‖α‖₁ = 1 when inside ("the vector is normalised if it already
// exists in the interior"). An all-zero vector stays zero.
void ProjectOrNormaliseL1(Eigen::Ref<Eigen::VectorXd> alpha);

// sign(a)·max(|a| − τ, 0): an entry of the projection outside the ball, for its threshold τ.
inline double ShrinkByThreshold(double a, double tau) {
  const double d = std::abs(a) - tau;
  return d > 0.0 ? std::copysign(d, a) : 0.0;
}

// The same contraction as a rule for each entry, read off α once: ProjectOrNormaliseL1(α)ⱼ =
// L1Contraction(α)(αⱼ), bit for bit. It lets the image go elsewhere (a CSR row) while α stays as
// it is, so that CME-Schur contracts its cached support weights without copying them.
class L1Contraction {
 public:
  explicit L1Contraction(const Eigen::Ref<const Eigen::VectorXd>& alpha);
  double operator()(double a) const {
    if (project_) return ShrinkByThreshold(a, tau_);
    return divide_ ? a / norm_ : a;
  }

 private:
  bool project_ = false, divide_ = false;
  double tau_ = 0.0, norm_ = 1.0;
};

}  // namespace cmerl
