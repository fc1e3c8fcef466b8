// cmerl report and claims: figures, tables and the thesis's claims from saved results.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "data/atomic_file.h"
#include "pipelines/cli/command.h"
#include "pipelines/reproduce/reproduce.h"
#include "pipelines/run/data_root.h"
#include "pipelines/run/run_directory.h"
#include "reports/claims.h"
#include "reports/report.h"

namespace cmerl::cli {

namespace {

// `cmerl claims`: every claim of the registry decided from the profile directories under
// `results` (a store root such as data/results, or one profile's directory).
int Claims(const std::string& results, const std::string& registry, const std::string& format) {
  std::vector<ClaimSpec> specs;
  std::vector<UntestedClaim> untested;
  std::string error;
  if (!LoadClaimRegistry(ResolveDataPath(registry), &specs, &untested, &error)) return Fail(error);
  const std::string dir = ResolveDataPath(results);
  if (!std::filesystem::is_directory(dir)) return Fail("--results: no directory " + results);
  const std::vector<std::string> profiles = ProfileDirs(dir);
  if (profiles.empty())
    return Fail("--results: no experiment results under " + results +
                " (neither <dir>/<experiment>/experiment.json nor <dir>/<profile>/…)");
  std::vector<ClaimResult> claims;  // README's headline table reads the seeds, not the verdicts
  if (format != "headline" && !EvaluateClaims(profiles, specs, &claims, &error)) return Fail(error);
  if (format == "csv") {
    std::fputs(ClaimsCsv(claims).c_str(), stdout);
    return 0;
  }
  if (format == "text") {
    std::fputs(ClaimsText(claims).c_str(), stdout);
    return 0;
  }
  Headline headline;
  std::string table;
  if (!LoadHeadline(ResolveDataPath(registry), &headline, &error) ||
      !HeadlineMarkdown(headline, profiles, &table, &error))
    return Fail(error);
  if (format == "headline") {
    // A section of the README's claims section: one heading level down.
    if (table.rfind("## ", 0) == 0) table.insert(0, "#");
    std::fputs(table.c_str(), stdout);
  }
  else {
    // The next batch's price, from the store (the registry's own, when it is a store).
    std::map<std::string, RunPrice> prices;
    if (!PricePaperBatch(registry, results, &prices, &error)) return Fail(error);
    std::fputs((ClaimsMarkdown(claims, untested, table, profiles) +
                BatchPriceMarkdown(claims, prices)).c_str(),
               stdout);
  }
  return 0;
}

int Report(const std::string& results, const std::string& out, const std::string& profile,
           const std::string& registry, const std::string& store) {
  std::string error;
  const std::string dir = ResolveDataPath(results);
  if (!std::filesystem::is_directory(dir)) return Fail("--results: no directory " + results);
  if (!EnsureWritableDirectory(out, &error)) return Fail("--out: " + error);
  ReportInputs inputs;
  inputs.claims_registry = ResolveDataPath(registry);
  inputs.claims_evidence = ProfileDirs(dir);
  if (!store.empty()) inputs.store = ResolveDataPath(store);
  // A store of profiles: the figures of one of them.
  std::string figures_dir = dir;
  if (inputs.claims_evidence.size() != 1 || inputs.claims_evidence.front() != dir)
    figures_dir = (std::filesystem::path(dir) / profile).string();
  if (!BuildReport(figures_dir, out, inputs, &error)) return Fail(error);
  std::printf("report: %s/index.html, claims: %s/claims.html\n", out.c_str(), out.c_str());
  return 0;
}

}  // namespace

void AddReportCommands(CLI::App& app, Commands* commands) {
  struct ReportOptions {
    std::string results = "results/quick", out = "out/reports", profile = "quick", store;
    std::string claims = "data/reference/claims.yaml";
  };
  auto o = std::make_shared<ReportOptions>();
  auto* report = app.add_subcommand(
      "report",
      "figures, tables and the thesis's claims from saved results: a profile's directory "
      "(results/quick) or a store of profiles (data/results, the committed evidence)");
  report->add_option("--results", o->results,
                     "a profile's results (results/quick), or a store holding profiles "
                     "(data/results): figures from its --profile, claims from all of them")
      ->capture_default_str();
  report->add_option("--out", o->out, "report directory")->capture_default_str();
  report->add_option("--profile", o->profile,
                     "the profile whose figures a store's report draws")
      ->capture_default_str();
  report->add_option("--claims", o->claims, "the claims registry")->capture_default_str();
  report->add_option("--store", o->store,
                     "compare every seed with this store's (same config, seed and build: same "
                     "bytes) and flag those that differ");

  commands->push_back(
      {report, [o] { return Report(o->results, o->out, o->profile, o->claims, o->store); }});

  struct ClaimsOptions {
    std::string results = "data/results", format = "text";
    std::string claims = "data/reference/claims.yaml";
  };
  auto c = std::make_shared<ClaimsOptions>();
  auto* claims = app.add_subcommand(
      "claims",
      "the thesis's claims, each decided from saved results: seeds, estimate, 95% interval, "
      "verdict (holds, fails, undecided) and the seeds that would decide it");
  claims->add_option("--results", c->results,
                     "a store of profiles (data/results, the committed evidence) or one "
                     "profile's results (results/quick)")
      ->capture_default_str();
  claims->add_option("--claims", c->claims, "the claims registry")->capture_default_str();
  claims->add_option("--format", c->format,
                     "text (a table), csv, markdown (docs/claims.md) or headline (README.md's "
                     "table)")
      ->capture_default_str()
      ->check(CLI::IsMember({"text", "csv", "markdown", "headline"}));
  commands->push_back({claims, [c] { return Claims(c->results, c->claims, c->format); }});
}

}  // namespace cmerl::cli
