#pragma once
// Robust aggregate statistics over runs, as rliable reports them (Agarwal et al. 2021, "Deep RL
// at the edge of the statistical precipice"): the interquartile mean (IQM) of all run scores, with
// a percentile confidence interval from the stratified bootstrap (runs resampled with replacement
// within each task, so every task keeps its number of runs).
#include <vector>

#include "backends/base/random.h"

namespace cmerl {

// The mean of the middle half: sort the n scores, drop ⌊n/4⌋ from each end and average the rest
// (scipy.stats.trim_mean(x, 0.25), which rliable's IQM is). NaN when x is empty.
double InterquartileMean(std::vector<double> x);

// The p-quantile (0 ≤ p ≤ 1) with linear interpolation between order statistics (numpy's
// default, which rliable's percentile intervals use). x need not be sorted.
double Percentile(std::vector<double> x, double p);

struct IqmInterval {
  double iqm = 0.0;
  double lower = 0.0, upper = 0.0;
};

// scores[task][run]. The IQM over all runs of all tasks, and the `confidence` percentile interval
// of its stratified bootstrap over `replicates` resamples drawn from `rng`.
IqmInterval IqmWithStratifiedBootstrap(const std::vector<std::vector<double>>& scores, Rng& rng,
                                       int replicates = 10000, double confidence = 0.95);

}  // namespace cmerl
