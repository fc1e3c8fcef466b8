#include "reports/summary_page.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "data/atomic_file.h"
#include "reports/csv_table.h"
#include "reports/number_format.h"
#include "reports/report.h"
#include "reports/statistics.h"

namespace cmerl {

namespace fs = std::filesystem;

double SamplesToReach(const std::vector<double>& samples, const std::vector<double>& mean,
                      double line) {
  for (size_t i = 0; i < samples.size() && i < mean.size(); ++i)
    if (mean[i] >= line) return samples[i];
  return -1.0;
}

bool WriteSummaryPage(const std::vector<std::string>& experiment_dirs,
                      const std::string& reports_dir, std::string* error) {
  std::ostringstream o;
  o << "<!doctype html><html><head><meta charset='utf-8'><title>cmerl summary</title><style>"
       "body{font-family:sans-serif;max-width:1200px;margin:auto}table{border-collapse:collapse}"
       "td,th{border:1px solid #ccc;padding:4px 8px}</style></head><body><h1>cmerl: summary of "
       "the thesis's comparison (chapter 7)</h1><p>Per task and method: the final return "
       "(seed mean; its 95% t-interval from 5 seeds, else the seeds' range), the samples at "
       "which the seed mean first reaches the thesis's line, and the mean seconds per "
       "iteration. The last column divides DQN's samples to the line by the method's (above 1: "
       "the model-based method is more sample-efficient); when DQN never reaches the line "
       "within its samples, the ratio is at least its samples over the method's. <a "
       "href='index.html'>The full report</a>.</p>\n";
  int tables = 0;
  for (const auto& dir : experiment_dirs) {
    nlohmann::json exp;
    std::string unreadable;
    if (!ReadJson(fs::path(dir) / "experiment.json", &exp, &unreadable)) continue;
    const std::string id = exp.value("id", std::string());
    const double line = exp.value("reference_return", NAN);
    struct Method {
      std::string label;
      bool dqn = false;
      double reach = -1, final_samples = 0, seconds = 0;
      std::string final_text;
    };
    std::vector<Method> methods;
    for (const auto& run : exp.at("runs")) {
      CsvTable t;
      std::string ignored;
      const std::string csv = AggregatePath(reports_dir, id, run.at("name"));
      if (!fs::exists(csv) || !CsvTable::Read(csv, &t, &ignored) || t.rows() == 0) continue;
      Method m;
      m.label = run.value("label", std::string());
      m.dqn = run.at("name").get<std::string>() == "dqn";
      std::vector<double> samples, mean;
      for (int r = 0; r < t.rows(); ++r) {
        samples.push_back(t.Number("samples", r));
        mean.push_back(t.Number("mean", r));
        m.seconds += t.Number("iteration_seconds", r) / t.rows();
      }
      m.reach = SamplesToReach(samples, mean, line);
      m.final_samples = samples.back();
      // Each seed's final return (the aggregate's seeds file), for the interval or the range.
      CsvTable per_seed;
      std::vector<double> finals;
      if (CsvTable::Read(SeedReturnsPath(csv), &per_seed, &ignored) && per_seed.rows() > 0)
        for (int s = 1; per_seed.Has("seed_" + std::to_string(s)); ++s)
          finals.push_back(per_seed.Number("seed_" + std::to_string(s), per_seed.rows() - 1));
      m.final_text = finals.empty() ? Fixed(mean.back()) : MeanAndSpreadText(finals);
      if (finals.size() > 1 && finals.size() < 5)
        m.final_text += " (" + std::to_string(finals.size()) + " seeds)";
      if (finals.size() == 1) m.final_text += " (1 seed)";
      methods.push_back(m);
    }
    if (methods.empty()) continue;
    ++tables;
    const Method* dqn = nullptr;
    for (const auto& m : methods)
      if (m.dqn) dqn = &m;
    o << "<h2>" << exp.value("title", id) << " (thesis fig. " << exp.value("thesis_figure", "")
      << "; line " << Fixed(line, 0) << ")</h2><table><tr><th>method</th><th>final return at "
         "samples</th><th>samples to the line</th><th>seconds per iteration</th><th>DQN's "
         "samples to the line ÷ the method's</th></tr>\n";
    for (const auto& m : methods) {
      std::string ratio = "";
      if (!m.dqn && dqn && m.reach > 0)
        ratio = dqn->reach > 0 ? Fixed(dqn->reach / m.reach) + "×"
                               : "≥ " + Fixed(dqn->final_samples / m.reach) + "× (DQN: not reached)";
      o << "<tr><td>" << m.label << "</td><td>" << m.final_text << " at "
        << Fixed(m.final_samples, 0) << "</td><td>"
        << (m.reach > 0 ? Fixed(m.reach, 0) : std::string("not reached")) << "</td><td>"
        << Significant(m.seconds, 3) << "</td><td>" << ratio << "</td></tr>\n";
    }
    o << "</table>\n";
  }
  if (tables == 0) o << "<p>No comparison has results yet.</p>";
  o << "</body></html>\n";
  return WriteFileAtomically((fs::path(reports_dir) / "summary.html").string(), o.str(), error);
}

}  // namespace cmerl
