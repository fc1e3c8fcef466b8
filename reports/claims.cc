#include "reports/claims.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "backends/base/one_line.h"
#include "backends/base/text_hash.h"
#include "data/atomic_file.h"
#include "reports/csv_table.h"
#include "reports/number_format.h"
#include "reports/report.h"

namespace cmerl {

namespace fs = std::filesystem;

namespace {

const std::set<std::string> kStatistics = {"final_return",          "mean_return",
                                           "samples_to_line",       "support_size",
                                           "seconds_per_iteration", "exponent"};
const std::set<std::string> kTests = {"at_least", "at_most", "beats", "every_pair", "monotone"};
const std::set<std::string> kKeys = {"id",        "section", "figure", "words",  "note",
                                     "statistic", "budget",  "stage",  "line",   "test",
                                     "threshold", "run",     "over",   "pairs",  "runs",
                                     "direction", "alpha",   "better"};

bool Fail(const std::string& where, const std::string& what, std::string* error) {
  *error = where + ": " + what;
  return false;
}

bool CheckRunName(const std::string& where, const std::string& run, std::string* error) {
  const auto slash = run.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == run.size() ||
      run.find('/', slash + 1) != std::string::npos)
    return Fail(where, "a run is 'experiment/run', got '" + run + "'", error);
  return true;
}

bool ParseClaim(const YAML::Node& n, const std::string& path, ClaimSpec* c, std::string* error) {
  std::string where = path;
  try {
    if (!n.IsMap()) return Fail(where, "each claim is a map", error);
    if (!n["id"]) return Fail(where, "a claim without 'id'", error);
    c->id = n["id"].as<std::string>();
    where = path + ": claim " + c->id;
    for (const auto& kv : n) {
      const std::string key = kv.first.as<std::string>();
      if (!kKeys.count(key)) return Fail(where, "unknown key '" + key + "'", error);
    }
    for (const char* key : {"section", "figure", "words", "statistic", "budget", "test"})
      if (!n[key]) return Fail(where, std::string("missing '") + key + "'", error);
    c->section = n["section"].as<std::string>();
    c->figure = n["figure"].as<std::string>();
    c->words = n["words"].as<std::string>();
    if (n["note"]) c->note = n["note"].as<std::string>();
    c->statistic = n["statistic"].as<std::string>();
    if (!kStatistics.count(c->statistic))
      return Fail(where, "unknown statistic '" + c->statistic + "'", error);
    c->budget = n["budget"].as<int>();
    if (c->budget < 200 || c->budget % 200 != 0)
      return Fail(where, "budget must be a positive multiple of 200 samples, got " +
                             std::to_string(c->budget), error);
    if (c->statistic == "seconds_per_iteration" || c->statistic == "exponent") {
      if (!n["stage"]) return Fail(where, "statistic " + c->statistic + " needs 'stage'", error);
      c->stage = n["stage"].as<std::string>();
    }
    if (c->statistic == "samples_to_line") {
      if (!n["line"]) return Fail(where, "samples_to_line needs 'line'", error);
      c->line = n["line"].as<double>();
    }
    if (c->statistic == "exponent" && c->budget < 1000)
      return Fail(where, "an exponent needs a budget of at least 1000 samples (3 points)", error);
    if (n["better"]) {
      c->better = n["better"].as<std::string>();
      if (c->better != "higher" && c->better != "lower")
        return Fail(where, "better must be higher or lower", error);
    }
    c->test = n["test"].as<std::string>();
    if (!kTests.count(c->test)) return Fail(where, "unknown test '" + c->test + "'", error);
    if (n["alpha"]) c->alpha = n["alpha"].as<double>();
    if (!(c->alpha > 0.0 && c->alpha <= 0.5))
      return Fail(where, "alpha must be in (0, 0.5]", error);
    auto run_list = [&](const YAML::Node& list, std::vector<std::string>* out) {
      if (!list.IsSequence() || list.size() == 0) return Fail(where, "an empty run list", error);
      for (const auto& r : list) {
        out->push_back(r.as<std::string>());
        if (!CheckRunName(where, out->back(), error)) return false;
      }
      return true;
    };
    if (c->test == "at_least" || c->test == "at_most") {
      if (!n["run"] || !n["threshold"])
        return Fail(where, c->test + " needs 'run' and 'threshold'", error);
      c->runs = {n["run"].as<std::string>()};
      c->threshold = n["threshold"].as<double>();
      if (!CheckRunName(where, c->runs[0], error)) return false;
    } else if (c->test == "beats") {
      if (!n["run"] || !n["over"]) return Fail(where, "beats needs 'run' and 'over'", error);
      c->pairs = {{n["run"].as<std::string>(), n["over"].as<std::string>()}};
    } else if (c->test == "every_pair") {
      if (!n["pairs"] || !n["pairs"].IsSequence() || n["pairs"].size() == 0)
        return Fail(where, "every_pair needs 'pairs: [[A, B], …]'", error);
      for (const auto& p : n["pairs"]) {
        if (!p.IsSequence() || p.size() != 2)
          return Fail(where, "each pair is [better, worse]", error);
        c->pairs.push_back({p[0].as<std::string>(), p[1].as<std::string>()});
      }
    } else {  // monotone
      if (!n["runs"] || !n["direction"])
        return Fail(where, "monotone needs 'runs' and 'direction'", error);
      if (!run_list(n["runs"], &c->runs)) return false;
      if (c->runs.size() < 2) return Fail(where, "monotone needs at least two runs", error);
      c->direction = n["direction"].as<std::string>();
      if (c->direction != "increasing" && c->direction != "decreasing")
        return Fail(where, "direction must be increasing or decreasing", error);
      // "Better" for a monotone claim is the direction, whatever the statistic: the pair
      // (r_{i+1}, r_i) for increasing, (r_i, r_{i+1}) for decreasing, oriented below.
      for (size_t i = 0; i + 1 < c->runs.size(); ++i)
        c->pairs.push_back({c->runs[i + 1], c->runs[i]});
    }
    for (const auto& [a, b] : c->pairs)
      if (!CheckRunName(where, a, error) || !CheckRunName(where, b, error)) return false;
  } catch (const YAML::Exception& e) {
    return Fail(where, std::string("malformed: ") + OneLine(e.what()), error);
  }
  return true;
}

}  // namespace

