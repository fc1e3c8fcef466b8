#include "reports/seed_files.h"

#include "reports/report.h"

namespace cmerl {

namespace fs = std::filesystem;

const SeedFiles* SeedFileCache::Seed(const fs::path& dir, bool timings, std::string* error) {
  auto it = seeds_.find(dir);
  if (it == seeds_.end()) {
    SeedFiles files;
    if (!CsvTable::Read((dir / "results.csv").string(), &files.results, error)) return nullptr;
    nlohmann::json manifest;
    std::string unreadable;  // a manifest that cannot be read labels its seed "unknown"
    if (ReadJson(dir / "manifest.json", &manifest, &unreadable)) {
      files.code_version = manifest.value("code_version", "unknown");
      if (manifest.contains("parameters")) files.parameters = manifest["parameters"].dump();
    }
    it = seeds_.emplace(dir, std::move(files)).first;
  }
  SeedFiles& files = it->second;
  if (timings && !files.timings) {
    CsvTable t;
    if (!CsvTable::Read((dir / "timings.csv").string(), &t, error)) return nullptr;
    files.timings = std::move(t);
  }
  return &files;
}

const nlohmann::json* SeedFileCache::Experiment(const fs::path& experiment_dir) {
  auto it = experiments_.find(experiment_dir);
  if (it == experiments_.end()) {
    std::optional<nlohmann::json> exp;
    nlohmann::json j;
    std::string ignored;
    const fs::path file = experiment_dir / "experiment.json";
    if (fs::exists(file) && ReadJson(file, &j, &ignored)) exp = std::move(j);
    it = experiments_.emplace(experiment_dir, std::move(exp)).first;
  }
  return it->second ? &*it->second : nullptr;
}

}  // namespace cmerl
