#include "pipelines/studies/figures/regression_demo.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <random>
#include <sstream>

#include "algorithms/common/cross_validation.h"
#include "algorithms/common/matching_pursuit.h"
#include "backends/kernel.h"
#include "data/atomic_file.h"
#include "reports/regression_figure.h"
#include "reports/statistics.h"

namespace cmerl {

namespace {

namespace fs = std::filesystem;

constexpr double kLower = -2.0 * M_PI, kUpper = 2.0 * M_PI;

Eigen::MatrixXd Gram(double sigma, const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  RowMatrix X = x, Y = y, g;
  GramMatrix({Eigen::VectorXd::Ones(1), sigma}, X, Y, &g);
  return g;
}

Eigen::MatrixXd Evaluate(const RegressionTarget& target, const Eigen::VectorXd& t) {
  const Eigen::Index p = target.f(0.0).size();
  Eigen::MatrixXd Y(t.size(), p);
  for (Eigen::Index i = 0; i < t.size(); ++i) Y.row(i) = target.f(t[i]).transpose();
  return Y;
}

// Mean over rows of ½‖prediction − truth‖².
double HeldOutError(const Eigen::MatrixXd& prediction, const Eigen::MatrixXd& truth) {
  return 0.5 * (prediction - truth).squaredNorm() / static_cast<double>(truth.rows());
}

// Kernel ridge regression's held-out error over 5 folds at each (σ, λ); the best pair.
void CrossValidateKernelRidge(const Eigen::VectorXd& t, const Eigen::MatrixXd& Y, Rng& rng,
                              double* sigma, double* lambda) {
  CrossValidationOptions cv;
  cv.bandwidth_max = 5.0;
  cv.bandwidth_count = 8;
  const Eigen::VectorXd sigmas = cv.Bandwidths(), lambdas = cv.Lambdas();
  const int n = static_cast<int>(t.size());
  const std::vector<int> fold_of = AssignFolds(n, cv.folds, rng);
  double best = std::numeric_limits<double>::infinity();
  for (double s : sigmas)
    for (double l : lambdas) {
      double err = 0.0;
      for (int f = 0; f < cv.folds; ++f) {
        std::vector<int> train, test;
        for (int i = 0; i < n; ++i) (fold_of[i] == f ? test : train).push_back(i);
        Eigen::MatrixXd K = Gram(s, t(train), t(train));
        K.diagonal().array() += static_cast<double>(train.size()) * l;
        const Eigen::MatrixXd alpha = K.llt().solve(Y(train, Eigen::all));
        err += HeldOutError(Gram(s, t(test), t(train)) * alpha, Y(test, Eigen::all));
      }
      if (err < best) best = err, *sigma = s, *lambda = l;
    }
}

}  // namespace

std::vector<RegressionTarget> ThesisRegressionTargets() {
  return {
      {"sin_cos_t", "[sin t, cos t, t]",
       [](double t) { return Eigen::Vector3d(std::sin(t), std::cos(t), t).eval(); }},
      {"sines", "sin t + sin(3t)/2",
       [](double t) { return Eigen::VectorXd::Constant(1, std::sin(t) + 0.5 * std::sin(3 * t)); }},
      {"step", "sign(sin t)",
       [](double t) { return Eigen::VectorXd::Constant(1, std::sin(t) >= 0 ? 1.0 : -1.0); }},
      {"chirp", "sin(t^2/4)",
       [](double t) { return Eigen::VectorXd::Constant(1, std::sin(t * t / 4)); }},
  };
}

bool RunRegressionDemo(const RegressionTarget& target, const RegressionDemoOptions& o,
                       RegressionErrors* out, std::string* error) {
  if (o.runs < 2 || o.train < 10 || o.test < 1 || o.sizes.empty() || !(o.noise >= 0.0)) {
    *error = "regression demo: need runs >= 2, train >= 10, test >= 1, basis sizes, noise >= 0";
    return false;
  }
  for (int d : o.sizes)
    if (d < 1 || d > o.train) {
      *error = "regression demo: basis sizes must lie in [1, train]";
      return false;
    }
  const int largest = *std::max_element(o.sizes.begin(), o.sizes.end());
  Rng rng(o.seed);
  std::uniform_real_distribution<double> uniform(kLower, kUpper);
  std::normal_distribution<double> noise(0.0, o.noise);
  *out = RegressionErrors{};
  out->target = target.name;
  out->plain.assign(o.sizes.size(), {});
  out->backfit.assign(o.sizes.size(), {});
  for (int r = 0; r < o.runs; ++r) {
    Eigen::VectorXd t(o.train), t_test(o.test);
    for (auto& x : t) x = uniform(rng);
    for (auto& x : t_test) x = uniform(rng);
    Eigen::MatrixXd Y = Evaluate(target, t);
    for (Eigen::Index i = 0; i < Y.size(); ++i) Y.data()[i] += noise(rng);
    const Eigen::MatrixXd truth = Evaluate(target, t_test);
    if (r == 0) CrossValidateKernelRidge(t, Y, rng, &out->bandwidth, &out->lambda);
    const double ridge = o.train * out->lambda;
    const Eigen::MatrixXd G = Gram(out->bandwidth, t, t), G_test = Gram(out->bandwidth, t_test, t);
    Eigen::MatrixXd K = G;
    K.diagonal().array() += ridge;
    out->full.push_back(HeldOutError(G_test * K.llt().solve(Y), truth));
    MatchingPursuitOptions mp;
    mp.max_basis = largest;
    const MatchingPursuitFit fit = VectorMatchingPursuit(G, Y, mp);
    for (size_t k = 0; k < o.sizes.size(); ++k) {
      const int d = std::min<int>(o.sizes[k], static_cast<int>(fit.basis.size()));
      const std::vector<int> basis(fit.basis.begin(), fit.basis.begin() + d);
      out->plain[k].push_back(
          HeldOutError(G_test(Eigen::all, basis) * fit.weights.topRows(d), truth));
      const Eigen::MatrixXd psi = G(Eigen::all, basis);
      Eigen::MatrixXd normal = psi.transpose() * psi;
      normal.diagonal().array() += ridge;  // eq. 4.8 with the CV's ridge
      out->backfit[k].push_back(
          HeldOutError(G_test(Eigen::all, basis) * normal.ldlt().solve(psi.transpose() * Y), truth));
    }
    if (r == 0) out->centres.assign(t(fit.basis).begin(), t(fit.basis).end());
  }
  return true;
}

bool WriteRegressionDemo(const RegressionDemoOptions& o, const std::string& dir,
                         std::string* error) {
  const fs::path data = fs::path(dir) / "data";
  if (!EnsureWritableDirectory(data.string(), error)) return false;
  auto g = [](double x) {
    std::ostringstream s;
    s.precision(10);
    s << x;
    return s.str();
  };
  std::ostringstream summary[2];
  for (auto& c : summary)
    c << "target,method,basis_size,runs,mean_error,lower,upper,bandwidth,lambda\n";
  for (const RegressionTarget& target : ThesisRegressionTargets()) {
    RegressionErrors e;
    if (!RunRegressionDemo(target, o, &e, error)) return false;
    std::ostringstream& c = summary[target.name == "sin_cos_t" ? 0 : 1];
    // One series file per method (basis_size, mean, lower, upper) for the figure.
    auto series = [&](const std::string& method, const std::vector<int>& sizes,
                      const std::vector<std::vector<double>>& errors) {
      std::ostringstream s;
      s << "basis_size,mean_error,lower,upper\n";
      for (size_t k = 0; k < sizes.size(); ++k) {
        const MeanInterval m = MeanWithTInterval(errors[k]);
        s << sizes[k] << ',' << g(m.mean) << ',' << g(m.lower) << ',' << g(m.upper) << '\n';
        c << target.name << ',' << method << ',' << sizes[k] << ',' << errors[k].size() << ','
          << g(m.mean) << ',' << g(m.lower) << ',' << g(m.upper) << ',' << g(e.bandwidth) << ','
          << g(e.lambda) << '\n';
      }
      return WriteFileAtomically(
          (data / ("regression_" + target.name + "_" + method + ".csv")).string(), s.str(), error);
    };
    if (!series("matching_pursuit", o.sizes, e.plain) ||
        !series("matching_pursuit_backfit", o.sizes, e.backfit) ||
        !series("kernel_regression", {o.train}, {e.full}))
      return false;
    // The function on a fine grid, and the first run's centres.
    std::ostringstream f;
    f << "t";
    const Eigen::Index p = target.f(0.0).size();
    for (Eigen::Index j = 0; j < p; ++j) f << ",f" << j;
    f << ",centre\n";
    const int points = std::max<int>(400, static_cast<int>(e.centres.size()));
    for (int i = 0; i < points; ++i) {
      const double t = kLower + (kUpper - kLower) * i / (points - 1);
      const Eigen::VectorXd y = target.f(t);
      f << g(t);
      for (Eigen::Index j = 0; j < p; ++j) f << ',' << g(y[j]);
      f << ',' << (i < static_cast<int>(e.centres.size()) ? g(e.centres[i]) : "") << '\n';
    }
    if (!WriteFileAtomically((data / ("regression_" + target.name + ".csv")).string(), f.str(),
                             error))
      return false;
  }
  return WriteFileAtomically((fs::path(dir) / "fig4_1.csv").string(), summary[0].str(), error) &&
         WriteFileAtomically((fs::path(dir) / "fig4_2.csv").string(), summary[1].str(), error) &&
         DrawRegressionFigures(dir, o.train, o.runs, o.noise, error);
}

}  // namespace cmerl
