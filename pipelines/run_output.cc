#include "pipelines/run_output.h"

#include <omp.h>
#include <unistd.h>

#include <Eigen/Core>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "data/atomic_file.h"
#include "version.h"

namespace cmerl {

namespace fs = std::filesystem;

std::string CodeVersion() { return std::string(CMERL_VERSION) + "+" + CMERL_GIT_VERSION; }

std::string SourceKey() { return CMERL_SOURCE_KEY; }

namespace {

std::string Format(const char* fmt, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, x);
  return buf;
}
std::string G(double x) { return Format("%.12g", x); }

}  // namespace

std::string ResultsCsv(const RunConfig& c, const RunResult& r) {
  std::ostringstream o;
  o << "experiment,algorithm,mdp,seed,iteration,samples,return,return_std,support_size,"
       "basis_size,bandwidth,regulariser,cross_validated,cv_loss,fit_iterations,fit_residual,"
       "improvements,policy_stable,"
       "sweeps,residual,nonzeros,raw_mass_median,raw_mass_p10,raw_l1_median,raw_l1_p10,"
       "mass_median,mass_p10,l1_median,l1_p10\n";
  for (const auto& it : r.iterations) {
    o << c.experiment << ',' << c.algorithm << ',' << c.mdp << ',' << c.seed << ','
      << it.iteration << ',' << it.samples << ',' << G(it.mean_return) << ','
      << G(it.return_std) << ',' << it.support_size << ',' << it.basis_size << ','
      << G(it.fit.bandwidth) << ',' << G(it.fit.regulariser) << ',' << it.fit.cross_validated
      << ',' << G(it.fit.cv_loss) << ',' << it.fit.solver_iterations << ','
      << G(it.fit.solver_residual) << ',' << it.plan.improvements << ',' << it.plan.stable << ','
      << it.plan.total_sweeps << ',' << G(it.plan.max_residual) << ',' << it.plan.nonzeros << ','
      << G(it.plan.raw_weights.mass_median) << ',' << G(it.plan.raw_weights.mass_p10) << ','
      << G(it.plan.raw_weights.l1_median) << ',' << G(it.plan.raw_weights.l1_p10) << ','
      << G(it.plan.weights.mass_median) << ',' << G(it.plan.weights.mass_p10) << ','
      << G(it.plan.weights.l1_median) << ',' << G(it.plan.weights.l1_p10) << '\n';
  }
  return o.str();
}

namespace {

std::string TimingsCsv(const RunConfig& c, const RunResult& r) {
  std::ostringstream o;
  o << "experiment,algorithm,mdp,seed,iteration,samples,model_seconds,planning_seconds,"
       "iteration_seconds,collect_seconds,evaluate_seconds,cv_seconds,weights_seconds,"
       "solve_seconds\n";
  auto s = [](double x) { return Format("%.6f", x); };
  for (const auto& it : r.iterations) {
    o << c.experiment << ',' << c.algorithm << ',' << c.mdp << ',' << c.seed << ','
      << it.iteration << ',' << it.samples << ',' << s(it.model_seconds) << ','
      << s(it.planning_seconds) << ',' << s(it.iteration_seconds) << ','
      << s(it.collect_seconds) << ',' << s(it.evaluate_seconds) << ',' << s(it.fit.cv_seconds)
      << ',' << s(it.plan.build_seconds) << ',' << s(it.plan.solve_seconds) << '\n';
  }
  return o.str();
}

std::string Manifest(const RunConfig& c, const RunResult& r) {
  char host[256] = "unknown";
  gethostname(host, sizeof host - 1);
  nlohmann::ordered_json m;
  m["experiment"] = c.experiment;
  m["algorithm"] = c.algorithm;
  m["mdp"] = c.mdp;
  m["seed"] = c.seed;
  m["backend"] = r.backend;
  m["config_hash"] = c.hash;
  m["config_yaml"] = c.canonical_yaml;
  m["code_version"] = CodeVersion();
  m["source_key"] = SourceKey();
  m["build"] = {{"compiler", __VERSION__},
                {"march", CMERL_ARCH},
                {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." +
                              std::to_string(EIGEN_MAJOR_VERSION) + "." +
                              std::to_string(EIGEN_MINOR_VERSION)},
                {"openmp_threads", omp_get_max_threads()}};
  m["machine"] = {{"hostname", host}, {"hardware_threads", std::thread::hardware_concurrency()}};
  m["files"] = {{"results", "results.csv"},
                {"timings", "timings.csv"},
                {"dataset", "dataset.csv"}};
  return m.dump(2) + "\n";
}

}  // namespace

bool WriteRunOutputs(const std::string& dir, const RunConfig& config, const RunResult& result,
                     std::string* error) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    *error = "cannot create " + dir + ": " + ec.message();
    return false;
  }
  fs::remove(fs::path(dir) / "manifest.json", ec);  // an old manifest must not mark new files
  const std::string data_tmp = (fs::path(dir) / "dataset.csv.tmp").string();
  if (!result.data.Save(data_tmp, error)) return false;
  fs::rename(data_tmp, fs::path(dir) / "dataset.csv", ec);
  if (ec) {
    *error = "cannot rename " + data_tmp;
    return false;
  }
  return WriteFileAtomically((fs::path(dir) / "results.csv").string(), ResultsCsv(config, result),
                             error) &&
         WriteFileAtomically((fs::path(dir) / "timings.csv").string(), TimingsCsv(config, result),
                             error) &&
         WriteFileAtomically((fs::path(dir) / "manifest.json").string(), Manifest(config, result), error);
}

}  // namespace cmerl
