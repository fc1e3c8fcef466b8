#include "pipelines/golden/golden.h"

#include <gnu/libc-version.h>
#include <omp.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "backends/base/one_line.h"
#include "data/atomic_file.h"
#include "pipelines/run/data_root.h"
#include "pipelines/run/run_loop.h"
#include "pipelines/run/run_output.h"
#include "reports/csv_table.h"
#include "reports/number_format.h"
#include "reports/statistics.h"
#include "version.h"

// OpenBLAS's own queries; weak, so a build against another BLAS links and records "none".
extern "C" char* openblas_get_config(void) __attribute__((weak));
extern "C" char* openblas_get_corename(void) __attribute__((weak));
extern "C" int openblas_get_num_threads(void) __attribute__((weak));

namespace cmerl {

namespace fs = std::filesystem;

std::string GoldenDir() { return DataRoot() + "/data/reference/golden"; }

bool LoadGoldenSpec(const std::string& dir, GoldenSpec* spec, std::string* error) {
  const fs::path file = fs::path(dir) / "runs.yaml";
  *spec = GoldenSpec();
  try {
    const YAML::Node root = YAML::LoadFile(file.string());
    const int seeds = root["seeds"].as<int>();
    if (seeds < 2) {
      *error = file.string() + ": seeds must be >= 2 (the band needs a spread)";
      return false;
    }
    spec->band_statistics =
        root["band_statistics"].as<std::vector<std::string>>(spec->band_statistics);
    spec->band_alpha = root["band_alpha"].as<double>(spec->band_alpha);
    for (const auto& base : root["bases"])
      for (const auto& algorithm : root["algorithms"]) {
        GoldenGroup group;
        group.name = base.first.as<std::string>() + "_" + algorithm.as<std::string>();
        for (int seed = 1; seed <= seeds; ++seed) {
          YAML::Node node = YAML::Clone(base.second);
          node["experiment"] = "golden";
          node["algorithm"] = algorithm.as<std::string>();
          node["seed"] = seed;
          node["iterations"] = root["iterations"].as<int>();
          RunConfig config;
          if (!ParseRunConfig(node, &config, error)) {
            *error = file.string() + ": " + group.name + ": " + *error;
            return false;
          }
          group.seeds.push_back(std::move(config));
        }
        spec->groups.push_back(std::move(group));
      }
    if (!(spec->band_alpha > 0.0 && spec->band_alpha < 1.0)) {
      *error = file.string() + ": band_alpha must be in (0, 1)";
      return false;
    }
  } catch (const YAML::Exception& e) {
    *error = file.string() + ": " + OneLine(e.what());
    return false;
  }
  if (spec->groups.empty() || spec->band_statistics.empty()) {
    *error = file.string() + ": no runs or no band statistics";
    return false;
  }
  return true;
}

namespace {

std::string CpuName() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, vendor = "?", model = "?";
  while (std::getline(in, line)) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string key = line.substr(0, colon);
    key.erase(key.find_last_not_of(" \t") + 1);
    const std::string value = colon + 2 <= line.size() ? line.substr(colon + 2) : "";
    if (key == "vendor_id") vendor = value;
    if (key == "model name") {
      model = value;
      break;  // the first processor speaks for all
    }
  }
  return vendor + " | " + model;
}

}  // namespace

nlohmann::ordered_json NumericsFingerprint() {
  nlohmann::ordered_json j;
  j["compiler"] = __VERSION__;
  j["march"] = CMERL_ARCH;
  j["eigen"] = std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
               "." + std::to_string(EIGEN_MINOR_VERSION);
  j["glibc"] = gnu_get_libc_version();
  j["openblas"] = openblas_get_config ? openblas_get_config() : "none";
  j["openblas_core"] = openblas_get_corename ? openblas_get_corename() : "none";
  // What the libraries run with, not what the environment asked for.
  j["threads"] = std::to_string(omp_get_max_threads()) + " OpenMP, " +
                 (openblas_get_num_threads ? std::to_string(openblas_get_num_threads()) : "?") +
                 " OpenBLAS";
  j["cpu"] = CpuName();  // not compared: the point of the portable build
  return j;
}

