#include "pipelines/reproduce/batch_price.h"

#include <cstdio>
#include <set>

namespace cmerl {

std::string BatchPriceMarkdown(const std::vector<ClaimResult>& claims,
                               const std::map<std::string, RunPrice>& prices) {
  struct Group {
    int claims = 0, runs = 0, seeds = 0;
    double core_hours = 0.0;
    std::set<std::string> experiments, unpriced, counted;
  };
  std::map<std::string, Group> by_mdp;
  for (const auto& c : claims) {
    if (c.verdict != Verdict::kUndecided) continue;
    std::string mdp;
    for (const auto& run : c.spec->AllRuns()) {
      const auto it = prices.find(run);
      if (it == prices.end()) continue;
      mdp = it->second.mdp;
      Group& g = by_mdp[mdp];
      if (!g.counted.insert(run).second || it->second.pending_seeds == 0) continue;
      ++g.runs;
      g.seeds += it->second.pending_seeds;
      g.core_hours += it->second.core_hours;
      g.experiments.insert(run.substr(0, run.find('/')));
      if (!it->second.priced) g.unpriced.insert(it->second.algorithm);
    }
    if (!mdp.empty()) ++by_mdp[mdp].claims;
  }
  std::string md =
      "\n## The next batch: its price, and the command that runs it\n\n"
      "The paper profile's next batch for the undecided claims: their runs, the seeds the store "
      "lacks, and the core-hours the cost model predicts for them from the store's timings (one "
      "thread per run; `cmerl reproduce --profile paper --plan` prices the same way). Where the "
      "store has no timings for an algorithm on an MDP, its seeds are counted but not priced: a "
      "short run of it (`python3 scripts/cost_sample.py`) lets the plan price them. On a "
      "cluster, the command runs the batch as one Slurm job array; run again once it finishes, "
      "it plans the next.\n\n"
      "| MDP | undecided claims | runs | seeds | core-hours | no timings for |\n"
      "|---|---|---|---|---|---|\n";
  std::string commands;
  for (const auto& [mdp, g] : by_mdp) {
    if (g.runs == 0) continue;
    char hours[32];
    std::snprintf(hours, sizeof hours, "%.1f", g.core_hours);
    std::string unpriced, only;
    for (const auto& a : g.unpriced) unpriced += (unpriced.empty() ? "" : ", ") + a;
    for (const auto& e : g.experiments) only += (only.empty() ? "" : ",") + e;
    md += "| " + mdp + " | " + std::to_string(g.claims) + " | " + std::to_string(g.runs) +
          " | " + std::to_string(g.seeds) + " | " + hours + (g.unpriced.empty() ? "" : " +") +
          " | " + (unpriced.empty() ? "–" : unpriced) + " |\n";
    commands += "# " + mdp + "\ncmerl reproduce --profile paper --only " + only +
                " --executor slurm --partition <partition>\n";
  }
  return md + "\n```\n" + commands + "```\n";
}

}  // namespace cmerl