bool LoadClaimRegistry(const std::string& path, std::vector<ClaimSpec>* claims,
                       std::vector<UntestedClaim>* untested, std::string* error) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    return Fail(path, std::string("cannot read: ") + OneLine(e.what()), error);
  }
  if (!root.IsMap() || !root["claims"] || !root["claims"].IsSequence())
    return Fail(path, "needs a top-level list 'claims'", error);
  std::set<std::string> ids;
  claims->clear();
  for (const auto& n : root["claims"]) {
    ClaimSpec c;
    if (!ParseClaim(n, path, &c, error)) return false;
    if (!ids.insert(c.id).second) return Fail(path, "duplicate claim id '" + c.id + "'", error);
    claims->push_back(std::move(c));
  }
  if (untested) untested->clear();
  if (root["not_tested"]) {
    try {
      for (const auto& n : root["not_tested"]) {
        UntestedClaim u;
        for (const char* key : {"id", "section", "words", "reason"})
          if (!n[key]) return Fail(path, std::string("not_tested entry without '") + key + "'", error);
        u.id = n["id"].as<std::string>();
        u.section = n["section"].as<std::string>();
        u.words = n["words"].as<std::string>();
        u.reason = n["reason"].as<std::string>();
        if (!ids.insert(u.id).second) return Fail(path, "duplicate claim id '" + u.id + "'", error);
        if (untested) untested->push_back(std::move(u));
      }
    } catch (const YAML::Exception& e) {
      return Fail(path, std::string("not_tested: malformed: ") + e.what(), error);
    }
  }
  return true;
}

bool LoadHeadline(const std::string& path, Headline* out, std::string* error) {
  *out = Headline();
  try {
    const YAML::Node root = YAML::LoadFile(path);
    const YAML::Node h = root["headline"];
    if (!h) return true;
    const std::string where = path + ": headline";
    if (!h["title"] || !h["columns"] || !h["rows"])
      return Fail(where, "needs 'title', 'columns' and 'rows'", error);
    out->title = h["title"].as<std::string>();
    for (const auto& c : h["columns"]) {
      if (!c["experiment"] || !c["label"] || !c["budget"])
        return Fail(where, "each column needs 'experiment', 'label' and 'budget'", error);
      out->columns.push_back({c["experiment"].as<std::string>(), c["label"].as<std::string>(),
                              c["budget"].as<int>(), c["min_seeds"].as<int>(0)});
      if (out->columns.back().budget < 200 || out->columns.back().budget % 200 != 0)
        return Fail(where, "a budget must be a positive multiple of 200 samples", error);
      if (out->columns.back().min_seeds < 0 || out->columns.back().min_seeds > kMaxSeeds)
        return Fail(where, "min_seeds must be in [0, " + std::to_string(kMaxSeeds) + "]", error);
    }
    for (const auto& r : h["rows"]) {
      if (!r["run"] || !r["label"]) return Fail(where, "each row needs 'run' and 'label'", error);
      out->rows.push_back({r["run"].as<std::string>(), r["label"].as<std::string>()});
    }
  } catch (const YAML::Exception& e) {
    return Fail(path, std::string("headline: malformed: ") + OneLine(e.what()), error);
  }
  return true;
}

