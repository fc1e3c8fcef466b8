#include "pipelines/run/run_output.h"

#include <omp.h>
#include <unistd.h>

#include <Eigen/Core>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "backends/neural_network.h"
#include "data/atomic_file.h"
#include "reports/number_format.h"
#include "reports/results_schema.h"
#include "version.h"

namespace cmerl {

namespace fs = std::filesystem;

std::string CodeVersion() { return std::string(CMERL_VERSION) + "+" + CMERL_GIT_VERSION; }

std::string SourceKey() { return CMERL_SOURCE_KEY; }

std::string CheckpointKey(const RunConfig& config) { return SourceKey() + " " + config.hash; }

std::string CheckpointPath(const std::string& dir) {
  return (std::filesystem::path(dir) / "checkpoint.bin").string();
}

namespace {

std::string G(double x) { return Significant(x, 12); }
std::string Seconds(double x) { return Fixed(x, 6); }

// The columns every row of both files starts with.
CsvRow KeyColumns(const RunConfig& c, const IterationRecord& it) {
  CsvRow row;
  row.Set("experiment", c.experiment).Set("algorithm", c.algorithm).Set("mdp", c.mdp);
  row.Set("seed", std::to_string(c.seed)).Set("iteration", std::to_string(it.iteration));
  row.Set("samples", std::to_string(it.samples));
  return row;
}

}  // namespace

std::string ResultsCsv(const RunConfig& c, const RunResult& r) {
  std::string out = CsvRow::Header(ResultsColumns()) + "\n";
  for (const auto& it : r.iterations) {
    CsvRow row = KeyColumns(c, it);
    const WeightStats& raw = it.plan.raw_weights;
    const WeightStats& w = it.plan.weights;
    row.Set("return", G(it.mean_return)).Set("return_std", G(it.return_std));
    row.Set("support_size", std::to_string(it.support_size));
    row.Set("basis_size", std::to_string(it.basis_size));
    row.Set("bandwidth", G(it.fit.bandwidth)).Set("ridge", G(it.fit.ridge));
    row.Set("cross_validated", std::to_string(it.fit.cross_validated));
    row.Set("cv_loss", G(it.fit.cv_loss));
    row.Set("fit_iterations", std::to_string(it.fit.solver_iterations));
    row.Set("fit_residual", G(it.fit.solver_residual));
    row.Set("improvements", std::to_string(it.plan.improvements));
    row.Set("policy_stable", std::to_string(it.plan.stable));
    row.Set("sweeps", std::to_string(it.plan.total_sweeps));
    row.Set("residual", G(it.plan.max_residual)).Set("value_mean", G(it.plan.value_mean));
    row.Set("nonzeros", std::to_string(it.plan.nonzeros));
    row.Set("raw_mass_median", G(raw.mass_median)).Set("raw_mass_p10", G(raw.mass_p10));
    row.Set("raw_l1_median", G(raw.l1_median)).Set("raw_l1_p10", G(raw.l1_p10));
    row.Set("mass_median", G(w.mass_median)).Set("mass_p10", G(w.mass_p10));
    row.Set("l1_median", G(w.l1_median)).Set("l1_p10", G(w.l1_p10));
    out += row.Join(ResultsColumns()) + "\n";
  }
  return out;
}

std::string TimingsCsv(const RunConfig& c, const RunResult& r) {
  std::string out = CsvRow::Header(TimingsColumns()) + "\n";
  for (const auto& it : r.iterations) {
    CsvRow row = KeyColumns(c, it);
    row.Set("model_seconds", Seconds(it.model_seconds));
    row.Set("planning_seconds", Seconds(it.planning_seconds));
    row.Set("iteration_seconds", Seconds(it.iteration_seconds));
    row.Set("collect_seconds", Seconds(it.collect_seconds));
    row.Set("evaluate_seconds", Seconds(it.evaluate_seconds));
    row.Set("cv_seconds", Seconds(it.fit.cv_seconds));
    row.Set("weights_seconds", Seconds(it.plan.build_seconds));
    row.Set("solve_seconds", Seconds(it.plan.solve_seconds));
    row.Set("plan_evaluation_seconds", Seconds(it.plan.evaluation_seconds));
    row.Set("plan_improvement_seconds", Seconds(it.plan.improvement_seconds));
    out += row.Join(TimingsColumns()) + "\n";
  }
  return out;
}

namespace {

nlohmann::ordered_json ParamsJson(const Params& p) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [k, v] : p.values()) j[k] = v.size() == 1 ? nlohmann::ordered_json(v[0]) : nlohmann::ordered_json(v);
  return j;
}

