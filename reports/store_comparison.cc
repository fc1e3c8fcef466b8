#include "reports/store_comparison.h"

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "backends/base/text_hash.h"
#include "data/atomic_file.h"
#include "reports/html_text.h"
#include "reports/report.h"

namespace cmerl {

namespace fs = std::filesystem;

std::string SeedIdentity(const std::string& config_hash, int seed,
                         const std::string& parameters_json) {
  // Parsed and printed again, so that the key order and number format are nlohmann's own,
  // whichever writer made the text.
  const auto parsed = nlohmann::json::parse(parameters_json, nullptr, false);
  return config_hash + " " + std::to_string(seed) + " " +
         Fnv1aHex(parsed.is_discarded() ? std::string() : parsed.dump());
}

bool IndexFinishedSeeds(const std::string& root, std::multimap<std::string, FinishedSeed>* out,
                        std::string* error) {
  std::error_code ec;
  if (!fs::is_directory(root, ec)) return true;
  for (auto it = fs::recursive_directory_iterator(root, ec);
       it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it->path().filename() != "manifest.json") continue;
    const fs::path dir = it->path().parent_path();
    // A seed reused from a store (reproduce --reuse-store) is a copy, not a rerun.
    if (dir.filename().string().rfind("seed_", 0) != 0 || !fs::exists(dir / "results.csv") ||
        fs::exists(dir / "reused_from"))
      continue;
    nlohmann::json m;
    if (!ReadJson(it->path(), &m, error)) return false;
    const std::string key = SeedIdentity(m.value("config_hash", ""), m.value("seed", 0),
                                         m.value("parameters", nlohmann::json()).dump());
    out->insert({key, {m.value("build_fingerprint", ""), dir}});
  }
  return true;
}

bool CompareWithStore(const std::string& results_dir, const std::string& store_dir,
                      StoreComparison* out, std::string* error) {
  *out = StoreComparison();
  std::multimap<std::string, FinishedSeed> rerun, store;
  if (!IndexFinishedSeeds(results_dir, &rerun, error) ||
      !IndexFinishedSeeds(store_dir, &store, error))
    return false;
  for (const auto& [key, r] : rerun) {
    // The store's own files are not a rerun of themselves.
    if (fs::weakly_canonical(r.dir).string().rfind(fs::weakly_canonical(store_dir).string(), 0) == 0)
      continue;
    const auto [lo, hi] = store.equal_range(key);
    if (lo == hi) {
      ++out->not_in_store;
      continue;
    }
    const FinishedSeed* same = nullptr;
    for (auto it = lo; it != hi; ++it)
      if (!r.fingerprint.empty() && it->second.fingerprint == r.fingerprint) same = &it->second;
    if (!same) {
      ++out->other_build;
      continue;
    }
    if (ReadFileText((r.dir / "results.csv").string()) ==
        ReadFileText((same->dir / "results.csv").string()))
      ++out->identical;
    else
      out->differ.push_back(r.dir.string());
  }
  return true;
}

std::string StoreComparisonHtml(const StoreComparison& c, const std::string& store_dir) {
  std::ostringstream o;
  o << "<h2 id='store'>Compared with the evidence store</h2><p>Each finished seed here whose "
       "config, seed and parameters are also in <code>"
    << Html(store_dir) << "</code>, made by the same build (compiler, ISA, Eigen, libtorch, "
       "CPU, threads), must give the same results.csv bytes: <b>"
    << c.identical << " identical</b>, <b class='" << (c.differ.empty() ? "met" : "notmet")
    << "'>" << c.differ.size() << " differ</b>; " << c.other_build
    << " stored only from another build (not comparable bit for bit); " << c.not_in_store
    << " not in the store.</p>\n";
  if (!c.differ.empty()) {
    o << "<ul class='notmet'>";
    for (const auto& d : c.differ) o << "<li><code>" << Html(d) << "</code></li>";
    o << "</ul>\n";
  }
  return o.str();
}

}  // namespace cmerl