std::vector<std::string> ProfileDirs(const std::string& dir) {
  // An experiment directory holds experiment.json, or (made by --shard, not yet described)
  // run directories of seed_<s> directories.
  auto holds_experiments = [](const fs::path& d) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(d, ec)) {
      if (!e.is_directory()) continue;
      if (fs::exists(e.path() / "experiment.json")) return true;
      for (const auto& run : fs::directory_iterator(e.path(), ec))
        if (run.is_directory() && fs::exists(run.path() / "seed_1")) return true;
    }
    return false;
  };
  if (holds_experiments(dir)) return {dir};
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_directory() && holds_experiments(e.path())) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

namespace {

// Where profile directory `profile_dir` keeps the seeds of `run` ("experiment/run"): through
// experiment.json (a same_as run lives under the experiment that computes it), else directly.
fs::path RunDirIn(const std::string& profile_dir, const std::string& run,
                  SeedFileCache* cache) {
  const auto slash = run.find('/');
  const fs::path exp_dir = fs::path(profile_dir) / run.substr(0, slash);
  const std::string name = run.substr(slash + 1);
  const nlohmann::json* exp = cache->Experiment(exp_dir);
  if (exp && exp->contains("runs"))
    for (const auto& r : exp->at("runs"))
      if (r.value("name", "") == name) return RunResultsDir(exp_dir.string(), r);
  return exp_dir / name;
}

// The statistic of one seed's files; false (and no value) when the seed stops before the budget.
bool SeedStatistic(const ClaimSpec& c, const CsvTable& results, const CsvTable* timings,
                   double* value) {
  const int k = c.BudgetIteration();
  auto row_of = [k](const CsvTable& t) {
    for (int r = 0; r < t.rows(); ++r)
      if (t.Count("iteration", r) == k) return r;
    return -1;
  };
  const int at = row_of(results);
  if (at < 0) return false;
  if (c.statistic == "final_return") {
    *value = results.Number("return", at);
  } else if (c.statistic == "support_size") {
    *value = results.Number("support_size", at);
  } else if (c.statistic == "mean_return") {
    double sum = 0.0;
    int count = 0;
    for (int r = 0; r < results.rows(); ++r)
      if (results.Number("iteration", r) <= k) {
        sum += results.Number("return", r);
        ++count;
      }
    *value = sum / count;
  } else if (c.statistic == "samples_to_line") {
    *value = c.budget + 200.0;
    for (int r = 0; r < results.rows(); ++r) {
      const double it = results.Number("iteration", r);
      if (it <= k && results.Number("return", r) >= c.line) *value = std::min(*value, 200.0 * it);
    }
  } else {
    if (!timings || !timings->Has(c.stage)) return false;
    const int tat = row_of(*timings);
    if (tat < 0) return false;
    if (c.statistic == "seconds_per_iteration") {
      *value = timings->Number(c.stage, tat);
    } else {  // exponent: least squares of log seconds on log samples
      std::vector<double> x, y;
      for (int r = 0; r < timings->rows(); ++r) {
        const double it = timings->Number("iteration", r), s = timings->Number(c.stage, r);
        if (it * 200 >= 400 && it <= k && s > 0.0) {
          x.push_back(std::log(timings->Number("samples", r)));
          y.push_back(std::log(s));
        }
      }
      if (x.size() < 3) return false;
      const double n = x.size();
      double mx = 0, my = 0;
      for (size_t i = 0; i < x.size(); ++i) mx += x[i] / n, my += y[i] / n;
      double sxy = 0, sxx = 0;
      for (size_t i = 0; i < x.size(); ++i) {
        sxy += (x[i] - mx) * (y[i] - my);
        sxx += (x[i] - mx) * (x[i] - mx);
      }
      if (sxx <= 0.0) return false;
      *value = sxy / sxx;
    }
  }
  return std::isfinite(*value);
}

}  // namespace

