#include "algorithms/common/kernel_setting_checks.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace cmerl {

bool CheckBandwidthResolvesData(const RowMatrix& points, const GaussianKernel& kernel,
                                const std::string& knob, std::string* error) {
  const Eigen::Index m = std::min<Eigen::Index>(points.rows(), 200);
  if (m < 2) return true;
  const RowMatrix head = points.topRows(m);
  RowMatrix D;
  ScaledSquaredDistances(head, head, kernel.scaling, &D);
  double nearest = std::numeric_limits<double>::infinity();  // over points of their nearest
  for (Eigen::Index i = 0; i < m; ++i)
    for (Eigen::Index j = 0; j < m; ++j)
      if (j != i && D(i, j) > 0.0) nearest = std::min(nearest, D(i, j));
  if (!std::isfinite(nearest)) return true;  // all points equal: nothing to resolve
  const double value = std::exp(-nearest / (2.0 * kernel.bandwidth * kernel.bandwidth));
  if (value > 0.0) return true;
  char text[320];
  std::snprintf(text, sizeof text,
                "%s=%.4g: every off-diagonal kernel value of the data underflows to 0 (its "
                "closest pair is %.4g apart in the scaled coordinates), so each point sees only "
                "itself: use a bandwidth near that distance, or leave it out to cross-validate",
                knob.c_str(), kernel.bandwidth, std::sqrt(nearest));
  *error = text;
  return false;
}

bool CheckRegulariserLeavesKernel(int n, double regulariser, const std::string& knob,
                                  std::string* error) {
  const double shrinkage = 1.0 / (1.0 + regulariser);  // n/(n + nλ), the bound above
  if (!(shrinkage < 1e-6)) return true;
  char text[360];
  std::snprintf(text, sizeof text,
                "%s=%.4g: the ridge n*lambda = %.4g swamps the Gram matrix of the n = %d points "
                "(its largest eigenvalue is at most n), so every weight (K + n lambda I)^-1 k "
                "shrinks to below %.2g of the kernel's: use a regulariser well below 1, or leave "
                "it out to cross-validate",
                knob.c_str(), regulariser, n * regulariser, n, shrinkage);
  *error = text;
  return false;
}

}  // namespace cmerl
