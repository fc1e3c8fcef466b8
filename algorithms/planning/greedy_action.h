#pragma once
// argmax_a Q̂(s, a) at a continuous state, with ties decided by the values, not by rounding.
// A model often cannot tell actions apart: with navigation's ε = 0 start (fig3_3_quad_nav) every
// first transition hovers, so α(s, a) = k_A(hover, a)·α(s, hover) is the same for all 80
// directions (each 3 m/s from hover), and their Q̂ are equal in exact arithmetic. Computed, they
// differ in the last bits, and which one rounding put on top depended on how α was computed:
// per-action solves spread the choices over many directions, the action-factored
// weights (one common vector times k_A) always chose the same one, and iteration 1 earned
// 0.24 against 0.06. Values within kGreedyTieTolerance·max_a |Q̂(s, a)| of the largest are ties,
// and go to the lowest index: the two paths' Q̂ differed by at most 1.1e-10 of that scale, and
// no top gap lay between 1e-10 and 1e-6 of it (docs/performance.md, the factored weights).
#include <cmath>

#include <Eigen/Core>

namespace cmerl {

inline constexpr double kGreedyTieTolerance = 1e-9;

template <class Values>
int GreedyAction(const Values& q) {
  const double best = q.maxCoeff();
  double floor = best - kGreedyTieTolerance * q.cwiseAbs().maxCoeff();
  if (!std::isfinite(floor)) floor = best;  // an infinite value: only it is the best
  int a = 0;
  while (q[a] < floor) ++a;
  return a;
}

}  // namespace cmerl
