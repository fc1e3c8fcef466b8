#pragma once
// The supervised demonstration of vector-valued matching pursuit (thesis §4.1.5, figures 4.1 and
// 4.2): on each target, `runs` times, draw `train` noisy samples and `test` clean test points,
// then compare the held-out error ½‖ŷ − f(t)‖² (mean over test points) of
//   matching pursuit, basis sizes `sizes` (plain: each element keeps the weight it was chosen
//   with, so one pursuit to the largest size gives every smaller one as its prefix);
//   the same basis with the weights backfitted (eq. 4.8, ridge nλ);
//   kernel ridge regression on all training points (basis = the whole training set).
// The Gaussian dictionary sits at the training inputs. σ and λ come from 5-fold CV of kernel
// ridge regression on the first run's training set over the thesis's grids (σ: 8 log-spaced in
// [0.01, 5]; λ: 20 log-spaced in [1e-7, 1000]) and are kept for every run of that target.
// The thesis names only figure 4.1's target, [sin t, cos t, t]; its domain, noise and figure
// 4.2's scalar targets are this project's choice (below, and in the figures' captions).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace cmerl {

struct RegressionTarget {
  std::string name, formula;                                   // for files and captions
  std::function<Eigen::VectorXd(double)> f;                    // t ↦ f(t)
};

// [sin t, cos t, t] (figure 4.1), then three scalar targets (figure 4.2): a smooth sum of sines
// sin t + ½ sin 3t, a step sign(sin t) and a chirp sin(t²/4). t ∈ [−2π, 2π].
std::vector<RegressionTarget> ThesisRegressionTargets();

struct RegressionDemoOptions {
  int runs = 20;
  int train = 1000, test = 1000;
  std::vector<int> sizes = {10, 50, 100, 200};
  double noise = 0.1;  // σ of the Gaussian noise on each training target component
  std::uint64_t seed = 1;
};

struct RegressionErrors {
  std::string target;
  double bandwidth = 0.0, lambda = 0.0;
  // [size index][run]: held-out errors; full: kernel ridge regression on all training points.
  std::vector<std::vector<double>> plain, backfit;
  std::vector<double> full;
  std::vector<double> centres;  // the first run's pursuit basis at the largest size (t values)
};

bool RunRegressionDemo(const RegressionTarget& target, const RegressionDemoOptions& options,
                       RegressionErrors* out, std::string* error);

// Runs every target and writes DIR/fig4_1.csv and fig4_2.csv (target, method, basis size, mean
// error with its 95% t-interval over runs, σ, λ), DIR/data/regression_<target>[_<method>].csv
// (f on a fine grid with the first run's centres; each method's series), and the figures
// DIR/fig4_1.png|svg and fig4_2.png|svg (reports/regression_figure.h).
bool WriteRegressionDemo(const RegressionDemoOptions& options, const std::string& dir,
                         std::string* error);

}  // namespace cmerl
