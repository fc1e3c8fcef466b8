#include "backends/l1_projection.h"

#include <cmath>
#include <vector>

namespace cmerl {

double L1BallThreshold(const Eigen::Ref<const Eigen::VectorXd>& y, double z) {
  const Eigen::Index n = y.size();
  if (n == 0 || y.lpNorm<1>() <= z) return 0.0;
  // Condat (2016), Algorithm "proposed": a running estimate ρ of τ over an active list v,
  // a waiting list for elements dropped by a restart, then a cleanup to the fixed point.
  std::vector<double> v, waiting;
  v.reserve(n);
  double first = std::abs(y[0]);
  v.push_back(first);
  double rho = first - z;
  for (Eigen::Index i = 1; i < n; ++i) {
    const double a = std::abs(y[i]);
    if (a > rho) {
      rho += (a - rho) / static_cast<double>(v.size() + 1);
      if (rho > a - z) {
        v.push_back(a);
      } else {
        waiting.insert(waiting.end(), v.begin(), v.end());
        v.assign(1, a);
        rho = a - z;
      }
    }
  }
  for (double a : waiting) {
    if (a > rho) {
      v.push_back(a);
      rho += (a - rho) / static_cast<double>(v.size());
    }
  }
  for (bool changed = true; changed;) {
    changed = false;
    size_t kept = 0;
    for (size_t i = 0; i < v.size(); ++i) {
      const double a = v[i];
      if (a <= rho) {
        const size_t remaining = v.size() - (i + 1) + kept;  // elements still in the list
        rho += (rho - a) / static_cast<double>(remaining);
        changed = true;
      } else {
        v[kept++] = a;
      }
    }
    v.resize(kept);
  }
  return std::max(rho, 0.0);
}

void ProjectOntoL1Ball(double z, Eigen::Ref<Eigen::VectorXd> y) {
  if (y.lpNorm<1>() <= z) return;
  const double tau = L1BallThreshold(y, z);
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    const double a = std::abs(y[i]) - tau;
    y[i] = a > 0.0 ? std::copysign(a, y[i]) : 0.0;
  }
}

void ProjectOrNormaliseL1(Eigen::Ref<Eigen::VectorXd> alpha) {
  const double norm = alpha.lpNorm<1>();
  if (norm > 1.0) {
    ProjectOntoL1Ball(1.0, alpha);
  } else if (norm > 0.0) {
    alpha /= norm;
  }
}

}  // namespace cmerl