bool RunStatistic(const std::vector<std::string>& profile_dirs, const ClaimSpec& claim,
                  const std::string& run, std::map<int, double>* values,
                  std::vector<std::string>* versions, std::string* error,
                  SeedFileCache* cache) {
  SeedFileCache own;
  if (!cache) cache = &own;
  const bool needs_timings =
      claim.statistic == "seconds_per_iteration" || claim.statistic == "exponent";
  // The seeds pooled must be one computation: the same parameters, defaults filled in (their
  // manifests' block; the config hash does not cover a changed default).
  std::string parameters;
  fs::path first;
  for (const auto& profile : profile_dirs) {
    const fs::path run_dir = RunDirIn(profile, run, cache);
    std::error_code ec;
    if (!fs::is_directory(run_dir, ec)) continue;
    std::vector<fs::path> seeds;
    for (const auto& e : fs::directory_iterator(run_dir, ec))
      if (e.is_directory() && e.path().filename().string().rfind("seed_", 0) == 0 &&
          fs::exists(e.path() / "manifest.json"))
        seeds.push_back(e.path());
    std::sort(seeds.begin(), seeds.end());
    for (const auto& dir : seeds) {
      const int seed = std::atoi(dir.filename().string().substr(5).c_str());
      if (seed < 1 || values->count(seed)) continue;
      const SeedFiles* files = cache->Seed(dir, needs_timings, error);
      if (!files) return false;
      double v;
      if (!SeedStatistic(claim, files->results, needs_timings ? &*files->timings : nullptr, &v))
        continue;
      (*values)[seed] = v;
      versions->push_back(files->code_version);
      if (!files->parameters) continue;
      const std::string& these = *files->parameters;
      if (first.empty()) {
        parameters = these;
        first = dir;
      } else if (these != parameters) {
        *error = run + ": " + first.string() + " and " + dir.string() +
                 " ran with different parameters (a default changed between them): remove " +
                 "the older seeds and run them again";
        return false;
      }
    }
  }
  return true;
}

namespace {

// The values of the last complete look: the first 5, 10, 15 or 20 (lowest seeds first), so that
// a claim is looked at only where the α split over the looks allows; below 5, all of them (a
// claim is undecided there anyway).
void AtLastLook(std::vector<double>* x) {
  const int n = static_cast<int>(x->size());
  if (n < kMinSeedsForVerdict) return;
  x->resize(std::min(kMaxSeeds, n - n % kMinSeedsForVerdict));
}

}  // namespace

