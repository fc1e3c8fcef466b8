#pragma once
// The columns of a run's results.csv and timings.csv, in order: pipelines/run/run_output.cc writes
// them through CsvRow (which refuses a row that misses or adds a column), and the report reads
// them by these names. One list, so writer and readers cannot drift apart.
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace cmerl {

// results.csv: deterministic (a pure function of config, seed and build).
inline const std::vector<std::string>& ResultsColumns() {
  static const std::vector<std::string> c = {"experiment",
                                             "algorithm",
                                             "mdp",
                                             "seed",
                                             "iteration",
                                             "samples",
                                             "return",
                                             "return_std",
                                             "support_size",
                                             "basis_size",
                                             "bandwidth",
                                             "ridge",
                                             "cross_validated",
                                             "cv_loss",
                                             "fit_iterations",
                                             "fit_residual",
                                             "improvements",
                                             "policy_stable",
                                             "sweeps",
                                             "residual",
                                             "value_mean",
                                             "nonzeros",
                                             "raw_mass_median",
                                             "raw_mass_p10",
                                             "raw_l1_median",
                                             "raw_l1_p10",
                                             "mass_median",
                                             "mass_p10",
                                             "l1_median",
                                             "l1_p10"};
  return c;
}

// The seconds of each stage (timings.csv after its key columns), as the report shows them.
inline const std::vector<std::string>& StageColumns() {
  static const std::vector<std::string> c = {
      "model_seconds",    "planning_seconds", "iteration_seconds", "collect_seconds",
      "evaluate_seconds", "cv_seconds",       "weights_seconds",   "solve_seconds",
      "plan_evaluation_seconds", "plan_improvement_seconds"};
  return c;
}

// timings.csv: machine-dependent seconds.
inline const std::vector<std::string>& TimingsColumns() {
  static const std::vector<std::string> c = [] {
    std::vector<std::string> k = {"experiment", "algorithm", "mdp", "seed", "iteration", "samples"};
    for (const auto& s : StageColumns()) k.push_back(s);
    return k;
  }();
  return c;
}

// One CSV row filled by column name and written in the schema's order.
class CsvRow {
 public:
  CsvRow& Set(const std::string& column, std::string value) {
    values_[column] = std::move(value);
    return *this;
  }
  // The row's text in `columns`' order; a missing or extra column is a broken invariant.
  std::string Join(const std::vector<std::string>& columns) const {
    if (values_.size() != columns.size()) std::abort();
    std::string out;
    for (const auto& c : columns) {
      const auto it = values_.find(c);
      if (it == values_.end()) std::abort();
      out += (out.empty() ? "" : ",") + it->second;
    }
    return out;
  }
  static std::string Header(const std::vector<std::string>& columns) {
    std::string out;
    for (const auto& c : columns) out += (out.empty() ? "" : ",") + c;
    return out;
  }

 private:
  std::map<std::string, std::string> values_;
};

}  // namespace cmerl
