#pragma once
// What the paper profile's next batch costs, per MDP, for the claims page (docs/claims.md):
// the runs of the undecided claims, the seeds the store lacks, their core-hours from the cost
// model fitted on the store's timings, and the Slurm command that runs them.
#include <map>
#include <string>
#include <vector>

#include "reports/claims.h"

namespace cmerl {

struct RunPrice {
  std::string algorithm, mdp;
  int pending_seeds = 0;
  double core_hours = 0.0;  // of the pending seeds the cost model can price
  bool priced = true;       // false: no timings of its (algorithm, MDP) in the store
};

// A markdown section: per MDP, the undecided claims, the runs and seeds their next batch needs,
// its core-hours (and the algorithms the store has no timings for), and the command.
std::string BatchPriceMarkdown(const std::vector<ClaimResult>& claims,
                               const std::map<std::string, RunPrice>& prices);

}  // namespace cmerl
