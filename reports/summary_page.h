#pragma once
// The report's summary page (REPORTS/summary.html): for each chapter-7 comparison (experiments
// marked `comparison: true`), per method, the final return with its interval, the samples its
// seed mean first needs to reach the thesis's line (or "not reached"), and its seconds per
// iteration; per MDP, the samples DQN needs over the best model-based method's, the sample-
// efficiency ratio of the thesis's claim that every model-based method "retains sample
// efficiency" over DQN.
#include <string>
#include <vector>

namespace cmerl {

// The first samples at which `mean` reaches `line`; −1 when it never does.
double SamplesToReach(const std::vector<double>& samples, const std::vector<double>& mean,
                      double line);

// Writes REPORTS/summary.html from the experiments' aggregates (REPORTS/data/<id>_<run>.csv).
bool WriteSummaryPage(const std::vector<std::string>& experiment_dirs,
                      const std::string& reports_dir, std::string* error);

}  // namespace cmerl
