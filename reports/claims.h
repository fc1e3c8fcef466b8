#pragma once
// The thesis's claims, decided from saved results. The registry (data/reference/claims.yaml)
// fixes, before any result is read, each claim's runs, statistic, test and α; the evidence is
// every finished seed of those runs under one or more profile directories (the evidence store
// data/results/<profile>/… or a `cmerl reproduce` results tree).
//
// Statistics, one value per seed, read at the claim's budget (samples, nominal: 200 new
// transitions per iteration, so the budget's iteration is budget / 200; a quadrocopter episode
// that crashes collects fewer):
//   final_return            the return of the budget's iteration;
//   mean_return             the mean return of iterations 1 … budget / 200 (the area under the
//                           learning curve: sample efficiency);
//   support_size            the model's support |S'| or |C| at the budget's iteration;
//   samples_to_line         200 × the first iteration whose return reaches `line`, and
//                           budget + 200 when none does by the budget (censored);
//   seconds_per_iteration   the `stage` column of timings.csv at the budget's iteration;
//   exponent                the slope of log seconds (`stage`) against log samples over the
//                           iterations with 400 ≤ nominal samples ≤ budget (thesis Table 7.1's
//                           per-iteration complexity).
// Tests (claim_statistics.h): at_least / at_most a threshold; beats (A better than B, paired by
// seed; returns and support sizes higher is better, samples and seconds lower, unless the
// claim's `better` says); every_pair (each listed pair a beats, Holm over the pairs); monotone (each adjacent pair of the listed runs in `direction`,
// Holm over the pairs).
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "reports/claim_statistics.h"
#include "reports/seed_files.h"