ClaimResult DecideClaim(const ClaimSpec& claim,
                        const std::map<std::string, std::map<int, double>>& values) {
  ClaimResult out;
  out.spec = &claim;
  static const std::map<int, double> kNone;
  auto of = [&](const std::string& run) -> const std::map<int, double>& {
    const auto it = values.find(run);
    return it == values.end() ? kNone : it->second;
  };
  // Each look at the data decides at its share of the claim's α (claim_statistics.h).
  const double alpha = LookAlpha(claim.alpha);
  // +1: larger is the claim's direction; the statistic's own sign is restored for the estimate.
  double sign = 1.0;
  if (claim.test == "at_least" || claim.test == "at_most") {
    sign = claim.test == "at_least" ? 1.0 : -1.0;
    std::vector<double> x;
    for (const auto& [seed, v] : of(claim.runs[0])) x.push_back(sign * (v - claim.threshold));
    AtLastLook(&x);
    ClaimCell cell;
    cell.a = claim.runs[0];
    cell.t = OneSampleT(x, alpha);
    out.cells.push_back(cell);
  } else {
    // beats, every_pair: "better" per the statistic; monotone: the pairs are already ordered by
    // the direction, and "better" means larger for increasing.
    if (claim.test == "monotone") sign = claim.direction == "increasing" ? 1.0 : -1.0;
    else sign = claim.LowerIsBetter() ? -1.0 : 1.0;
    for (const auto& [a, b] : claim.pairs) {
      std::vector<double> d;
      const auto& vb = of(b);
      for (const auto& [seed, va] : of(a))
        if (const auto it = vb.find(seed); it != vb.end()) d.push_back(sign * (va - it->second));
      AtLastLook(&d);
      ClaimCell cell;
      cell.a = a;
      cell.b = b;
      cell.t = OneSampleT(d, alpha);
      out.cells.push_back(cell);
    }
  }
  std::vector<double> p;
  for (const auto& c : out.cells) p.push_back(c.t.p);
  const std::vector<bool> rejected = HolmRejects(p, alpha);
  // The level each cell's power estimate is computed at: Holm's first step (α / m), the
  // strictest any cell may face.
  const double cell_alpha = alpha / out.cells.size();
  out.seeds = out.cells.empty() ? 0 : out.cells.front().t.n;
  int weakest = 0, weakest_failing = -1;
  for (size_t i = 0; i < out.cells.size(); ++i) {
    ClaimCell& c = out.cells[i];
    c.rejected = rejected[i];
    c.verdict = DecideOriented(c.t, c.rejected);
    out.cells_hold += c.verdict == Verdict::kHolds;
    out.cells_fail += c.verdict == Verdict::kFails;
    if (c.verdict == Verdict::kUndecided) c.seeds_needed = SeedsToDecide(c.t, cell_alpha);
    out.seeds = std::min(out.seeds, c.t.n);
    // The weakest cell: the smallest oriented mean (unknown means count as weakest).
    const auto& w = out.cells[weakest].t;
    if (std::isnan(c.t.mean) || (!std::isnan(w.mean) && c.t.mean < w.mean)) weakest = i;
    if (c.verdict == Verdict::kFails &&
        (weakest_failing < 0 || c.t.mean < out.cells[weakest_failing].t.mean))
      weakest_failing = i;
  }
  // A failed claim shows the cell that failed it, whose interval is the evidence, even where
  // other cells have no seed yet.
  if (weakest_failing >= 0) weakest = weakest_failing;
  const int m = static_cast<int>(out.cells.size());
  if (out.cells_fail > 0) out.verdict = Verdict::kFails;
  else if (out.cells_hold == m) out.verdict = Verdict::kHolds;
  else out.verdict = Verdict::kUndecided;
  if (out.verdict == Verdict::kUndecided) {
    bool all_known = true;
    for (const auto& c : out.cells) {
      if (c.verdict != Verdict::kUndecided) continue;
      if (c.seeds_needed == 0) all_known = false;
      out.seeds_needed = std::max(out.seeds_needed, c.seeds_needed);
    }
    if (!all_known) out.seeds_needed = 0;
    if (out.seeds == 0) out.reason = "no seed at the budget";
    else if (out.seeds < kMinSeedsForVerdict)
      out.reason = "fewer than " + std::to_string(kMinSeedsForVerdict) + " seeds";
  }
  const TTest& w = out.cells[weakest].t;
  if (!std::isnan(w.mean)) {
    out.estimate_seeds = w.n;
    // Back to the statistic's orientation: the value itself for a threshold, else A − B.
    const double offset = claim.test == "at_least" || claim.test == "at_most" ? claim.threshold : 0.0;
    out.estimate = sign * w.mean + offset;
    out.has_interval = !std::isnan(w.lower);
    if (out.has_interval) {
      const double a = sign * w.lower + offset, b = sign * w.upper + offset;
      out.lower = std::min(a, b);
      out.upper = std::max(a, b);
    }
  }
  return out;
}

bool EvaluateClaims(const std::vector<std::string>& profile_dirs,
                    const std::vector<ClaimSpec>& claims, std::vector<ClaimResult>* results,
                    std::string* error) {
  results->clear();
  SeedFileCache cache;
  for (const auto& c : claims) {
    std::map<std::string, std::map<int, double>> values;
    std::vector<std::string> versions;
    for (const auto& r : c.AllRuns())
      if (!RunStatistic(profile_dirs, c, r, &values[r], &versions, error, &cache)) {
        *error = "claim " + c.id + ": " + *error;
        return false;
      }
    ClaimResult result = DecideClaim(c, values);
    for (const auto& [run, seeds] : values) result.run_seeds[run] = static_cast<int>(seeds.size());
    std::sort(versions.begin(), versions.end());
    versions.erase(std::unique(versions.begin(), versions.end()), versions.end());
    result.code_versions = std::move(versions);
    results->push_back(std::move(result));
  }
  return true;
}

std::string StatisticName(const ClaimSpec& c) {
  if (c.statistic == "support_size") return "support size";
  if (c.statistic == "samples_to_line") return "samples to " + Fixed(c.line, 0);
  if (c.statistic == "seconds_per_iteration") return c.stage;
  if (c.statistic == "exponent") return c.stage + " exponent";
  return c.statistic == "final_return" ? "final return" : "mean return";
}

std::string ClaimTestText(const ClaimSpec& c) {
  const std::string at = " at " + std::to_string(c.budget);
  const std::string stat = StatisticName(c) + at;
  if (c.test == "at_least") return c.runs[0] + " " + stat + " ≥ " + Significant(c.threshold, 4);
  if (c.test == "at_most") return c.runs[0] + " " + stat + " ≤ " + Significant(c.threshold, 4);
  if (c.test == "beats")
    return c.pairs[0].first + " better than " + c.pairs[0].second + ", " + stat + ", by seed";
  if (c.test == "every_pair")
    return "every pair of " + std::to_string(c.pairs.size()) + " (Holm), " + stat;
  return stat + " " + c.direction + " along " + std::to_string(c.runs.size()) +
         " runs (Holm over adjacent pairs)";
}

