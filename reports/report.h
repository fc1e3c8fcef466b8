#pragma once
// The report: figures (gnuplot → PNG and SVG), a table of final returns against the thesis's
// lines, and index.html, built only from saved results files.
//
// Input layout (written by `cmerl reproduce`):
//   RESULTS/<experiment>/experiment.json          id, title, thesis figure, caption, lines, runs
//                                                 (each with its name, label and seed count;
//                                                 without a count, seeds 1–20 are looked for)
//   RESULTS/<experiment>/<run>/seed_<s>/results.csv and timings.csv
// Output: REPORTS/<experiment>.png|svg (thesis layout: (a) return with 95% t-interval over
// seeds and the reference lines, (b) iteration, (c) model, (d) planning seconds against
// iteration), REPORTS/data/ (the aggregated series and gnuplot scripts), REPORTS/index.html.
#include <string>
#include <vector>

namespace cmerl {

// One curve of a figure: a run's per-iteration aggregate over seeds.
struct SeriesPoint {
  int iteration = 0;
  double samples = 0.0;
  double mean = 0.0, lower = 0.0, upper = 0.0;  // return
  int seeds = 0;
  double iteration_seconds = 0.0, model_seconds = 0.0, planning_seconds = 0.0;  // seed means
};

// Aggregates run_dir/seed_1 … seed_<seeds> (the profile's seeds; other seed directories, left
// by another profile, are ignored), each complete when its manifest.json exists. Fails when
// none is complete.
bool AggregateRun(const std::string& run_dir, int seeds, std::vector<SeriesPoint>* series,
                  std::string* error);

bool BuildReport(const std::string& results_dir, const std::string& reports_dir,
                 std::string* error);

}  // namespace cmerl
