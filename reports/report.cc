#include "reports/report.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "reports/backend_timings.h"
#include "reports/csv_table.h"
#include "reports/statistics.h"

namespace cmerl {

namespace fs = std::filesystem;

bool AggregateRun(const std::string& run_dir, int seeds_wanted, std::vector<SeriesPoint>* series,
                  std::string* error) {
  std::map<int, std::vector<double>> returns;
  std::map<int, std::vector<double>> samples, it_s, model_s, plan_s;
  std::vector<fs::path> seeds;
  for (int s = 1; s <= seeds_wanted; ++s) {
    const fs::path dir = fs::path(run_dir) / ("seed_" + std::to_string(s));
    if (fs::exists(dir / "manifest.json")) seeds.push_back(dir);
  }
  if (seeds.empty()) {
    *error = "no completed runs under " + run_dir;
    return false;
  }
  for (const auto& dir : seeds) {
    CsvTable results, timings;
    if (!CsvTable::Read((dir / "results.csv").string(), &results, error) ||
        !CsvTable::Read((dir / "timings.csv").string(), &timings, error))
      return false;
    for (int r = 0; r < results.rows(); ++r) {
      const int k = static_cast<int>(results.Number("iteration", r));
      returns[k].push_back(results.Number("return", r));
      samples[k].push_back(results.Number("samples", r));
    }
    for (int r = 0; r < timings.rows(); ++r) {
      const int k = static_cast<int>(timings.Number("iteration", r));
      it_s[k].push_back(timings.Number("iteration_seconds", r));
      model_s[k].push_back(timings.Number("model_seconds", r));
      plan_s[k].push_back(timings.Number("planning_seconds", r));
    }
  }
  auto mean = [](const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / v.size();
  };
  series->clear();
  for (const auto& [k, values] : returns) {
    const MeanInterval m = MeanWithTInterval(values);
    series->push_back({k, mean(samples[k]), m.mean, m.lower, m.upper, m.n, mean(it_s[k]),
                       mean(model_s[k]), mean(plan_s[k])});
  }
  return true;
}

namespace {

std::string GnuplotQuote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

struct Curve {
  std::string label, data_file;
  std::vector<SeriesPoint> series;
};

bool WriteFigure(const nlohmann::json& exp, const std::vector<Curve>& curves,
                 const fs::path& reports, std::string* error) {
  const std::string id = exp.at("id");
  const fs::path script = reports / "data" / (id + ".gp");
  std::ofstream gp(script);
  const double line = exp.value("reference_return", NAN);
  const double optimum = exp.value("optimal_return", NAN);
  auto plots = [&](const std::string& column, bool band) {
    std::ostringstream o;
    o << "plot ";
    for (size_t i = 0; i < curves.size(); ++i) {
      const std::string f = GnuplotQuote(curves[i].data_file);
      if (band)
        o << f << " using 1:4:5 with filledcurves lc " << i + 1
          << " fs transparent solid 0.12 noborder notitle, ";
      o << f << " using 1:" << column << " with linespoints lc " << i + 1 << " pt " << i + 5
        << " title " << GnuplotQuote(curves[i].label) << (i + 1 < curves.size() ? ", " : "");
    }
    if (band && std::isfinite(line))
      o << ", " << line << " with lines dt 2 lc rgb 'black' title 'thesis near-optimal line ("
        << line << ")'";
    if (band && std::isfinite(optimum))
      o << ", " << optimum << " with lines dt 3 lc rgb 'gray40' title 'grid-DP optimum ("
        << std::round(optimum * 10) / 10 << ")'";
    return o.str();
  };
  const std::string title = exp.value("title", id);
  for (const std::string term : {"pngcairo size 1400,1000 font 'Sans,11'", "svg size 1400,1000"}) {
    const std::string ext = term.rfind("png", 0) == 0 ? ".png" : ".svg";
    gp << "set terminal " << term << "\nset output " << GnuplotQuote((reports / (id + ext)).string())
       << "\nset multiplot layout 2,2 title "
       << GnuplotQuote("Thesis fig. " + exp.value("thesis_figure", std::string("?")) + ": " + title)
       << "\nset grid\nset key left top font ',9'\nset xlabel 'Iteration'\n";
    // With few seeds the t-interval is wide (t_{0.975,1} = 12.7): clip the axis to the
    // returns that exist, 0 to the higher reference line plus room for the key.
    const double top = 1.4 * std::max(std::isfinite(line) ? line : 0.0,
                                      std::isfinite(optimum) ? optimum : 0.0);
    gp << "set title '(a) Empirical discounted return (mean, 95% t-interval over seeds)'\n"
       << "set ylabel 'Return'\nset key left top font ',9'\n";
    if (top > 0) gp << "set yrange [0:" << top << "]\n";
    gp << plots("3", true) << "\n";
    gp << "set autoscale y\nset title '(b) Iteration time'\nset ylabel 'Seconds'\n"
       << plots("6", false) << "\n";
    gp << "set title '(c) Model construction time'\n" << plots("7", false) << "\n";
    gp << "set title '(d) Planning time'\n" << plots("8", false) << "\n";
    gp << "unset multiplot\n";
  }
  gp.close();
  const std::string cmd = "gnuplot " + GnuplotQuote(script.string()) + " 2>&1";
  std::FILE* p = popen(cmd.c_str(), "r");
  if (!p) {
    *error = "cannot start gnuplot";
    return false;
  }
  std::string output;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) output += buf;
  const int status = pclose(p);
  if (status != 0) {
    *error = "gnuplot failed on " + script.string() + ": " + output.substr(0, 300);
    return false;
  }
  return true;
}

std::string Fixed(double x, int digits = 2) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

}  // namespace