namespace cmerl {

// A claim's budget is in samples; the loop collects n_new = 200 per iteration (§3.1.6).
constexpr int kSamplesPerIteration = 200;

struct ClaimSpec {
  std::string id, section, figure, words, note;
  // final_return | mean_return | samples_to_line | support_size | seconds_per_iteration | exponent
  std::string statistic;
  int budget = 0;         // samples
  std::string stage;      // timings.csv column, for seconds_per_iteration and exponent
  double line = 0.0;      // samples_to_line
  std::string test;       // at_least | at_most | beats | every_pair | monotone
  double threshold = 0.0;       // at_least, at_most
  std::vector<std::string> runs;  // "experiment/run": one (at_least, at_most) or the monotone order
  // beats (one pair), every_pair, monotone (adjacent pairs, filled by the loader): each pair's
  // first run is claimed better than its second.
  std::vector<std::pair<std::string, std::string>> pairs;
  // Every run the claim names, once each, sorted.
  std::vector<std::string> AllRuns() const {
    std::set<std::string> all(runs.begin(), runs.end());
    for (const auto& [a, b] : pairs) all.insert({a, b});
    return {all.begin(), all.end()};
  }
  std::string direction;  // monotone: increasing | decreasing
  double alpha = 0.05;
  std::string better;  // "higher" | "lower": overrides the statistic's own sense of better
  int BudgetIteration() const { return budget / kSamplesPerIteration; }
  bool LowerIsBetter() const {
    if (!better.empty()) return better == "lower";
    return statistic != "final_return" && statistic != "mean_return" && statistic != "support_size";
  }
};

// A claim the registry lists but no test here can decide, with the reason.
struct UntestedClaim {
  std::string id, section, words, reason;
};

// Reads and checks the registry: one line naming the claim and the key on an unknown key,
// statistic, test or direction, a missing field, a budget that is not a positive multiple of
// 200, α outside (0, 0.5], or a duplicate id.
bool LoadClaimRegistry(const std::string& path, std::vector<ClaimSpec>* claims,
                       std::vector<UntestedClaim>* untested, std::string* error);

// The profile directories under `dir`: `dir` itself when it holds experiment directories
// (<dir>/<experiment>/experiment.json or <dir>/<experiment>/<run>/seed_1), else each such child (the store's data/results/<profile>),
// sorted by name.
std::vector<std::string> ProfileDirs(const std::string& dir);

// One cell of a claim: a comparison of two runs (beats, every_pair, monotone) or one run
// against the threshold (at_least, at_most; `b` empty). `t` is on oriented values (positive:
// the claim's direction), at the claim's α.
struct ClaimCell {
  std::string a, b;
  TTest t;
  bool rejected = false;  // its null rejected (Holm over the claim's cells)
  Verdict verdict = Verdict::kUndecided;
  int seeds_needed = 0;
};

struct ClaimResult {
  const ClaimSpec* spec = nullptr;
  Verdict verdict = Verdict::kUndecided;
  int seeds = 0;  // the fewest seeds behind any cell
  // The estimate and its (1 − α) interval, in the statistic's own orientation: the run's value
  // (at_least, at_most) or the difference A − B; for a grid, its weakest cell's (of a failed
  // grid, its weakest failing cell's), from that cell's seeds.
  double estimate = 0.0, lower = 0.0, upper = 0.0;
  bool has_interval = false;
  int estimate_seeds = 0;  // 0: no estimate
  int cells_hold = 0, cells_fail = 0;
  // Undecided: the seeds a power estimate says would decide it (the largest over its undecided
  // cells), 0 for "more than 20" or unknown.
  int seeds_needed = 0;
  std::string reason;  // why undecided, when not the interval: "no seed reached the budget", …
  std::vector<ClaimCell> cells;
  std::vector<std::string> code_versions;  // of the manifests behind it, sorted, distinct
  std::map<std::string, int> run_seeds;     // per run it names: the seeds at its budget
};

// The seeds each run should have for the claims, from their verdicts: the runs of a claim
// still undecided get its next batch (the claim's last complete look, a multiple of
// kMinSeedsForVerdict of the seeds its verdict read, plus one batch, at most kMaxSeeds); a run
// keeps the seeds it has. The largest over the claims naming it; runs no claim names are absent.
std::map<std::string, int> NextBatchSeeds(const std::vector<ClaimResult>& results);

// A table of one statistic (the final return at each column's budget) for named runs of
// several experiments: the README's headline, chapter 7's comparison, from the registry's
// optional `headline:` section.
struct Headline {
  struct Column {
    std::string experiment, label;
    int budget = 0;
    // The seeds the paper profile gives each of the column's runs at least, whatever their
    // claims' verdicts: a headline cell is quoted with its interval, so it needs enough seeds
    // to be worth quoting. 0: the claims' seeds only.
    int min_seeds = 0;
  };
  std::string title;
  std::vector<Column> columns;
  std::vector<std::pair<std::string, std::string>> rows;  // run name, label
};
// Empty (no columns) when the registry has no headline; one line on a malformed one.
bool LoadHeadline(const std::string& path, Headline* out, std::string* error);
// Each cell: the mean final return with its 95 % t-interval (from 2 seeds) and the seeds at the
// budget, "–" when none reached it.
bool HeadlineMarkdown(const Headline& h, const std::vector<std::string>& profile_dirs,
                      std::string* out, std::string* error);

// Per-seed values of a run's statistic, keyed by seed, from the first profile directory that
// has the seed finished and at the budget; `versions` gains the manifests' code versions.
// False, with one line, when two of the seeds read ran with different parameters (manifests'
// "parameters" blocks): a store must not pool two computations as one run. `cache`, shared
// by the calls of one evaluation, reads each seed's files once (none: a cache of this call's).
bool RunStatistic(const std::vector<std::string>& profile_dirs, const ClaimSpec& claim,
                  const std::string& run, std::map<int, double>* values,
                  std::vector<std::string>* versions, std::string* error,
                  SeedFileCache* cache = nullptr);

// Decides one claim from per-seed values of each run it names (the oriented tests above), at its
// last complete look: the first 5, 10, 15 or 20 seeds (paired: of those both runs have); the
// seeds beyond it wait for their batch to complete.
ClaimResult DecideClaim(const ClaimSpec& claim,
                        const std::map<std::string, std::map<int, double>>& values);

// Every claim, from the profile directories' seeds.
bool EvaluateClaims(const std::vector<std::string>& profile_dirs,
                    const std::vector<ClaimSpec>& claims, std::vector<ClaimResult>* results,
                    std::string* error);

// Pieces of every rendering: the statistic's name ("final return", "planning_seconds
// exponent"), what is tested in words ("fig3_1/ks final return at 2000 ≥ 40"), the estimate
// with its interval, the seeds needed ("18", "> 20", "≥ 5"; empty when decided), and a grid's
// cells ("3/18 hold, 0 fail"; empty for one cell).
std::string StatisticName(const ClaimSpec& c);
std::string ClaimTestText(const ClaimSpec& c);
std::string ClaimEstimateText(const ClaimResult& r);
std::string ClaimSeedsNeededText(const ClaimResult& r);
std::string ClaimCellsText(const ClaimResult& r);

// "6 hold, 13 fail, 91 undecided": the verdicts' counts, as every rendering gives them.
std::string VerdictCounts(const std::vector<ClaimResult>& results);

// What more seeds can do for the undecided claims: how many are at the last look (kMaxSeeds),
// would be decided within it or need more than it if their mean and spread stayed as observed
// (seeds_needed), or have too few seeds at their budget to tell. "" when none is undecided.
std::string UndecidedOutlook(const std::vector<ClaimResult>& results);

// The table for the terminal, claims.csv (a row per claim), and docs/claims.md.
std::string ClaimsText(const std::vector<ClaimResult>& results);
std::string ClaimsCsv(const std::vector<ClaimResult>& results);
std::string ClaimsMarkdown(const std::vector<ClaimResult>& results,
                           const std::vector<UntestedClaim>& untested,
                           const std::string& headline_markdown,
                           const std::vector<std::string>& profile_dirs);

// "3 holds, 1 undecided": the verdicts of the claims on thesis figure `figure`, for captions.
std::string FigureVerdicts(const std::vector<ClaimResult>& results, const std::string& figure);

}  // namespace cmerl