std::string FingerprintMismatch(const nlohmann::json& recorded, const nlohmann::json& now) {
  std::string out;
  for (const char* key :
       {"compiler", "march", "eigen", "glibc", "openblas", "openblas_core", "threads"}) {
    auto text = [key](const nlohmann::json& j) {
      return j.contains(key) ? (j[key].is_string() ? j[key].get<std::string>() : j[key].dump())
                             : std::string("?");
    };
    const std::string a = text(recorded), b = text(now);
    if (a != b) out += std::string(out.empty() ? "" : "; ") + key + " '" + b + "', goldens '" + a + "'";
  }
  return out;
}

void PinEigenCacheSizes() {
  // Any fixed sizes do; these are common ones (32 KiB L1d, 1 MiB L2, 32 MiB L3).
  Eigen::setCpuCacheSizes(32 << 10, 1 << 20, 32 << 20);
}

namespace {

// The seeds' results.csv, one header, rows in seed order.
bool RunGroup(const GoldenGroup& group, std::string* csv, std::string* error) {
  csv->clear();
  for (const auto& config : group.seeds) {
    RunResult result;
    if (!RunExplorativePseudoPi(config, nullptr, &result, error)) {
      *error = group.name + " seed " + std::to_string(config.seed) + ": " + *error;
      return false;
    }
    const std::string text = ResultsCsv(config, result);
    *csv += csv->empty() ? text : text.substr(text.find('\n') + 1);
  }
  return true;
}

// Per seed the mean of one column over the run's iterations; then their mean and sd over seeds.
struct SeedMean {
  double mean = 0.0, sd = 0.0;
  int seeds = 0;
  // The two-sided 1 − α interval's half-width for the difference of two such means.
  double HalfWidth(double alpha) const {
    if (seeds < 2) return 1e-9;
    const double t = StudentTQuantile(1.0 - alpha / 2.0, seeds - 1.0);
    return std::max(t * std::sqrt(2.0) * sd / std::sqrt(static_cast<double>(seeds)), 1e-9);
  }
};

SeedMean SeedMeanOf(const CsvTable& t, const std::string& column) {
  std::map<std::string, std::pair<double, int>> per_seed;  // seed → (sum, rows)
  for (int r = 0; r < t.rows(); ++r) {
    auto& [sum, rows] = per_seed[t.Text("seed", r)];
    sum += t.Number(column, r);
    ++rows;
  }
  std::vector<double> x;
  for (const auto& [seed, sr] : per_seed) x.push_back(sr.first / sr.second);
  SeedMean m;
  m.seeds = static_cast<int>(x.size());
  for (double v : x) m.mean += v / x.size();
  for (double v : x) m.sd += (v - m.mean) * (v - m.mean) / std::max<double>(x.size() - 1, 1);
  m.sd = std::sqrt(m.sd);
  return m;
}

std::string Num(double x) { return Fixed(x, 4); }

fs::path GroupFile(const std::string& dir, const std::string& group, const char* suffix) {
  return fs::path(dir) / (group + suffix);
}

// Every column the golden has, row by row, as text; the first few differences in `diff`.
bool SameText(const std::string& golden_text, const CsvTable& golden, const CsvTable& now,
              const std::string& group, std::string* diff) {
  if (now.rows() != golden.rows()) {
    *diff = group + ": " + std::to_string(now.rows()) + " rows, golden has " +
            std::to_string(golden.rows());
    return false;
  }
  std::vector<std::string> columns;
  std::stringstream header(golden_text.substr(0, golden_text.find('\n')));
  for (std::string c; std::getline(header, c, ',');) columns.push_back(c);
  int differences = 0;
  std::ostringstream o;
  for (int r = 0; r < now.rows(); ++r)
    for (const auto& c : columns) {
      if (now.Has(c) && now.Text(c, r) == golden.Text(c, r)) continue;
      if (differences++ < 4)
        o << (differences > 1 ? "; " : "") << "seed " << golden.Text("seed", r) << " iteration "
          << golden.Text("iteration", r) << " " << c << " "
          << (now.Has(c) ? now.Text(c, r) : "(no column)") << ", golden " << golden.Text(c, r);
    }
  if (differences > 4) o << "; … " << differences << " cells in all";
  *diff = o.str();
  return differences == 0;
}

}  // namespace