// The CPU's model name, as /proc/cpuinfo gives it: greedy actions may flip with the last bits
// of a BLAS kernel, which OpenBLAS picks by CPU.
std::string CpuModel() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos && colon + 2 <= line.size()) return line.substr(colon + 2);
    }
  return "unknown";
}

nlohmann::ordered_json ParametersBlock(const EffectiveParameters& p) {
  return {{"kernel", ParamsJson(p.kernel)},
          {"model", ParamsJson(p.model)},
          {"backend", {{"name", p.backend}, {"options", ParamsJson(p.backend_options)}}}};
}

std::string Manifest(const RunConfig& c, const RunResult& r) {
  char host[256] = "unknown";
  gethostname(host, sizeof host - 1);
  nlohmann::ordered_json m = {
      {"experiment", c.experiment}, {"algorithm", c.algorithm}, {"mdp", c.mdp},
      {"seed", c.seed},             {"backend", r.backend},     {"config_hash", c.hash},
      {"config_yaml", c.canonical_yaml},
      // Every section's parameters as the run used them, declared defaults filled in.
      {"parameters", ParametersBlock(r.parameters)},
      {"code_version", CodeVersion()},
      {"source_key", SourceKey()}};
  m["build"] = {{"compiler", __VERSION__},
                {"march", CMERL_ARCH},
                {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." +
                              std::to_string(EIGEN_MAJOR_VERSION) + "." +
                              std::to_string(EIGEN_MINOR_VERSION)},
                {"libtorch", TorchVersion()},
                {"openmp_threads", omp_get_max_threads()}};
  const char* core = std::getenv("OPENBLAS_CORETYPE");
  m["machine"] = {{"hostname", host},
                  {"cpu", CpuModel()},
                  {"hardware_threads", std::thread::hardware_concurrency()},
                  {"openblas_coretype", core ? core : ""}};
  // What must match for a rerun's results.csv to be expected byte-identical with a stored one
  // of the same config and seed (the report compares them): compiler, ISA, Eigen, libtorch,
  // CPU and thread count. The code version is not in it: a change of bytes across versions is
  // what the comparison is there to catch.
  m["build_fingerprint"] = std::string(__VERSION__) + "; " + CMERL_ARCH + "; Eigen " +
                           m["build"]["eigen"].get<std::string>() + "; libtorch " +
                           TorchVersion() + "; " + CpuModel() + "; " +
                           std::to_string(omp_get_max_threads()) + " thread(s)" +
                           (core ? std::string("; OPENBLAS_CORETYPE=") + core : "");
  // A run resumed from a checkpoint: timings.csv's first rows are from the process that was
  // stopped; the replay that brought the learner back is here.
  m["resumed_after_iteration"] = r.resumed_after;
  m["resume_seconds"] = r.resume_seconds;
  m["files"] = {{"results", "results.csv"},
                {"timings", "timings.csv"},
                {"dataset", "dataset.csv"}};
  return m.dump(2) + "\n";
}

}  // namespace

std::string ParametersJson(const EffectiveParameters& parameters) {
  return ParametersBlock(parameters).dump();
}

bool WriteRunOutputs(const std::string& dir, const RunConfig& config, const RunResult& result,
                     std::string* error) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    *error = "cannot create " + dir + ": " + ec.message();
    return false;
  }
  fs::remove(fs::path(dir) / "manifest.json", ec);  // an old manifest must not mark new files
  const std::string data_path = (fs::path(dir) / "dataset.csv").string();
  const std::string data_tmp = TemporaryPathFor(data_path);
  if (!result.data.Save(data_tmp, error) || !CommitTemporary(data_tmp, data_path, error))
    return false;
  if (!WriteFileAtomically((fs::path(dir) / "results.csv").string(), ResultsCsv(config, result),
                           error) ||
      !WriteFileAtomically((fs::path(dir) / "timings.csv").string(), TimingsCsv(config, result),
                           error) ||
      !WriteFileAtomically((fs::path(dir) / "manifest.json").string(), Manifest(config, result),
                           error))
    return false;
  fs::remove(CheckpointPath(dir), ec);  // the run is complete: nothing to resume
  // A run killed while writing (a checkpoint, say) leaves its temporary behind; every file of
  // this run is committed now, and a run directory has one writer, so any *.tmp is an orphan.
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().extension() == ".tmp") fs::remove(entry.path(), ec);
  return true;
}

}  // namespace cmerl
