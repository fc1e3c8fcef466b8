#pragma once
// An experiment's seconds per stage, summed over the iterations (mean over seeds), with the
// returns, read from the runs' saved timings.csv, results.csv and manifest.json only. Where the
// runs differ by their linear-algebra backend alone (one algorithm, a backend each: the
// `speed_backends` study) it adds the speed-up over the `eigen` run; elsewhere a ratio of two
// runs' seconds would compare different algorithms, so there is none.
#include <nlohmann/json.hpp>
#include <string>

namespace cmerl {

// HTML for experiment_dir (RESULTS/<experiment>), or "" when none of its runs has a seed.
std::string StageSecondsTable(const std::string& experiment_dir, const nlohmann::json& experiment);

}  // namespace cmerl
