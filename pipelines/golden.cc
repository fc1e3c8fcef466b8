#include "pipelines/golden.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "data/atomic_file.h"
#include "pipelines/run_loop.h"
#include "pipelines/run_output.h"
#include "reports/csv_table.h"

namespace cmerl {

namespace fs = std::filesystem;

std::string GoldenDir() { return std::string(CMERL_SOURCE_DIR) + "/data/reference/golden"; }

bool LoadGoldenRuns(const std::string& dir, std::vector<GoldenRun>* runs, std::string* error) {
  const fs::path spec = fs::path(dir) / "runs.yaml";
  runs->clear();
  try {
    const YAML::Node root = YAML::LoadFile(spec.string());
    for (const auto& base : root["bases"])
      for (const auto& algorithm : root["algorithms"])
        for (const auto& seed : root["seeds"]) {
          YAML::Node node = YAML::Clone(base.second);
          node["experiment"] = "golden";
          node["algorithm"] = algorithm.as<std::string>();
          node["seed"] = seed.as<int>();
          node["iterations"] = root["iterations"].as<int>();
          GoldenRun run;
          run.name = base.first.as<std::string>() + "_" + algorithm.as<std::string>() + "_seed" +
                     std::to_string(seed.as<int>());
          if (!ParseRunConfig(node, &run.config, error)) {
            *error = spec.string() + ": " + run.name + ": " + *error;
            return false;
          }
          runs->push_back(std::move(run));
        }
  } catch (const YAML::Exception& e) {
    *error = spec.string() + ": " + e.what();
    return false;
  }
  if (runs->empty()) {
    *error = spec.string() + ": no runs";
    return false;
  }
  return true;
}

std::string InstructionSet() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, vendor = "?", model = "?";
  std::set<std::string> flags;
  // Extensions that change which kernels Eigen (-march=native) and OpenBLAS use.
  const std::set<std::string> relevant = {
      "sse4_2", "avx", "avx2", "fma", "f16c", "avx512f", "avx512dq", "avx512cd", "avx512bw",
      "avx512vl", "avx512ifma", "avx512vbmi", "avx512_vnni", "avx512_bf16", "avx512_fp16",
      "amx_tile"};
  while (std::getline(in, line)) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string key = line.substr(0, colon);
    key.erase(key.find_last_not_of(" \t") + 1);
    const std::string value = colon + 2 <= line.size() ? line.substr(colon + 2) : "";
    if (key == "vendor_id") vendor = value;
    if (key == "model name") model = value;
    if (key == "flags") {
      std::stringstream ss(value);
      for (std::string f; ss >> f;)
        if (relevant.count(f)) flags.insert(f);
      break;  // the first processor speaks for all
    }
  }
  std::string out = vendor + " | " + model + " |";
  for (const auto& f : flags) out += " " + f;
  return out;
}

namespace {

bool RunCsv(const GoldenRun& run, std::string* csv, std::string* error) {
  RunResult result;
  if (!RunExplorativePseudoPi(run.config, nullptr, &result, error)) return false;
  *csv = ResultsCsv(run.config, result);
  return true;
}

bool ReadMachine(const std::string& dir, std::string* isa) {
  try {
    std::ifstream in(fs::path(dir) / "machine.json");
    *isa = nlohmann::json::parse(in).at("instruction_set");
    return true;
  } catch (...) {
    return false;
  }
}

}  // namespace

bool WriteGolden(const std::string& dir, const GoldenRun& run, std::string* error) {
  std::string csv;
  if (!RunCsv(run, &csv, error)) return false;
  nlohmann::ordered_json machine;
  machine["instruction_set"] = InstructionSet();
  machine["threads"] = 1;
  machine["note"] = "made by `make golden`; compared only on the same instruction set";
  return WriteFileAtomically((fs::path(dir) / (run.name + ".csv")).string(), csv, error) &&
         WriteFileAtomically((fs::path(dir) / "machine.json").string(), machine.dump(2) + "\n",
                             error);
}

GoldenCheck CheckGolden(const std::string& dir, const GoldenRun& run, std::string* report) {
  std::string isa;
  if (!ReadMachine(dir, &isa)) {
    *report = "no readable " + dir + "/machine.json: make golden";
    return GoldenCheck::kDifferent;
  }
  if (isa != InstructionSet()) {
    *report = "goldens were made on '" + isa + "', this machine is '" + InstructionSet() +
              "': bits would differ for reasons other than the code (make golden here to compare)";
    return GoldenCheck::kOtherMachine;
  }
  CsvTable golden, now;
  std::string csv, error;
  if (!CsvTable::Read((fs::path(dir) / (run.name + ".csv")).string(), &golden, &error)) {
    *report = error;
    return GoldenCheck::kDifferent;
  }
  if (!RunCsv(run, &csv, &error)) {
    *report = run.name + ": " + error;
    return GoldenCheck::kDifferent;
  }
  if (!CsvTable::Parse(csv, run.name, &now, &error)) {
    *report = error;
    return GoldenCheck::kDifferent;
  }
  if (now.rows() != golden.rows()) {
    *report = run.name + ": " + std::to_string(now.rows()) + " iterations, golden has " +
              std::to_string(golden.rows());
    return GoldenCheck::kDifferent;
  }
  std::ostringstream diff;
  for (int r = 0; r < now.rows(); ++r)
    for (const char* column : {"samples", "return"})
      if (now.Text(column, r) != golden.Text(column, r))
        diff << run.name << ": iteration " << now.Text("iteration", r) << " " << column << " "
             << now.Text(column, r) << ", golden " << golden.Text(column, r) << "\n";
  *report = diff.str();
  if (!report->empty()) return GoldenCheck::kDifferent;
  *report = run.name + ": " + std::to_string(now.rows()) + " iterations, returns identical (final " +
            now.Text("return", now.rows() - 1) + ")";
  return GoldenCheck::kSame;
}

}  // namespace cmerl
