#pragma once
// The backend-timing table of an experiment whose runs differ by their linear-algebra backend
// (`speed_backends`): per run, seconds per stage summed over the iterations (mean over seeds),
// the returns, and the end-to-end speed-up over the `eigen` run. Read from the runs' saved
// timings.csv, results.csv and manifest.json only.
#include <nlohmann/json.hpp>
#include <string>

namespace cmerl {

// HTML for experiment_dir (RESULTS/<experiment>), or "" when fewer than two of its runs name
// distinct backends in their manifests (every other experiment).
std::string BackendTimingTable(const std::string& experiment_dir, const nlohmann::json& experiment);

}  // namespace cmerl
