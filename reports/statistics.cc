#include "reports/statistics.h"

#include <algorithm>
#include <cmath>

#include "reports/number_format.h"

namespace cmerl {

namespace {

// Continued fraction for the incomplete beta function (modified Lentz's method).
double BetaContinuedFraction(double a, double b, double x) {
  const double tiny = 1e-300;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::abs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 500; ++m) {
    const double m2 = 2.0 * m;
    double num = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    d = 1.0 + num * d;
    c = 1.0 + num / c;
    if (std::abs(d) < tiny) d = tiny;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    h *= d * c;
    num = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    d = 1.0 + num * d;
    c = 1.0 + num / c;
    if (std::abs(d) < tiny) d = tiny;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < 1e-15) break;
  }
  return h;
}

// I_x(a, b), given x and y = 1 − x computed separately (no cancellation when x ≈ 1).
double RegularisedIncompleteBeta(double a, double b, double x, double y) {
  if (x <= 0.0) return 0.0;
  if (y <= 0.0) return 1.0;
  const double log_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                           a * std::log(x) + b * std::log(y);
  if (x < (a + 1.0) / (a + b + 2.0))
    return std::exp(log_front) * BetaContinuedFraction(a, b, x) / a;
  return 1.0 - std::exp(log_front) * BetaContinuedFraction(b, a, y) / b;
}

}  // namespace

double StudentTCdf(double t, double dof) {
  const double x = dof / (dof + t * t), y = t * t / (dof + t * t);
  const double tail = 0.5 * RegularisedIncompleteBeta(dof / 2.0, 0.5, x, y);
  return t >= 0.0 ? 1.0 - tail : tail;
}

double StudentTQuantile(double p, double dof) {
  double lo = -1e3, hi = 1e3;
  for (int i = 0; i < 200 && hi - lo > 1e-13; ++i) {
    const double mid = 0.5 * (lo + hi);
    (StudentTCdf(mid, dof) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

MeanInterval MeanWithTInterval(const std::vector<double>& x, double confidence) {
  MeanInterval out;
  out.n = static_cast<int>(x.size());
  if (x.empty()) return out;
  for (double v : x) out.mean += v;
  out.mean /= out.n;
  out.lower = out.upper = out.mean;
  if (out.n < 2) return out;
  double ss = 0.0;
  for (double v : x) ss += (v - out.mean) * (v - out.mean);
  const double se = std::sqrt(ss / (out.n - 1) / out.n);
  const double t = StudentTQuantile(0.5 + confidence / 2.0, out.n - 1.0);
  out.lower = out.mean - t * se;
  out.upper = out.mean + t * se;
  return out;
}

std::string MeanAndSpreadText(const std::vector<double>& x, int digits) {
  auto f = [digits](double v) { return Fixed(v, digits); };
  const MeanInterval m = MeanWithTInterval(x);
  if (x.size() < 2) return f(m.mean);
  if (m.n >= kMinSeedsForInterval) return f(m.mean) + " [" + f(m.lower) + ", " + f(m.upper) + "]";
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  return f(m.mean) + " (seeds " + f(*lo) + " … " + f(*hi) + ")";
}

}  // namespace cmerl