std::map<std::string, int> NextBatchSeeds(const std::vector<ClaimResult>& results) {
  std::map<std::string, int> want;
  for (const auto& r : results) {
    // The claim's last complete look, from the seeds its verdict read (a paired claim's: the
    // seeds both runs have), so that a run ahead of its partner waits for it, and the plan
    // stays the same while a batch's seeds finish one by one.
    const int look = r.seeds - r.seeds % kMinSeedsForVerdict;
    const int batch = r.verdict == Verdict::kUndecided && look < kMaxSeeds
                          ? std::min(kMaxSeeds, look + kMinSeedsForVerdict)
                          : 0;
    for (const auto& [run, have] : r.run_seeds) want[run] = std::max({want[run], have, batch});
  }
  return want;
}

namespace {

std::string Digits(const ClaimSpec& c, double x) {
  return Fixed(x, c.statistic == "samples_to_line" ? 0 : 2);
}

}  // namespace

std::string ClaimEstimateText(const ClaimResult& r) {
  if (r.estimate_seeds == 0) return "–";
  const ClaimSpec& c = *r.spec;
  std::string s = Digits(c, r.estimate);
  if (r.has_interval) s += " [" + Digits(c, r.lower) + ", " + Digits(c, r.upper) + "]";
  if (r.estimate_seeds != r.seeds) s += " (" + std::to_string(r.estimate_seeds) + " seeds)";
  return s;
}

std::string ClaimSeedsNeededText(const ClaimResult& r) {
  if (r.verdict != Verdict::kUndecided) return "";
  if (r.seeds_needed > 0) return std::to_string(r.seeds_needed);
  return r.seeds < 2 ? "≥ " + std::to_string(kMinSeedsForVerdict) : "> " + std::to_string(kMaxSeeds);
}

std::string ClaimCellsText(const ClaimResult& r) {
  if (r.cells.size() < 2) return "";
  return std::to_string(r.cells_hold) + "/" + std::to_string(r.cells.size()) + " hold, " +
         std::to_string(r.cells_fail) + " fail";
}

