#include "reports/claims.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "reports/claim_statistics.h"

namespace cmerl {
namespace {

namespace fs = std::filesystem;

// References computed by hand and checked with SciPy 1.10 (stats.ttest_1samp, stats.t.interval).
TEST(ClaimStatistics, OneSampleTMatchesAHandComputedInterval) {
  // mean 3, sd √2.5, se 0.70711, t_{0.975,4} = 2.7764451.
  const TTest t = OneSampleT({1, 2, 3, 4, 5}, 0.05);
  EXPECT_EQ(t.n, 5);
  EXPECT_DOUBLE_EQ(t.mean, 3.0);
  EXPECT_NEAR(t.sd, std::sqrt(2.5), 1e-12);
  EXPECT_NEAR(t.lower, 1.036756838522439, 1e-9);
  EXPECT_NEAR(t.upper, 4.9632431614775605, 1e-9);
  EXPECT_NEAR(t.p, 0.013235599563682695, 1e-9);
}

TEST(ClaimStatistics, OneSampleTOnFewOrEqualValues) {
  const TTest one = OneSampleT({7}, 0.05);
  EXPECT_EQ(one.n, 1);
  EXPECT_DOUBLE_EQ(one.mean, 7.0);
  EXPECT_TRUE(std::isnan(one.p));
  // Every seed the same: the sign test, 2·2⁻³ = 0.25.
  const TTest flat = OneSampleT({2, 2, 2}, 0.05);
  EXPECT_DOUBLE_EQ(flat.lower, 2.0);
  EXPECT_DOUBLE_EQ(flat.p, 0.25);
  EXPECT_DOUBLE_EQ(OneSampleT({2, 2, 2, 2, 2, 2}, 0.05).p, 0.03125);
  EXPECT_DOUBLE_EQ(OneSampleT({0, 0}, 0.05).p, 1.0);
  EXPECT_EQ(SeedsToDecide(OneSampleT({2, 2, 2, 2, 2}, 0.05), 0.05), 6);
}

TEST(ClaimStatistics, HolmStepsDownAndStopsAtTheFirstKept) {
  // Sorted: 0.005 ≤ 0.05/4, 0.01 ≤ 0.05/3, 0.03 > 0.05/2: stop (0.04 is kept too).
  EXPECT_EQ(HolmRejects({0.01, 0.04, 0.03, 0.005}, 0.05),
            (std::vector<bool>{true, false, false, true}));
  // Unknown p-values are never rejected and do not block the known ones.
  EXPECT_EQ(HolmRejects({NAN, 0.001}, 0.05), (std::vector<bool>{false, true}));
  // One hypothesis: Holm is the plain test.
  EXPECT_EQ(HolmRejects({0.049}, 0.05), (std::vector<bool>{true}));
}

TEST(ClaimStatistics, SeedsToDecideFromTheObservedSpread) {
  // mean 1, sd 2: t_{0.975,n−1}·2/√n < 1 first at n = 18 (n = 17: 1.028).
  TTest t;
  t.n = 5;
  t.mean = 1.0;
  t.sd = 2.0;
  EXPECT_EQ(SeedsToDecide(t, 0.05), 18);
  t.sd = 4.0;  // would need about 64 seeds: more than 20
  EXPECT_EQ(SeedsToDecide(t, 0.05), 0);
  t.n = 1;  // no spread yet
  t.sd = NAN;
  EXPECT_EQ(SeedsToDecide(t, 0.05), 0);
}

// α = 0.2: each of the 4 looks decides at 0.05, the level the references below are at.
ClaimSpec Threshold(const std::string& test, double threshold) {
  ClaimSpec c;
  c.id = "t";
  c.alpha = 0.2;
  c.statistic = "final_return";
  c.budget = 2000;
  c.test = test;
  c.threshold = threshold;
  c.runs = {"e/a"};
  return c;
}

std::map<int, double> Seeds(const std::vector<double>& v) {
  std::map<int, double> m;
  for (size_t i = 0; i < v.size(); ++i) m[i + 1] = v[i];
  return m;
}

// One fixture each for holds, fails and undecided.
TEST(DecideClaim, AtLeastTheLineHoldsFailsOrStaysUndecided) {
  const ClaimSpec c = Threshold("at_least", 40);
  const ClaimResult holds = DecideClaim(c, {{"e/a", Seeds({45, 46, 44, 45, 47})}});
  EXPECT_EQ(holds.verdict, Verdict::kHolds);
  EXPECT_DOUBLE_EQ(holds.estimate, 45.4);
  EXPECT_GT(holds.lower, 40.0);
  const ClaimResult fails = DecideClaim(c, {{"e/a", Seeds({30, 31, 29, 32, 30})}});
  EXPECT_EQ(fails.verdict, Verdict::kFails);
  EXPECT_LT(fails.upper, 40.0);
  const ClaimResult open = DecideClaim(c, {{"e/a", Seeds({38, 42, 40, 39, 41})}});
  EXPECT_EQ(open.verdict, Verdict::kUndecided);
  EXPECT_LT(open.lower, 40.0);
  EXPECT_GT(open.upper, 40.0);
  EXPECT_EQ(open.seeds_needed, 0);  // mean exactly on the line: no number of seeds decides it
  // Far above the line but on 3 seeds: undecided, with the reason.
  const ClaimResult few = DecideClaim(c, {{"e/a", Seeds({60, 61, 62})}});
  EXPECT_EQ(few.verdict, Verdict::kUndecided);
  EXPECT_EQ(few.reason, "fewer than 5 seeds");
  EXPECT_EQ(few.seeds_needed, 5);
}

// Each undecided claim in one part of the outlook: at the last look, decidable within it, beyond
// it, or too few seeds to tell; decided claims in none.
TEST(UndecidedOutlook, SortsTheUndecidedByWhatMoreSeedsCanDo) {
  const ClaimSpec c = Threshold("at_least", 40);
  std::vector<double> on_the_line;  // 20 seeds around 40: undecided at the last look
  for (int i = 0; i < 20; ++i) on_the_line.push_back(i % 2 ? 38 : 42);
  const std::vector<ClaimResult> results = {
      DecideClaim(c, {{"e/a", Seeds(on_the_line)}}),
      DecideClaim(c, {{"e/a", Seeds({60, 61, 62})}}),           // 3 seeds: needs 5
      DecideClaim(c, {{"e/a", Seeds({38, 42, 40, 39, 41})}}),   // mean on the line: > 20
      DecideClaim(c, {{"e/a", Seeds({})}}),                     // no seed at the budget
      DecideClaim(c, {{"e/a", Seeds({45, 46, 44, 45, 47})}})};  // holds
  ASSERT_EQ(results[4].verdict, Verdict::kHolds);
  EXPECT_EQ(UndecidedOutlook(results),
            "Of the 4 undecided, if their means and spreads stay as observed: 1 at 20 seeds, the "
            "last look; 1 would be decided within 20 seeds; 1 would need more than 20 seeds; 1 "
            "have too few seeds at their budget to tell.");
  EXPECT_EQ(UndecidedOutlook({results[4]}), "");
}

TEST(DecideClaim, AtMostOrientsTheTestDownward) {
  const ClaimSpec c = Threshold("at_most", 2.25);
  const ClaimResult r = DecideClaim(c, {{"e/a", Seeds({2.0, 1.9, 2.1, 2.0, 1.95})}});
  EXPECT_EQ(r.verdict, Verdict::kHolds);
  EXPECT_NEAR(r.estimate, 1.99, 1e-12);
  EXPECT_LT(r.upper, 2.25);
}

TEST(DecideClaim, BeatsIsPairedBySeed) {
  ClaimSpec c = Threshold("beats", 0);
  c.runs.clear();
  c.pairs = {{"e/a", "e/b"}};
  // d = (1, 2, 1, 2, 1): [0.7199, 2.0801]. Seed 6 has only A and is left out; unpaired, the
  // spread of A and B alone (sd ≈ 1.1) would leave the comparison undecided.
  std::map<int, double> a = Seeds({10, 12, 11, 13, 12}), b = Seeds({9, 10, 10, 11, 11});
  a[6] = 100;
  const ClaimResult r = DecideClaim(c, {{"e/a", a}, {"e/b", b}});
  EXPECT_EQ(r.verdict, Verdict::kHolds);
  EXPECT_EQ(r.seeds, 5);
  EXPECT_DOUBLE_EQ(r.estimate, 1.4);
  EXPECT_NEAR(r.lower, 0.719912619341743, 1e-9);
  EXPECT_NEAR(r.upper, 2.0800873806582567, 1e-9);
  // The same data read as seconds (lower is better): A is slower, so the claim fails.
  c.statistic = "seconds_per_iteration";
  EXPECT_EQ(DecideClaim(c, {{"e/a", a}, {"e/b", b}}).verdict, Verdict::kFails);
}

TEST(DecideClaim, EveryPairIsDecidedCellByCellWithHolm) {
  ClaimSpec c = Threshold("every_pair", 0);
  c.runs.clear();
  const std::vector<double> zero = {0, 0, 0, 0, 0};
  // Paired differences and their p-values (SciPy): (1, 2, 1, 2, 1) 0.00464, (1, 3, 0, 2, 1.5)
  // 0.03994, (1, 2.5, 0, 2, 1) 0.04064: each below 0.05 alone.
  const std::map<std::string, std::map<int, double>> v = {
      {"e/a1", Seeds({1, 2, 1, 2, 1})}, {"e/a2", Seeds({1, 3, 0, 2, 1.5})},
      {"e/a3", Seeds({1, 2.5, 0, 2, 1})}, {"e/b", Seeds(zero)}};
  // Two cells: Holm rejects 0.00464 ≤ 0.05/2, then 0.03994 ≤ 0.05/1: the claim holds. (At
  // the registry's α = 0.05, each look's 0.0125 would reject neither 0.03994 nor 0.04064.)
  c.pairs = {{"e/a1", "e/b"}, {"e/a2", "e/b"}};
  const ClaimResult two = DecideClaim(c, v);
  EXPECT_EQ(two.cells_hold, 2);
  EXPECT_EQ(two.verdict, Verdict::kHolds);
  EXPECT_DOUBLE_EQ(two.estimate, 1.4);  // the weaker cell's mean difference
  // Three cells: 0.00464 ≤ 0.05/3, but 0.03994 > 0.05/2 stops the rest: one cell holds, two are
  // undecided, and so is the claim (unadjusted, all three would have held).
  c.pairs.push_back({"e/a3", "e/b"});
  const ClaimResult three = DecideClaim(c, v);
  EXPECT_EQ(three.cells_hold, 1);
  EXPECT_EQ(three.cells_fail, 0);
  EXPECT_EQ(three.verdict, Verdict::kUndecided);
  EXPECT_DOUBLE_EQ(three.estimate, 1.3);
  EXPECT_GT(three.seeds_needed, 5);
  // One cell reversed beyond doubt fails the whole claim.
  c.pairs = {{"e/a1", "e/b"}, {"e/b", "e/a1"}};
  EXPECT_EQ(DecideClaim(c, v).verdict, Verdict::kFails);
  // With a cell that has no seed yet, the claim fails all the same, and shows the failing
  // cell: b − a1, (−1, −2, −1, −2, −1), its interval and its 5 seeds (the claim's fewest: 0).
  c.pairs = {{"e/a1", "e/b"}, {"e/b", "e/a1"}, {"e/none", "e/b"}};
  const ClaimResult failed = DecideClaim(c, v);
  EXPECT_EQ(failed.verdict, Verdict::kFails);
  EXPECT_EQ(failed.seeds, 0);
  EXPECT_EQ(failed.estimate_seeds, 5);
  EXPECT_DOUBLE_EQ(failed.estimate, -1.4);
  ASSERT_TRUE(failed.has_interval);
  EXPECT_LT(failed.upper, 0.0);
  const std::string text = ClaimEstimateText(failed);
  EXPECT_EQ(text.rfind("-1.40 [", 0), 0u) << text;
  EXPECT_NE(text.find("] (5 seeds)"), std::string::npos) << text;
}

TEST(DecideClaim, MonotoneComparesAdjacentRunsInItsDirection) {
  ClaimSpec c = Threshold("monotone", 0);
  c.statistic = "seconds_per_iteration";
  c.runs = {"e/d01", "e/d05", "e/d10"};
  c.direction = "decreasing";
  for (size_t i = 0; i + 1 < c.runs.size(); ++i) c.pairs.push_back({c.runs[i + 1], c.runs[i]});
  const std::map<std::string, std::map<int, double>> v = {
      {"e/d01", Seeds({30, 31, 29, 30, 32})},
      {"e/d05", Seeds({20, 21, 19, 20, 21})},
      {"e/d10", Seeds({10, 11, 10, 9, 10})}};
  const ClaimResult r = DecideClaim(c, v);
  EXPECT_EQ(r.verdict, Verdict::kHolds);
  EXPECT_EQ(r.cells_hold, 2);
  EXPECT_LT(r.estimate, 0.0);  // d10 − d05: the weaker step, in the statistic's own sign
  c.direction = "increasing";
  EXPECT_EQ(DecideClaim(c, v).verdict, Verdict::kFails);
}

// The looks' correction: claims with no true effect (paired differences N(0, 1)), looked at
// with 5, 10, 15 and 20 seeds and declared at the first look that decides them. Each look at
// α / 4 keeps the chance of any declaration at most α (the union bound; about 0.03 here); at
// α per look it is well above α. 20000 simulated claims: the rate's standard error is 0.0015.
TEST(DecideClaim, SequentialLooksDeclareANullClaimAtMostAtTheNominalRate) {
  std::mt19937_64 rng(20261224);
  std::normal_distribution<double> normal(0.0, 1.0);
  const int claims = 20000;
  auto declared_rate = [&](double look_alpha) {
    int declared = 0;
    for (int k = 0; k < claims; ++k) {
      std::vector<double> d;
      for (int look = 1; look <= kLooks; ++look) {
        while (static_cast<int>(d.size()) < look * kMinSeedsForVerdict) d.push_back(normal(rng));
        const TTest t = OneSampleT(d, look_alpha);
        if (DecideOriented(t, t.p <= look_alpha) != Verdict::kUndecided) {
          ++declared;
          break;
        }
      }
    }
    return static_cast<double>(declared) / claims;
  };
  const double corrected = declared_rate(LookAlpha(0.05)), uncorrected = declared_rate(0.05);
  std::printf("null claims declared: %.4f at alpha/4 per look, %.4f at alpha per look\n",
              corrected, uncorrected);
  EXPECT_LE(corrected, 0.05);
  EXPECT_GT(corrected, 0.02);     // not so conservative that it never decides
  EXPECT_GT(uncorrected, 0.08);   // uncorrected, four looks inflate the rate
}

// A claim is looked at with 5, 10, 15 or 20 seeds: the 6th and 7th wait for their batch.
TEST(DecideClaim, LooksOnlyAtCompleteBatches) {
  const ClaimSpec c = Threshold("at_least", 40);
  const ClaimResult r = DecideClaim(c, {{"e/a", Seeds({45, 46, 44, 45, 47, 0, 0})}});
  EXPECT_EQ(r.seeds, 5);
  EXPECT_EQ(r.verdict, Verdict::kHolds);
  EXPECT_DOUBLE_EQ(r.estimate, 45.4);
}

TEST(NextBatchSeeds, AddsABatchWhileUndecidedAndKeepsADecidedRun) {
  auto result = [](Verdict v, int seeds, std::map<std::string, int> run_seeds) {
    ClaimResult r;
    r.verdict = v;
    r.seeds = seeds;
    r.run_seeds = std::move(run_seeds);
    return r;
  };
  const std::map<std::string, int> want = NextBatchSeeds(
      {result(Verdict::kUndecided, 7, {{"e/a", 7}}),              // a batch from 5 in progress
       result(Verdict::kHolds, 10, {{"e/c", 10}}),                // decided: stays at 10
       result(Verdict::kUndecided, 20, {{"e/d", 20}}),            // at 20: no more
       result(Verdict::kUndecided, 0, {{"e/e", 0}}),              // none yet: 5
       result(Verdict::kFails, 5, {{"e/a", 5}}),                  // another claim on e/a
       // Paired at 3 seeds: the run ahead waits at its 5 for its partner's batch, not 10.
       result(Verdict::kUndecided, 3, {{"e/f", 5}, {"e/g", 3}}),
       // Paired at 5 and undecided: both to 10.
       result(Verdict::kUndecided, 5, {{"e/h", 10}, {"e/i", 5}})});
  EXPECT_EQ(want, (std::map<std::string, int>{{"e/a", 10},
                                              {"e/c", 10},
                                              {"e/d", 20},
                                              {"e/e", 5},
                                              {"e/f", 5},
                                              {"e/g", 5},
                                              {"e/h", 10},
                                              {"e/i", 10}}));
}

void WriteSeed(const fs::path& dir, const std::vector<double>& returns,
               const std::vector<double>& model_seconds) {
  fs::create_directories(dir);
  std::ofstream r(dir / "results.csv"), t(dir / "timings.csv");
  r << "iteration,samples,return\n";
  t << "iteration,samples,model_seconds\n";
  for (size_t k = 0; k < returns.size(); ++k) {
    r << k + 1 << ',' << 200 * (k + 1) << ',' << returns[k] << '\n';
    t << k + 1 << ',' << 200 * (k + 1) << ',' << model_seconds[k] << '\n';
  }
  std::ofstream(dir / "manifest.json") << R"({"code_version": "0.1.0+test"})";
}

TEST(RunStatistic, ReadsEachStatisticAtTheBudget) {
  const fs::path root = fs::temp_directory_path() / "cmerl_claims_test";
  fs::remove_all(root);
  // seconds = 1e-6 n²: the exponent is 2 exactly.
  std::vector<double> seconds;
  for (int k = 1; k <= 6; ++k) seconds.push_back(1e-6 * (200.0 * k) * (200.0 * k));
  WriteSeed(root / "quick" / "figX" / "ks" / "seed_1", {10, 20, 41, 39, 45, 50}, seconds);
  WriteSeed(root / "quick" / "figX" / "ks" / "seed_2", {10, 20}, seconds);  // short of 1000
  fs::create_directories(root / "quick" / "figX" / "ks" / "seed_3");  // unfinished: no manifest
  std::ofstream(root / "quick" / "figX" / "experiment.json") << R"({"runs": []})";
  // Another profile with the same seed: the first profile directory in order wins.
  WriteSeed(root / "zeta" / "figX" / "ks" / "seed_1", {0, 0, 0, 0, 0, 0}, seconds);
  std::ofstream(root / "zeta" / "figX" / "experiment.json") << R"({"runs": []})";
  const std::vector<std::string> profiles = ProfileDirs(root.string());
  ASSERT_EQ(profiles.size(), 2u);

  auto value = [&](const std::string& statistic, int budget) {
    ClaimSpec c = Threshold("at_least", 0);
    c.statistic = statistic;
    c.budget = budget;
    c.line = 40;
    c.stage = "model_seconds";
    std::map<int, double> v;
    std::vector<std::string> versions;
    std::string error;
    EXPECT_TRUE(RunStatistic(profiles, c, "figX/ks", &v, &versions, &error)) << error;
    EXPECT_EQ(v.size(), 1u);  // seed 2 stops at iteration 2, seed 3 never finished
    EXPECT_EQ(versions, std::vector<std::string>{"0.1.0+test"});
    return v.empty() ? NAN : v.begin()->second;
  };
  EXPECT_DOUBLE_EQ(value("final_return", 1000), 45.0);
  EXPECT_DOUBLE_EQ(value("mean_return", 1000), (10 + 20 + 41 + 39 + 45) / 5.0);
  EXPECT_DOUBLE_EQ(value("samples_to_line", 1000), 600.0);
  EXPECT_DOUBLE_EQ(value("seconds_per_iteration", 1000), 1e-6 * 1000 * 1000);
  EXPECT_NEAR(value("exponent", 1200), 2.0, 1e-12);
  // Never at 60 by 1000 samples: censored one iteration past the budget.
  ClaimSpec c = Threshold("at_least", 0);
  c.statistic = "samples_to_line";
  c.line = 60;
  c.budget = 1000;
  std::map<int, double> v;
  std::vector<std::string> versions;
  std::string error;
  ASSERT_TRUE(RunStatistic(profiles, c, "figX/ks", &v, &versions, &error));
  EXPECT_DOUBLE_EQ(v.at(1), 1200.0);
}

// Seeds whose manifests' parameters differ (a default changed between them) are not pooled:
// one line naming both, and no statistic.
TEST(RunStatistic, RefusesSeedsRunWithDifferentParameters) {
  const fs::path root = fs::temp_directory_path() / "cmerl_claims_parameters_test";
  fs::remove_all(root);
  const std::vector<double> returns = {10, 20, 41, 39, 45}, seconds = {1, 1, 1, 1, 1};
  for (int s = 1; s <= 3; ++s) {
    const fs::path dir = root / "paper" / "figX" / "ccme" / ("seed_" + std::to_string(s));
    WriteSeed(dir, returns, seconds);
    const std::string finish = s == 3 ? R"(, "exact_finish": 1.0)" : "";
    std::ofstream(dir / "manifest.json")
        << R"({"code_version": "0.1.0+test", "parameters": {"backend": {"options": )"
        << R"({"tolerance": 1e-08)" << finish << "}}}}";
  }
  std::ofstream(root / "paper" / "figX" / "experiment.json") << R"({"runs": []})";
  ClaimSpec c = Threshold("at_least", 0);
  c.statistic = "final_return";
  c.budget = 1000;
  c.line = 40;
  std::map<int, double> v;
  std::vector<std::string> versions;
  std::string error;
  EXPECT_FALSE(RunStatistic(ProfileDirs(root.string()), c, "figX/ccme", &v, &versions, &error));
  EXPECT_NE(error.find("seed_1 and "), std::string::npos) << error;
  EXPECT_NE(error.find("seed_3 ran with different parameters"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos);
  // With the stale seeds gone, the rest is read.
  fs::remove_all(root / "paper" / "figX" / "ccme" / "seed_1");
  fs::remove_all(root / "paper" / "figX" / "ccme" / "seed_2");
  v.clear();
  versions.clear();
  EXPECT_TRUE(RunStatistic(ProfileDirs(root.string()), c, "figX/ccme", &v, &versions, &error))
      << error;
  EXPECT_EQ(v.size(), 1u);
}

TEST(ClaimRegistry, RejectsABadEntryWithOneLine) {
  const fs::path path = fs::temp_directory_path() / "cmerl_claims_registry.yaml";
  auto load = [&](const std::string& text) {
    std::ofstream(path) << text;
    std::vector<ClaimSpec> claims;
    std::string error;
    const bool ok = LoadClaimRegistry(path.string(), &claims, nullptr, &error);
    EXPECT_EQ(error.find('\n'), std::string::npos);
    return ok ? std::string("ok") : error;
  };
  const std::string good =
      "claims:\n  - {id: a, section: '3.1', figure: '3.1', words: w, statistic: final_return,\n"
      "     budget: 2000, test: at_least, run: fig3_1/ks, threshold: 40}\n";
  EXPECT_EQ(load(good), "ok");
  EXPECT_NE(load("claims: [").find("cannot read"), std::string::npos);
  std::string bad = good;
  bad.replace(bad.find("final_return"), 12, "best_return");
  EXPECT_NE(load(bad).find("claim a: unknown statistic 'best_return'"), std::string::npos);
  bad = good;
  bad.replace(bad.find("2000"), 4, "2100");
  EXPECT_NE(load(bad).find("multiple of 200"), std::string::npos);
  bad = good;
  bad.replace(bad.find("fig3_1/ks"), 9, "fig3_1");
  EXPECT_NE(load(bad).find("'experiment/run'"), std::string::npos);
  bad = good;
  bad.replace(bad.find("threshold"), 9, "thresold");
  EXPECT_NE(load(bad).find("unknown key 'thresold'"), std::string::npos);
  EXPECT_NE(load(good + good.substr(8)).find("duplicate claim id 'a'"), std::string::npos);
}

}  // namespace
}  // namespace cmerl
