#pragma once
// Every reported return as a regression check: a rerun's seeds against the evidence store's.
// A seed of `results_dir` (…/seed_<s>/ with results.csv and manifest.json) is matched with the
// store's seeds of the same identity (SeedIdentity); where one also has the same build
// fingerprint (compiler, ISA, Eigen, libtorch, CPU, threads: the manifest's
// build_fingerprint), the two results.csv must be the same bytes.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace cmerl {

// A seed's identity, "config-hash seed parameters-hash": the parameters are the manifest's
// block (every section's, declared defaults filled in; the text of its JSON), so that a seed
// run before a default changed (which the config hash does not cover) is another run than one
// after it. Two seeds of one identity are meant to be the same computation.
std::string SeedIdentity(const std::string& config_hash, int seed,
                         const std::string& parameters_json);

// The finished seeds under `root` (…/seed_<s>/ with results.csv and manifest.json; not those
// reused from a store), keyed by SeedIdentity: their directories and build fingerprints.
struct FinishedSeed {
  std::string fingerprint;
  std::filesystem::path dir;
};
bool IndexFinishedSeeds(const std::string& root, std::multimap<std::string, FinishedSeed>* out,
                        std::string* error);

struct StoreComparison {
  int identical = 0;
  std::vector<std::string> differ;  // the rerun's seed directories whose bytes differ
  int other_build = 0;              // in the store only from another build: not comparable
  int not_in_store = 0;             // no stored seed of that config and seed
};

bool CompareWithStore(const std::string& results_dir, const std::string& store_dir,
                      StoreComparison* out, std::string* error);

// The report's section: the counts, and every run that differs, by name.
std::string StoreComparisonHtml(const StoreComparison& c, const std::string& store_dir);

}  // namespace cmerl