bool WriteGoldenGroup(const std::string& dir, const GoldenGroup& group, bool all_groups,
                      std::string* error) {
  // machine.json speaks for every group: one group made on another build would leave the others
  // compared against a fingerprint they were not made with.
  try {
    std::ifstream in(fs::path(dir) / "machine.json");
    if (in) {
      const std::string changed = FingerprintMismatch(nlohmann::json::parse(in), NumericsFingerprint());
      if (!changed.empty() && !all_groups) {
        *error = "the build differs from machine.json (" + changed +
                 "): regenerate every group (make golden), not one";
        return false;
      }
    }
  } catch (const std::exception&) {
    // an unreadable machine.json is rewritten below
  }
  std::string csv;
  if (!RunGroup(group, &csv, error)) return false;
  nlohmann::ordered_json machine = NumericsFingerprint();
  machine["note"] = "made by `make golden`; the bit-exact layer compares where all but cpu agree";
  return WriteFileAtomically(GroupFile(dir, group.name, ".csv").string(), csv, error) &&
         WriteFileAtomically((fs::path(dir) / "machine.json").string(), machine.dump(2) + "\n",
                             error);
}

GoldenCheck CheckGoldenGroup(const std::string& dir, const GoldenSpec& spec,
                             const GoldenGroup& group) {
  GoldenCheck check;
  std::string error, csv;
  nlohmann::json machine;
  CsvTable golden, now;
  const std::string golden_text = ReadFileText(GroupFile(dir, group.name, ".csv").string());
  try {
    std::ifstream m(fs::path(dir) / "machine.json");
    machine = nlohmann::json::parse(m);
  } catch (const std::exception& e) {
    check.report = group.name + ": unreadable machine.json (make golden): " + e.what();
    return check;
  }
  if (!CsvTable::Parse(golden_text, group.name + ".csv", &golden, &error) ||
      !RunGroup(group, &csv, &error) || !CsvTable::Parse(csv, group.name, &now, &error)) {
    check.report = group.name + ": " + error;
    return check;
  }
  std::ostringstream report;
  const std::string mismatch = FingerprintMismatch(machine, NumericsFingerprint());
  check.bit_exact_compared = mismatch.empty();
  if (check.bit_exact_compared) {
    std::string diff;
    check.bit_exact_same = SameText(golden_text, golden, now, group.name, &diff);
    report << group.name << ": bit-exact: "
           << (check.bit_exact_same ? "identical, " + std::to_string(now.rows()) +
                                          " rows (seeds × iterations), every column"
                                    : "DIFFERENT: " + diff)
           << "\n";
  } else {
    report << group.name << ": bit-exact: not compared (" << mismatch << ")\n";
  }
  check.band_ok = true;
  for (const auto& column : spec.band_statistics) {
    if (!golden.Has(column) || !now.Has(column)) {
      check.band_ok = false;
      report << group.name << ": band: no column " << column << "\n";
      continue;
    }
    const SeedMean g = SeedMeanOf(golden, column), n = SeedMeanOf(now, column);
    const double half = g.HalfWidth(spec.band_alpha);
    const bool inside = n.seeds == g.seeds && std::abs(n.mean - g.mean) <= half;
    check.band_ok = check.band_ok && inside;
    if (n.seeds != g.seeds)
      report << group.name << ": band: " << column << ": " << n.seeds << " seeds, golden "
             << g.seeds << "\n";
    report << group.name << ": band: " << column << " (seed mean of per-seed means) "
           << Num(n.mean) << (inside ? " inside " : " OUTSIDE ") << "[" << Num(g.mean - half)
           << ", " << Num(g.mean + half) << "] (golden " << Num(g.mean) << ", sd " << Num(g.sd)
           << ", " << g.seeds << " seeds)\n";
  }
  check.report = report.str();
  return check;
}

}  // namespace cmerl
