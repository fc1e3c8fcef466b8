#include "reports/robust_statistics.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace cmerl {

namespace {

// The two statistics on an already sorted sample: the bootstrap sorts each resample in place
// and its estimates once.
double SortedInterquartileMean(const std::vector<double>& x) {
  if (x.empty()) return NAN;
  const size_t cut = x.size() / 4;
  double sum = 0.0;
  for (size_t i = cut; i < x.size() - cut; ++i) sum += x[i];
  return sum / static_cast<double>(x.size() - 2 * cut);
}

double SortedPercentile(const std::vector<double>& x, double p) {
  if (x.empty()) return NAN;
  const double h = p * static_cast<double>(x.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(h));
  if (i + 1 >= x.size()) return x.back();
  return x[i] + (h - static_cast<double>(i)) * (x[i + 1] - x[i]);
}

}  // namespace

double InterquartileMean(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  return SortedInterquartileMean(x);
}

double Percentile(std::vector<double> x, double p) {
  std::sort(x.begin(), x.end());
  return SortedPercentile(x, p);
}

IqmInterval IqmWithStratifiedBootstrap(const std::vector<std::vector<double>>& scores, Rng& rng,
                                       int replicates, double confidence) {
  std::vector<double> all;
  for (const auto& task : scores) all.insert(all.end(), task.begin(), task.end());
  IqmInterval out;
  out.iqm = out.lower = out.upper = InterquartileMean(all);
  if (all.empty()) return out;
  std::vector<double> estimates(replicates), resample(all.size());
  for (int b = 0; b < replicates; ++b) {
    size_t k = 0;
    for (const auto& task : scores) {
      std::uniform_int_distribution<size_t> pick(0, task.empty() ? 0 : task.size() - 1);
      for (size_t r = 0; r < task.size(); ++r) resample[k++] = task[pick(rng)];
    }
    std::sort(resample.begin(), resample.end());
    estimates[b] = SortedInterquartileMean(resample);
  }
  std::sort(estimates.begin(), estimates.end());
  out.lower = SortedPercentile(estimates, (1.0 - confidence) / 2.0);
  out.upper = SortedPercentile(estimates, (1.0 + confidence) / 2.0);
  return out;
}

}  // namespace cmerl