namespace {

// `s` and spaces to `width` characters (UTF-8 code points, so "–" and "≥" count one).
std::string Padded(const std::string& s, int width) {
  int chars = 0;
  for (unsigned char c : s) chars += (c & 0xC0) != 0x80;
  return s + std::string(std::max(1, width - chars), ' ');
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

}  // namespace

std::string VerdictCounts(const std::vector<ClaimResult>& results) {
  int holds = 0, fails = 0;
  for (const auto& r : results) {
    holds += r.verdict == Verdict::kHolds;
    fails += r.verdict == Verdict::kFails;
  }
  return std::to_string(holds) + " hold, " + std::to_string(fails) + " fail, " +
         std::to_string(static_cast<int>(results.size()) - holds - fails) + " undecided";
}

std::string UndecidedOutlook(const std::vector<ClaimResult>& results) {
  int last = 0, within = 0, beyond = 0, too_few = 0;
  for (const auto& r : results) {
    if (r.verdict != Verdict::kUndecided) continue;
    if (r.seeds >= kMaxSeeds)
      ++last;
    else if (r.seeds_needed > 0)
      ++within;
    else if (r.seeds < kMinSeedsForVerdict)
      ++too_few;
    else
      ++beyond;
  }
  const int undecided = last + within + beyond + too_few;
  if (undecided == 0) return "";
  const std::string max = std::to_string(kMaxSeeds);
  std::string parts;
  const auto add = [&parts](int count, const std::string& text) {
    if (count) parts += (parts.empty() ? "" : "; ") + std::to_string(count) + " " + text;
  };
  add(last, "at " + max + " seeds, the last look");
  add(within, "would be decided within " + max + " seeds");
  add(beyond, "would need more than " + max + " seeds");
  add(too_few, "have too few seeds at their budget to tell");
  return "Of the " + std::to_string(undecided) +
         " undecided, if their means and spreads stay as observed: " + parts + ".";
}

std::string ClaimsText(const std::vector<ClaimResult>& results) {
  std::string out;
  for (const auto& r : results) {
    const std::string needs = ClaimSeedsNeededText(r);
    out += Padded(r.spec->id, 35) + Padded(VerdictName(r.verdict), 10) +
           Padded(std::to_string(r.seeds) + " seeds", 10) + Padded(ClaimEstimateText(r), 27) +
           (needs.empty() ? "" : Padded("needs " + needs, 16)) + ClaimTestText(*r.spec) + "\n";
  }
  out += std::to_string(results.size()) + " claims: " + VerdictCounts(results) + " (" + LookConfidenceText(0.05) + " t-intervals over seeds: α = 0.05 over " +
         std::to_string(kLooks) + " looks; a verdict needs " +
         std::to_string(kMinSeedsForVerdict) + " seeds)\n";
  return out;
}

std::string ClaimsCsv(const std::vector<ClaimResult>& results) {
  std::string out =
      "id,section,figure,statistic,budget,test,alpha,verdict,seeds,estimate,lower,upper,"
      "cells,cells_hold,cells_fail,seeds_needed,reason,code_versions,words\n";
  for (const auto& r : results) {
    const ClaimSpec& c = *r.spec;
    std::string versions;
    for (const auto& v : r.code_versions) versions += (versions.empty() ? "" : " ") + v;
    out += CsvField(c.id) + "," + CsvField(c.section) + "," + CsvField(c.figure) + "," +
           CsvField(StatisticName(c)) + "," + std::to_string(c.budget) + "," + c.test + "," +
           Significant(c.alpha, 4) + "," + VerdictName(r.verdict) + "," +
           std::to_string(r.seeds) + "," +
           (r.estimate_seeds ? Significant(r.estimate, 6) : "") + "," +
           (r.has_interval ? Significant(r.lower, 6) : "") + "," +
           (r.has_interval ? Significant(r.upper, 6) : "") + "," +
           std::to_string(r.cells.size()) + "," + std::to_string(r.cells_hold) + "," +
           std::to_string(r.cells_fail) + "," + CsvField(ClaimSeedsNeededText(r)) + "," +
           CsvField(r.reason) + "," + CsvField(versions) + "," + CsvField(c.words) + "\n";
  }
  return out;
}

namespace {

std::string MdCell(std::string s) {
  for (size_t i = 0; (i = s.find('|', i)) != std::string::npos; i += 2) s.replace(i, 1, "\\|");
  for (auto& ch : s)
    if (ch == '\n') ch = ' ';
  return s;
}

}  // namespace

bool HeadlineMarkdown(const Headline& h, const std::vector<std::string>& profile_dirs,
                      std::string* out, std::string* error) {
  out->clear();
  if (h.columns.empty()) return true;
  std::string md = "## " + h.title + "\n\n| method |";
  std::string rule = "|---|";
  for (const auto& c : h.columns) {
    md += " " + MdCell(c.label) + ", at " + std::to_string(c.budget) + " |";
    rule += "---|";
  }
  md += "\n" + rule + "\n";
  for (const auto& [run, label] : h.rows) {
    md += "| " + MdCell(label) + " |";
    for (const auto& c : h.columns) {
      ClaimSpec spec;
      spec.statistic = "final_return";
      spec.budget = c.budget;
      std::map<int, double> values;
      std::vector<std::string> versions;
      if (!RunStatistic(profile_dirs, spec, c.experiment + "/" + run, &values, &versions, error))
        return false;
      std::vector<double> x;
      for (const auto& [seed, v] : values) x.push_back(v);
      const TTest t = OneSampleT(x, 0.05);
      if (t.n == 0) md += " – |";
      else if (t.n == 1) md += " " + Fixed(t.mean) + " (1 seed) |";
      else
        md += " " + Fixed(t.mean) + " [" + Fixed(t.lower) + ", " + Fixed(t.upper) + "] (" +
              std::to_string(t.n) + " seeds) |";
    }
    md += "\n";
  }
  *out = md + "\nThe mean final return over seeds with its 95 % t-interval; – where no seed has "
              "reached the budget.\n\n";
  return true;
}

std::string ClaimsMarkdown(const std::vector<ClaimResult>& results,
                           const std::vector<UntestedClaim>& untested,
                           const std::string& headline_markdown,
                           const std::vector<std::string>& profile_dirs) {
  std::string out =
      "# The thesis's claims, decided from the evidence store\n\n"
      "Generated by `make claims` (`cmerl claims --results data/results --format markdown`) "
      "from the claims registry `data/reference/claims.yaml` and the runs committed under "
      "`data/results/`; a test fails when this page differs from what they generate. Do not "
      "edit it by hand.\n\n"
      "Each claim names its runs, statistic, test and α before any result is read. The "
      "estimate is the run's statistic, or the difference between the two runs paired by "
      "seed, with its Student-t interval over seeds at the level that decides it: the claim's "
      "α = 0.05 is split over the " + std::to_string(kLooks) + " looks at " +
      std::to_string(kMinSeedsForVerdict) + ", 10, 15 and " + std::to_string(kMaxSeeds) +
      " seeds, so the interval is " + LookConfidenceText(0.05) +
      ". A grid claim shows its weakest cell (a failed one, the weakest cell that fails it, "
      "with that cell's seeds where they are not the claim's) and is decided cell by cell "
      "with Holm's correction. A claim **holds** when the "
      "interval excludes what contradicts it, **fails** when it excludes the claim, and is "
      "**undecided** otherwise or below " +
      std::to_string(kMinSeedsForVerdict) +
      " seeds. *Needs* is the seeds that would decide an undecided claim if its mean and "
      "spread stayed as observed (capped at " +
      std::to_string(kMaxSeeds) +
      "). Budgets are samples at 200 per iteration. Statistics, tests and their definitions: "
      "[reproduce.md](reproduce.md#claims).\n\n";
  out += "**" + std::to_string(results.size()) + " claims: " + VerdictCounts(results) + ".** " +
         UndecidedOutlook(results) + "\n\n";
  out += headline_markdown;
  out += "## The claims\n\n| claim | thesis | verdict | seeds | estimate [" +
         LookConfidenceText(0.05) + "] | needs | what is tested |\n|---|---|---|---|---|---|---|\n";
  for (const auto& r : results) {
    const ClaimSpec& c = *r.spec;
    std::string verdict = std::string("**") + VerdictName(r.verdict) + "**";
    if (!r.reason.empty()) verdict += " (" + r.reason + ")";
    std::string tested = ClaimTestText(c);
    if (!ClaimCellsText(r).empty()) tested += "; " + ClaimCellsText(r);
    out += "| `" + c.id + "` | §" + MdCell(c.section) + ", " +
           (c.figure.rfind("Table", 0) == 0 ? "" : "fig. ") + MdCell(c.figure) + ": “" +
           MdCell(c.words) + "” | " + verdict + " | " + std::to_string(r.seeds) + " | " +
           ClaimEstimateText(r) + " | " + ClaimSeedsNeededText(r) + " | " + MdCell(tested) + " |\n";
  }
  if (!untested.empty()) {
    out += "\n## Claims no test here decides\n\n| claim | thesis | why |\n|---|---|---|\n";
    for (const auto& u : untested)
      out += "| `" + u.id + "` | §" + MdCell(u.section) + ": “" + MdCell(u.words) + "” | " +
             MdCell(u.reason) + " |\n";
  }
  // What the page was generated from: the code versions behind the verdicts, and a digest of
  // every committed results file, so that an edit of any row changes this page.
  std::set<std::string> versions;
  for (const auto& r : results) versions.insert(r.code_versions.begin(), r.code_versions.end());
  std::string all, listing;
  int files = 0;
  for (const auto& profile : profile_dirs) {
    std::vector<fs::path> paths;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(profile, ec);
         it != fs::recursive_directory_iterator(); it.increment(ec))
      if (it->path().filename() == "results.csv") paths.push_back(it->path());
    std::sort(paths.begin(), paths.end());
    for (const auto& p : paths) {
      all += fs::relative(p, profile).string() + "\n" + ReadFileText(p.string());
      ++files;
    }
    listing += (listing.empty() ? "" : ", ") + fs::path(profile).filename().string();
  }
  out += "\n## Evidence\n\n" + std::to_string(files) + " results files in the profiles " +
         (listing.empty() ? std::string("(none)") : listing) + "; digest " + Fnv1aHex(all) +
         ". Code versions behind the verdicts:";
  if (versions.empty()) out += " none";
  for (const auto& v : versions) out += " `" + v + "`";
  out += ".\n";
  return out;
}

std::string FigureVerdicts(const std::vector<ClaimResult>& results, const std::string& figure) {
  int counts[3] = {0, 0, 0};
  for (const auto& r : results)
    if (r.spec->figure == figure) ++counts[static_cast<int>(r.verdict)];
  std::string out;
  const char* names[3] = {"holds", "fails", "undecided"};
  for (int v = 0; v < 3; ++v)
    if (counts[v]) out += (out.empty() ? "" : ", ") + std::to_string(counts[v]) + " " + names[v];
  return out;
}

}  // namespace cmerl
