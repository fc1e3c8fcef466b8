#pragma once
// Statistics over independent seeds, as the thesis reports them (§3.1.3): the mean with a 95%
// confidence interval from Student's t distribution with n − 1 degrees of freedom.
#include <string>
#include <vector>

namespace cmerl {

// P(T ≤ t) for Student's t with `dof` degrees of freedom (via the regularised incomplete beta).
double StudentTCdf(double t, double dof);
// The p-quantile of Student's t (bisection on the CDF; |error| < 1e-12).
double StudentTQuantile(double p, double dof);

struct MeanInterval {
  double mean = 0.0;
  double lower = 0.0, upper = 0.0;  // mean ∓ t_{0.975, n−1} s/√n (= mean when n < 2)
  int n = 0;
};
MeanInterval MeanWithTInterval(const std::vector<double>& x, double confidence = 0.95);

// Below this many seeds the report gives the seeds' minimum and maximum, not a t-interval
// (t_{0.975,1} = 12.7: from 2 seeds the interval spans ±12.7 standard errors and says nothing),
// and the figure draws every seed instead of a band.
constexpr int kMinSeedsForInterval = 5;

// "mean [lower, upper]": the 95% t-interval from kMinSeedsForInterval seeds on, else
// "mean (seeds min … max)"; the mean alone for one seed.
std::string MeanAndSpreadText(const std::vector<double>& x, int digits = 2);

}  // namespace cmerl
