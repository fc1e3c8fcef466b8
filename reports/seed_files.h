#pragma once
// A seed's files as the claims read them, each file read once per SeedFileCache. The registry
// names most runs in several claims (a PCME grid's runs in four or five, chapter 7's in two),
// so one evaluation of every claim read each seed's results.csv about eight times over, and
// each experiment.json once per run it looked up.
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "reports/csv_table.h"

namespace cmerl {

struct SeedFiles {
  CsvTable results;
  std::optional<CsvTable> timings;         // read on the first claim that needs it
  std::string code_version = "unknown";    // "unknown" when the manifest cannot be read
  std::optional<std::string> parameters;   // the manifest's "parameters" block, dumped
};

class SeedFileCache {
 public:
  // The files of the seed directory `dir` (timings.csv too with `timings`), read on the first
  // call that needs them; nullptr with one line when a CSV cannot be read.
  const SeedFiles* Seed(const std::filesystem::path& dir, bool timings, std::string* error);
  // `experiment_dir`/experiment.json, read once; nullptr when absent or unreadable.
  const nlohmann::json* Experiment(const std::filesystem::path& experiment_dir);

 private:
  std::map<std::filesystem::path, SeedFiles> seeds_;
  std::map<std::filesystem::path, std::optional<nlohmann::json>> experiments_;
};

}  // namespace cmerl
