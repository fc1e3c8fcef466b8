#pragma once
// Every result in two files that pandas and rliable users load in one line, written beside the
// report's index (REPORTS/):
//   all_runs.csv  long format: a row per (run, seed, iteration) of every run with a finished
//                 seed, each run once (a run shared by several experiments is listed under the
//                 experiment that computed it). Columns: experiment, run, then results.csv's
//                 (without its experiment label), then timings.csv's seconds.
//                   pandas.read_csv("out/reports/all_runs.csv")
//   scores.json   rliable's score_dict for chapter 7's comparison (experiments marked
//                 comparison: true): per algorithm (the run's name) a seeds × tasks matrix of
//                 each seed's final return, null where a seed has not finished, with the tasks'
//                 thesis lines to normalise by.
//                   {a: np.array(s, dtype=float) for a, s in json.load(f)["scores"].items()}
#include <string>
#include <vector>

namespace cmerl {

bool WriteExports(const std::vector<std::string>& experiment_dirs, const std::string& reports_dir,
                  std::string* error);

}  // namespace cmerl
