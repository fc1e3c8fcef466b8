#include "backends/l1_projection.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace cmerl {

namespace {

// Σ v[0..k) in four fixed lanes. Eigen's vectorised sums start at the first aligned address, so
// their bits depend on where the buffer lies; these depend only on the values and their order.
double LaneSum(const double* v, size_t k) {
  double s[4] = {0.0, 0.0, 0.0, 0.0};
  size_t i = 0;
  for (; i + 4 <= k; i += 4)
    for (int l = 0; l < 4; ++l) s[l] += v[i + l];
  for (; i < k; ++i) s[i % 4] += v[i];
  return (s[0] + s[1]) + (s[2] + s[3]);
}

// τ for ‖y‖₁ = norm > z > 0, by Michelot's algorithm (1986, J. Optim. Theory Appl. 50): for any
// set T of entries, ρ(T) = (Σ_T |yᵢ| − z)/|T| ≤ τ, since z = Σᵢ max(|yᵢ| − τ, 0) ≥ Σ_T (|yᵢ| − τ).
// So entries at or below ρ(T) lie outside the support and can be dropped, which raises ρ; at
// the fixed point every entry left is above ρ(T), and then ρ(T) = τ. T starts as the entries
// above the bounds of T = all and T = {the largest}. Each pass is a branch-free compaction; on
// the navigation CME's weights (n = 1985, about 20 entries kept) the first keeps 570 and five
// more finish, 4× faster than Condat's (2016) algorithm, whose running estimate branches on
// every entry.
double ThresholdOutside(const Eigen::Ref<const Eigen::VectorXd>& y, double z, double norm) {
  const Eigen::Index n = y.size();
  double rho = std::max((norm - z) / static_cast<double>(n), y.cwiseAbs().maxCoeff() - z);
  // A buffer per thread, kept across calls: the contraction calls this once per weight column.
  thread_local std::vector<double> active;
  if (active.size() < static_cast<size_t>(n)) active.resize(n);
  size_t k = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double a = std::abs(y[i]);
    active[k] = a;
    k += a > rho;
  }
  // In exact arithmetic the largest entry always exceeds ρ (ρ < Σ_T/|T| ≤ max_T), so T never
  // empties; rounding can empty it when z is below the entries' ulps, and then ρ, at or above
  // every entry, is τ to rounding. Each pass that does not return drops at least one entry.
  while (k > 0) {
    const double next = (LaneSum(active.data(), k) - z) / static_cast<double>(k);
    size_t kept = 0;
    for (size_t i = 0; i < k; ++i) {
      const double a = active[i];
      active[kept] = a;
      kept += a > next;
    }
    rho = next;
    if (kept == k) break;
    k = kept;
  }
  return std::max(rho, 0.0);
}

void ProjectOutside(double z, double norm, Eigen::Ref<Eigen::VectorXd> y) {
  const double tau = ThresholdOutside(y, z, norm);
  for (Eigen::Index i = 0; i < y.size(); ++i) y[i] = ShrinkByThreshold(y[i], tau);
}

}  // namespace

double L1BallThreshold(const Eigen::Ref<const Eigen::VectorXd>& y, double z) {
  if (y.size() == 0) return 0.0;
  const double norm = y.lpNorm<1>();
  return norm <= z ? 0.0 : ThresholdOutside(y, z, norm);
}

void ProjectOntoL1Ball(double z, Eigen::Ref<Eigen::VectorXd> y) {
  const double norm = y.lpNorm<1>();
  if (norm > z) ProjectOutside(z, norm, y);
}

L1Contraction::L1Contraction(const Eigen::Ref<const Eigen::VectorXd>& alpha) {
  const double norm = alpha.lpNorm<1>();
  if (norm > 1.0) {
    project_ = true;
    tau_ = ThresholdOutside(alpha, 1.0, norm);
  } else if (norm > 0.0) {
    divide_ = true;  // a quotient per entry, as Eigen's α /= ‖α‖₁ computes it
    norm_ = norm;
  }
}

void ProjectOrNormaliseL1(Eigen::Ref<Eigen::VectorXd> alpha) {
  const L1Contraction contract(alpha);
  for (Eigen::Index j = 0; j < alpha.size(); ++j) alpha[j] = contract(alpha[j]);
}

}  // namespace cmerl
