#include "pipelines/studies/figures/basis_sparsification_demo.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "algorithms/common/cross_validation.h"
#include "algorithms/common/kernel_config.h"
#include "algorithms/common/matching_pursuit.h"
#include "algorithms/common/rkhs_norm_pursuit.h"
#include "backends/column_major_gram.h"
#include "backends/incomplete_cholesky.h"
#include "backends/kernel.h"
#include "data/atomic_file.h"
#include "data/mdps/registry.h"
#include "pipelines/reproduce/experiment.h"
#include "pipelines/run/run_loop.h"
#include "reports/number_format.h"
#include "reports/report.h"
#include "reports/statistics.h"

namespace cmerl {

namespace {

namespace fs = std::filesystem;

// The incomplete-Cholesky coordinates of L over `train` (rank ≤ rank), and the same
// coordinates of `test` through the pivots: L ≈ G Gᵀ with G_I lower triangular on the pivots I,
// so p(s) = G_I⁻¹ l_I(s) (exact at the training points in exact arithmetic).
bool CholeskyTargets(const GaussianKernel& L, const RowMatrix& train, const RowMatrix& test,
                     int rank, Eigen::MatrixXd* P_train, Eigen::MatrixXd* P_test,
                     std::string* error) {
  std::vector<int> pivots;
  if (!IncompleteCholeskyFeatures(L, train, rank, P_train, &pivots, error)) return false;
  const Eigen::MatrixXd G_I = (*P_train)(pivots, Eigen::all);
  const RowMatrix centres = train(pivots, Eigen::all);
  *P_test = G_I.triangularView<Eigen::Lower>().solve(ColumnMajorGram(L, centres, test)).transpose();
  return true;
}

// Backfit (eq. 4.8) on the chosen columns, then the mean test ‖p − Ψw‖².
double BackfitTestError(const Eigen::MatrixXd& G_train, const Eigen::MatrixXd& G_test,
                        const std::vector<int>& basis, const Eigen::MatrixXd& Y_train,
                        const Eigen::MatrixXd& Y_test, double lambda) {
  const Eigen::MatrixXd Psi = G_train(Eigen::all, basis);
  Eigen::MatrixXd A = Psi.transpose() * Psi;
  A.diagonal().array() += static_cast<double>(Psi.rows()) * lambda;
  const Eigen::MatrixXd W = A.ldlt().solve(Psi.transpose() * Y_train);
  return (Y_test - G_test(Eigen::all, basis) * W).squaredNorm() /
         static_cast<double>(Y_test.rows());
}

std::vector<int> Prefix(const std::vector<int>& v, int n) {
  return {v.begin(), v.begin() + std::min<size_t>(v.size(), static_cast<size_t>(n))};
}

}  // namespace

std::vector<SparsificationTask> ThesisSparsificationTasks() {
  return {{"mountain car", "fig5_1", "ccme", {5, 25, 50, 100, 200}, 300},
          {"cart-pole", "fig5_2", "ccme", {10, 50, 100, 200, 500}, 600}};
}

bool RunBasisSparsification(const SparsificationTask& task,
                            const BasisSparsificationOptions& options, SparsificationErrors* out,
                            std::string* error) {
  const int largest = *std::max_element(task.sizes.begin(), task.sizes.end());
  if (std::max(largest, task.dense_size) > options.train || options.sets < 1) {
    *error = "basis sparsification: need every |B| and the dense size <= train (" +
             std::to_string(options.train) + "), sets >= 1";
    return false;
  }
  std::vector<Experiment> experiments;
  if (!LoadExperiments(ExperimentsDir(), &experiments, error)) return false;
  const Experiment* owner = nullptr;
  const ExperimentRun* run = FindRun(experiments, task.experiment, task.run, &owner);
  if (!run) {
    *error = "basis sparsification: no run " + task.experiment + "/" + task.run;
    return false;
  }
  RunConfig config;
  if (!ParseRunConfig(RunConfigNode(*owner, *run, static_cast<int>(options.seed),
                                    options.collect_iterations),
                      &config, error))
    return false;
  auto mdp = MakeMdp(config.mdp, config.noise, config.mdp_params, error);
  if (!mdp) return false;
  std::fprintf(stderr, "basis sparsification: %s, collecting %d transitions with %s/%s\n",
               task.mdp.c_str(), 200 * options.collect_iterations, task.experiment.c_str(),
               task.run.c_str());
  RunResult collected;
  const auto progress = [&](const IterationRecord& it) {
    std::fprintf(stderr, "  iteration %d/%d, return %.2f\n", it.iteration,
                 options.collect_iterations, it.mean_return);
  };
  if (!RunExplorativePseudoPi(config, progress, &collected, error)) return false;
  const RowMatrix X = collected.data.StateActions(*mdp), S1 = collected.data.NextStates();
  const int n = static_cast<int>(X.rows());
  if (options.train >= n) {
    *error = "basis sparsification: need train < the " + std::to_string(n) +
             " transitions collected";
    return false;
  }
  KernelConfig kernel;
  if (!ReadKernelConfig(config.kernel_params, mdp->StateDim(),
                        static_cast<int>(mdp->ActionValue(0).size()), &kernel, error))
    return false;
  const GaussianKernel L{kernel.state_scaling, kernel.state_bandwidth};
  *out = SparsificationErrors{};
  out->mdp = task.mdp;
  out->samples = n;
  out->regression.assign(task.sizes.size(), {});
  out->rkhs_norm.assign(task.sizes.size(), {});
  Rng rng(options.seed);
  std::vector<int> order(n);
  for (int set = 0; set < options.sets; ++set) {
    for (int i = 0; i < n; ++i) order[i] = i;
    for (int i = n - 1; i > 0; --i) std::swap(order[i], order[UniformInt(rng, 0, i)]);
    const std::vector<int> train(order.begin(), order.begin() + options.train);
    const std::vector<int> test(order.begin() + options.train, order.end());
    Eigen::MatrixXd P_train, P_test;
    if (!CholeskyTargets(L, S1(train, Eigen::all), S1(test, Eigen::all), options.cholesky_rank,
                         &P_train, &P_test, error))
      return false;
    const RowMatrix X_train = X(train, Eigen::all), X_test = X(test, Eigen::all);
    MatchingPursuitOptions mp;
    if (set == 0) {  // σ_SA by Alg 9 at the dense size, kept for every set
      CrossValidationOptions cv;
      cv.bandwidth_max = 5.0;
      cv.bandwidth_count = 8;
      const Eigen::VectorXd sigmas = cv.Bandwidths();
      std::vector<Eigen::MatrixXd> dictionaries;
      for (double s : sigmas)
        dictionaries.push_back(ColumnMajorGram({kernel.state_action_scaling, s}, X_train, X_train));
      mp.max_basis = task.dense_size;
      Eigen::Index best;
      CrossValidateDictionaries(dictionaries, P_train, AssignFolds(options.train, cv.folds, rng),
                                cv.folds, mp)
          .minCoeff(&best);
      out->bandwidth = sigmas[best];
    }
    const GaussianKernel K{kernel.state_action_scaling, out->bandwidth};
    const Eigen::MatrixXd G_train = ColumnMajorGram(K, X_train, X_train),
                          G_test = ColumnMajorGram(K, X_test, X_train);
    // Regression MP: one pursuit to the largest size; each size is its prefix, backfitted.
    mp.max_basis = largest;
    const MatchingPursuitFit direct = VectorMatchingPursuit(G_train, P_train, mp);
    // RKHS-norm MP: the dense embedding (backfitted), sparsified by Alg 24 over its centres.
    mp.max_basis = task.dense_size;
    const MatchingPursuitFit dense = VectorMatchingPursuit(G_train, P_train, mp);
    {
      const Eigen::MatrixXd Psi = G_train(Eigen::all, dense.basis);
      Eigen::MatrixXd A = Psi.transpose() * Psi;
      A.diagonal().array() += options.train * options.lambda;
      const Eigen::MatrixXd W_dense = A.ldlt().solve(Psi.transpose() * P_train);
      out->dense.push_back((P_test - G_test(Eigen::all, dense.basis) * W_dense).squaredNorm() /
                           static_cast<double>(test.size()));
      const RkhsNormPursuit sparse =
          RkhsNormMatchingPursuit(G_train(dense.basis, dense.basis), W_dense, largest);
      std::vector<int> sparse_basis;  // back to dictionary columns
      for (int j : sparse.basis) sparse_basis.push_back(dense.basis[j]);
      for (size_t k = 0; k < task.sizes.size(); ++k) {
        out->regression[k].push_back(BackfitTestError(G_train, G_test,
                                                      Prefix(direct.basis, task.sizes[k]),
                                                      P_train, P_test, options.lambda));
        out->rkhs_norm[k].push_back(BackfitTestError(G_train, G_test,
                                                     Prefix(sparse_basis, task.sizes[k]),
                                                     P_train, P_test, options.lambda));
      }
    }
    std::fprintf(stderr, "basis sparsification: %s set %d/%d, |B| %d: regression %.4g, "
                 "RKHS norm %.4g; dense %.4g\n", task.mdp.c_str(), set + 1, options.sets,
                 task.sizes.back(), out->regression.back().back(), out->rkhs_norm.back().back(),
                 out->dense.back());
  }
  return true;
}

bool WriteBasisSparsificationDemo(const BasisSparsificationOptions& options,
                                  const std::string& dir, std::string* error) {
  const std::vector<SparsificationTask> tasks = ThesisSparsificationTasks();
  std::ostringstream csv;
  csv << "mdp,method,basis_size,mean,lower,upper,sets,bandwidth,samples\n";
  const auto row = [&](const SparsificationErrors& e, const std::string& method, int size,
                       const std::vector<double>& v) {
    const MeanInterval m = MeanWithTInterval(v);
    csv << e.mdp << "," << method << "," << size << "," << Significant(m.mean, 8) << ","
        << Significant(m.lower, 8) << "," << Significant(m.upper, 8) << "," << v.size() << ","
        << Significant(e.bandwidth, 6) << "," << e.samples << "\n";
  };
  for (const auto& task : tasks) {
    SparsificationErrors e;
    if (!RunBasisSparsification(task, options, &e, error)) return false;
    // Each method's rows together: gnuplot draws a line through consecutive rows only.
    for (size_t k = 0; k < task.sizes.size(); ++k)
      row(e, "regression_mp", task.sizes[k], e.regression[k]);
    for (size_t k = 0; k < task.sizes.size(); ++k)
      row(e, "rkhs_norm_mp", task.sizes[k], e.rkhs_norm[k]);
    row(e, "dense", task.dense_size, e.dense);
  }
  fs::create_directories(fs::path(dir) / "data");
  const std::string path = (fs::path(dir) / "figA_1.csv").string();
  if (!WriteFileAtomically(path, csv.str(), error)) return false;
  std::ostringstream gp;
  gp << "set datafile separator ','\nset logscale xy\nset key top right\nset grid\n"
     << "set xlabel '|B|'\nset ylabel 'test error  mean ||p(s'') - W^T psi_B(s, a)||^2'\n";
  for (const std::string& term : {std::string("pngcairo size 1300,520 font 'Sans,10'"),
                                  std::string("svg size 1300,520")}) {
    gp << "set terminal " << term << "\nset output "
       << GnuplotQuote((fs::path(dir) / (term[0] == 'p' ? "figA_1.png" : "figA_1.svg")).string())
       << "\nset multiplot layout 1," << tasks.size()
       << " title 'Thesis fig. A.1: regression MP against RKHS-norm MP for sparsifying B ("
       << options.sets << " sets of " << options.train << " training transitions; 95% t-intervals)'\n";
    for (const auto& task : tasks) {
      const std::string m = "strcol(1) eq '" + task.mdp + "' && strcol(2) eq ";
      gp << "set title " << GnuplotQuote(task.mdp) << "\nplot " << GnuplotQuote(path)
         << " skip 1 using (" << m << "'regression_mp' ? $3 : 1/0):4:5:6 with yerrorlines lw 2 "
         << "title 'Regression MP (backfitted)', '' skip 1 using (" << m
         << "'rkhs_norm_mp' ? $3 : 1/0):4:5:6 with yerrorlines lw 2 dt 2 title 'RKHS-norm MP from |B| = "
         << task.dense_size << " (backfitted)', '' skip 1 using (" << m
         << "'dense' ? $3 : 1/0):4:5:6 with yerrorbars pt 7 ps 1.2 title 'the dense embedding'\n";
    }
    gp << "unset multiplot\n";
  }
  return RunGnuplotScript((fs::path(dir) / "data" / "figA_1.gp").string(), gp.str(), error);
}

}  // namespace cmerl