bool BuildReport(const std::string& results_dir, const std::string& reports_dir,
                 std::string* error) {
  const fs::path results(results_dir), reports(reports_dir);
  if (!fs::is_directory(results)) {
    *error = "no results directory " + results_dir;
    return false;
  }
  fs::create_directories(reports / "data");
  std::vector<fs::path> experiments;
  for (const auto& e : fs::directory_iterator(results))
    if (fs::exists(e.path() / "experiment.json")) experiments.push_back(e.path());
  std::sort(experiments.begin(), experiments.end());
  if (experiments.empty()) {
    *error = "no experiments (experiment.json) under " + results_dir;
    return false;
  }
  std::ostringstream html, table;
  html << "<!doctype html><html><head><meta charset='utf-8'><title>cmerl report</title>"
          "<style>body{font-family:sans-serif;max-width:1200px;margin:auto}table{border-collapse:"
          "collapse}td,th{border:1px solid #ccc;padding:4px 8px}.met{color:green}.notmet{color:"
          "#b00}img{max-width:100%}</style></head><body><h1>cmerl: reproduced figures</h1>\n";
  table << "<h2>Final returns against the thesis's lines</h2><table><tr><th>experiment</th>"
           "<th>run</th><th>seeds</th><th>samples</th><th>final return (95% CI)</th><th>thesis "
           "line</th><th>grid-DP optimum</th><th>verdict</th></tr>\n";
  std::ostringstream figures;
  for (const auto& dir : experiments) {
    nlohmann::json exp;
    try {
      std::ifstream in(dir / "experiment.json");
      exp = nlohmann::json::parse(in);
    } catch (const std::exception& e) {
      *error = (dir / "experiment.json").string() + ": " + e.what();
      return false;
    }
    const std::string id = exp.at("id");
    std::vector<Curve> curves;
    for (const auto& run : exp.at("runs")) {
      Curve c;
      c.label = run.at("label");
      const std::string name = run.at("name");
      if (!fs::is_directory(dir / name)) continue;
      if (!AggregateRun((dir / name).string(), run.value("seeds", 20), &c.series, error))
        return false;
      c.data_file = (reports / "data" / (id + "_" + name + ".dat")).string();
      std::ofstream dat(c.data_file);
      dat << "# iteration samples mean lower upper iteration_s model_s planning_s seeds\n";
      for (const auto& p : c.series)
        dat << p.iteration << ' ' << p.samples << ' ' << p.mean << ' ' << p.lower << ' '
            << p.upper << ' ' << p.iteration_seconds << ' ' << p.model_seconds << ' '
            << p.planning_seconds << ' ' << p.seeds << '\n';
      const SeriesPoint& last = c.series.back();
      const double line = exp.value("reference_return", NAN);
      const bool met = last.mean >= line;
      table << "<tr><td>" << id << "</td><td>" << c.label << "</td><td>" << last.seeds
            << "</td><td>" << last.samples << "</td><td>" << Fixed(last.mean) << " ["
            << Fixed(last.lower) << ", " << Fixed(last.upper) << "]</td><td>" << line
            << "</td><td>" << Fixed(exp.value("optimal_return", NAN)) << "</td><td class='"
            << (met ? "met'>met" : "notmet'>not met, short by " + Fixed(line - last.mean))
            << "</td></tr>\n";
      curves.push_back(std::move(c));
    }
    if (curves.empty()) continue;
    if (!WriteFigure(exp, curves, reports, error)) return false;
    figures << "<h2>Thesis figure " << exp.value("thesis_figure", std::string("?")) << ": "
            << exp.value("title", id) << "</h2><p>" << exp.value("caption", std::string())
            << "</p><p><a href='" << id << ".svg'>SVG</a> · <a href='" << id
            << ".png'>PNG</a></p><img src='" << id << ".png' alt='" << id << "'>\n";
    figures << BackendTimingTable(dir.string(), exp);  // "" unless the runs differ by backend
  }
  table << "</table>\n";
  html << table.str() << figures.str() << "</body></html>\n";
  std::ofstream(reports / "index.html") << html.str();
  return true;
}

}  // namespace cmerl
