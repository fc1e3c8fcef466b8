#include "reports/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "backends/base/one_line.h"
#include "data/atomic_file.h"
#include "reports/claims.h"
#include "reports/claims_page.h"
#include "reports/complexity_table.h"
#include "reports/csv_table.h"
#include "reports/exports.h"
#include "reports/html_text.h"
#include "reports/number_format.h"
#include "reports/robust_statistics.h"
#include "reports/stage_seconds.h"
#include "reports/statistics.h"
#include "reports/store_comparison.h"
#include "reports/summary_page.h"

namespace cmerl {

namespace fs = std::filesystem;

bool ReadJson(const fs::path& path, nlohmann::json* out, std::string* error) {
  try {
    std::ifstream in(path);
    if (!in) {
      *error = "cannot read " + path.string();
      return false;
    }
    *out = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    *error = path.string() + ": " + OneLine(e.what());
    return false;
  }
  return true;
}

fs::path RunResultsDir(const std::string& experiment_dir, const nlohmann::json& run) {
  if (run.contains("results"))
    return fs::path(experiment_dir).parent_path() / run.at("results").get<std::string>();
  return fs::path(experiment_dir) / run.at("name").get<std::string>();
}

namespace {

std::vector<fs::path> CompletedSeeds(const fs::path& run_dir, int seeds_wanted) {
  std::vector<fs::path> seeds;
  for (int s = 1; s <= seeds_wanted; ++s) {
    const fs::path dir = run_dir / ("seed_" + std::to_string(s));
    if (fs::exists(dir / "manifest.json")) seeds.push_back(dir);
  }
  return seeds;
}

double Mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / v.size();
}






}  // namespace

bool AggregateRun(const std::string& run_dir, int seeds_wanted, std::vector<SeriesPoint>* series,
                  std::string* error) {
  const std::vector<fs::path> seeds = CompletedSeeds(run_dir, seeds_wanted);
  if (seeds.empty()) {
    *error = "no completed runs under " + run_dir;
    return false;
  }
  std::map<int, std::vector<double>> returns, samples, it_s, model_s, plan_s, support;
  for (const auto& dir : seeds) {
    CsvTable results, timings;
    if (!CsvTable::Read((dir / "results.csv").string(), &results, error) ||
        !CsvTable::Read((dir / "timings.csv").string(), &timings, error))
      return false;
    for (int r = 0; r < results.rows(); ++r) {
      const int k = results.Count("iteration", r);
      if (k < 0) continue;
      returns[k].push_back(results.Number("return", r));
      samples[k].push_back(results.Number("samples", r));
      if (results.Has("support_size")) support[k].push_back(results.Number("support_size", r));
    }
    for (int r = 0; r < timings.rows(); ++r) {
      const int k = timings.Count("iteration", r);
      if (k < 0) continue;
      it_s[k].push_back(timings.Number("iteration_seconds", r));
      model_s[k].push_back(timings.Number("model_seconds", r));
      plan_s[k].push_back(timings.Number("planning_seconds", r));
    }
  }
  series->clear();
  double cumulative = 0.0;
  for (const auto& [k, values] : returns) {
    SeriesPoint p;
    p.iteration = k;
    p.samples = Mean(samples[k]);
    const MeanInterval m = MeanWithTInterval(values);
    p.seeds = m.n;
    p.mean = m.mean, p.lower = m.lower, p.upper = m.upper;
    Rng rng(k);  // fixed per iteration: the same results give the same bytes
    const IqmInterval q = IqmWithStratifiedBootstrap({values}, rng);
    p.iqm = q.iqm, p.iqm_lower = q.lower, p.iqm_upper = q.upper;
    p.iteration_seconds = Mean(it_s[k]);
    p.model_seconds = Mean(model_s[k]);
    p.planning_seconds = Mean(plan_s[k]);
    cumulative += p.iteration_seconds;
    p.cumulative_seconds = cumulative;
    p.support_size = support[k].empty() ? 0.0 : Mean(support[k]);
    series->push_back(p);
  }
  return true;
}

std::string AggregatePath(const std::string& reports_dir, const std::string& experiment,
                          const std::string& run) {
  return (fs::path(reports_dir) / "data" / (experiment + "_" + run + ".csv")).string();
}

std::string SeedReturnsPath(const std::string& aggregate_path) {
  return aggregate_path.substr(0, aggregate_path.size() - 4) + "_seeds.csv";
}

namespace {

// A row per iteration, a column per completed seed: the returns the figure draws one by one
// when there are too few seeds for an interval.
bool WriteSeedReturns(const std::string& run_dir, int seeds_wanted, const std::string& path,
                      std::string* error) {
  std::map<int, std::map<int, std::string>> table;  // iteration → column → return as printed
  std::ostringstream o;
  o << "iteration";
  int column = 0;
  for (const auto& dir : CompletedSeeds(run_dir, seeds_wanted)) {
    CsvTable results;
    if (!CsvTable::Read((dir / "results.csv").string(), &results, error)) return false;
    o << "," << dir.filename().string();
    for (int r = 0; r < results.rows(); ++r)
      if (results.Count("iteration", r) >= 0)
        table[results.Count("iteration", r)][column] = results.Text("return", r);
    ++column;
  }
  o << "\n";
  for (const auto& [k, row] : table) {
    o << k;
    for (int c = 0; c < column; ++c) o << "," << (row.count(c) ? row.at(c) : "NaN");
    o << "\n";
  }
  return WriteFileAtomically(path, o.str(), error);
}

}  // namespace

// Column numbers (1-based) that the figure script reads.
constexpr int kColIteration = 1, kColMean = 4, kColLower = 5, kColUpper = 6,
              kColIterationSeconds = 10, kColModelSeconds = 11, kColPlanningSeconds = 12,
              kColSupportSize = 14;

bool WriteRunAggregate(const std::string& run_dir, int seeds, const std::string& csv_path,
                       std::string* error) {
  std::vector<SeriesPoint> series;
  if (!AggregateRun(run_dir, seeds, &series, error)) return false;
  const auto g = [](double x) { return Significant(x, 10); };
  std::ostringstream o;
  o << "iteration,samples,seeds,mean,t_lower,t_upper,iqm,iqm_lower,iqm_upper,"
       "iteration_seconds,model_seconds,planning_seconds,cumulative_seconds,support_size\n";
  for (const auto& p : series)
    o << p.iteration << ',' << g(p.samples) << ',' << p.seeds << ',' << g(p.mean) << ','
      << g(p.lower) << ',' << g(p.upper) << ',' << g(p.iqm) << ',' << g(p.iqm_lower) << ','
      << g(p.iqm_upper) << ',' << g(p.iteration_seconds) << ',' << g(p.model_seconds) << ','
      << g(p.planning_seconds) << ',' << g(p.cumulative_seconds) << ',' << g(p.support_size)
      << '\n';
  std::error_code ec;
  fs::create_directories(fs::path(csv_path).parent_path(), ec);
  return WriteSeedReturns(run_dir, seeds, SeedReturnsPath(csv_path), error) &&
         WriteFileAtomically(csv_path, o.str(), error);
}

std::vector<std::string> FigureOutputs(const std::string& reports_dir, const std::string& id,
                                       const std::string& layout) {
  const fs::path r(reports_dir);
  if (layout == "table") return {(r / (id + ".html")).string()};
  return {(r / (id + ".png")).string(), (r / (id + ".svg")).string()};
}

namespace {

// The table layout: per run, the last iteration of its seeds (numbers averaged over seeds).
bool WriteRunTable(const nlohmann::json& exp, const std::string& experiment_dir,
                   const std::string& reports_dir, std::string* error) {
  const std::string id = exp.at("id");
  const double line = exp.value("reference_return", NAN);
  std::ostringstream o;
  o << "<table><tr><th>run</th><th>seeds</th><th>samples</th><th>σ_SA</th><th>κ (ridge)</th>"
       "<th>raw mass Σα<br>median / p10</th><th>raw ‖α‖₁<br>median / p10</th><th>mass Σα after "
       "contraction<br>median / p10</th><th>‖α‖₁ after<br>median / p10</th><th>return: seed mean "
       "(and spread below 5 seeds), then (sd over evaluation episodes)</th><th>against the line of "
    << Fixed(line, 0) << "</th><th>the thesis's claim</th></tr>\n";
  int rows = 0;
  for (const auto& run : exp.at("runs")) {
    const auto seeds = CompletedSeeds(RunResultsDir(experiment_dir, run), run.value("seeds", 20));
    if (seeds.empty()) continue;
    std::map<std::string, std::vector<double>> v;
    double samples = 0.0;
    for (const auto& dir : seeds) {
      CsvTable t;
      if (!CsvTable::Read((dir / "results.csv").string(), &t, error)) return false;
      const int last = t.rows() - 1;
      for (const char* c : {"return", "return_std", "bandwidth", "ridge", "raw_mass_median",
                            "raw_mass_p10", "raw_l1_median", "raw_l1_p10", "mass_median",
                            "mass_p10", "l1_median", "l1_p10"})
        v[c].push_back(t.Number(c, last));
      samples = t.Number("samples", last);
    }
    auto pair = [&](const char* a, const char* b) {
      return Significant(Mean(v[a]), 3) + " / " + Significant(Mean(v[b]), 3);
    };
    const double mean = Mean(v["return"]);
    const bool met = mean >= line;
    const double kappa = Mean(v["ridge"]);
    o << "<tr><td>" << Html(run.at("label")) << "</td><td>" << seeds.size() << "</td><td>"
      << samples << "</td><td>" << Fixed(Mean(v["bandwidth"]), 3) << "</td><td>"
      << (kappa > 0 ? Significant(kappa, 3) : std::string("—")) << "</td><td>"
      << pair("raw_mass_median", "raw_mass_p10") << "</td><td>"
      << pair("raw_l1_median", "raw_l1_p10") << "</td><td>" << pair("mass_median", "mass_p10")
      << "</td><td>" << pair("l1_median", "l1_p10") << "</td><td>"
      << MeanAndSpreadText(v["return"]) << " (" << Fixed(Mean(v["return_std"])) << ")</td><td class='"
      << (met ? "met'>met, by " + Fixed(mean - line)
              : "notmet'>short by " + Fixed(line - mean))
      << "</td><td>" << Html(run.value("claim", std::string())) << "</td></tr>\n";
    ++rows;
  }
  if (rows == 0) {
    *error = "no completed runs for " + id;
    return false;
  }
  o << "</table>\n";
  return WriteFileAtomically(FigureOutputs(reports_dir, id, "table").front(), o.str(), error);
}

}  // namespace

std::string GnuplotQuote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

bool RunGnuplotScript(const std::string& script, const std::string& text, std::string* error) {
  if (!WriteFileAtomically(script, text, error)) return false;
  const std::string cmd = "gnuplot " + GnuplotQuote(script) + " 2>&1";
  std::FILE* p = popen(cmd.c_str(), "r");
  if (!p) {
    *error = "cannot start gnuplot";
    return false;
  }
  std::string output;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) output += buf;
  if (pclose(p) != 0) {
    std::string first = output.substr(0, 300);  // one line: gnuplot's message folded
    for (char& c : first)
      if (c == '\n') c = ' ';
    *error = "gnuplot failed on " + script + ": " + first;
    return false;
  }
  return true;
}

namespace {

// The grid layout (thesis figs 4.3–4.7): small multiples of the return (seed mean) against the
// iteration, one panel per (row, column), each run in its panel with its colour, dashed or not.
bool WriteGridFigure(const nlohmann::json& exp, const std::string& reports_dir,
                     std::string* error) {
  const std::string id = exp.at("id");
  const auto rows = exp.at("grid_rows").get<std::vector<std::string>>();
  const auto columns = exp.at("grid_columns").get<std::vector<std::string>>();
  std::vector<std::vector<std::string>> items(rows.size() * columns.size());
  int drawn = 0;
  for (const auto& run : exp.at("runs")) {
    const std::string csv = AggregatePath(reports_dir, id, run.at("name"));
    CsvTable t;
    std::string ignored;
    if (!fs::exists(csv) || !CsvTable::Read(csv, &t, &ignored) || t.rows() == 0) continue;
    const auto panel = run.at("panel").get<std::vector<int>>();
    auto& list = items[panel[0] * columns.size() + panel[1]];
    list.push_back(GnuplotQuote(csv) + " skip 1 using " + std::to_string(kColIteration) + ":" +
                   std::to_string(kColMean) + " with linespoints lw 2 pt 7 ps 0.5 lc " +
                   std::to_string(run.value("colour", 0) + 1) + " dt " +
                   (run.value("dashed", false) ? "2" : "1") + " title " +
                   GnuplotQuote(run.at("label").get<std::string>()));
    ++drawn;
  }
  if (drawn == 0) {
    *error = "no aggregated runs for " + id;
    return false;
  }
  const double line = exp.value("reference_return", NAN);
  const fs::path reports(reports_dir);
  std::ostringstream gp;
  gp << "set datafile separator ','\n";
  const int height = 120 + 330 * static_cast<int>(rows.size());
  for (const std::string& term : {"pngcairo size 1400," + std::to_string(height) +
                                     " font 'Sans,10'",
                                 "svg size 1400," + std::to_string(height)}) {
    const std::string ext = term.rfind("png", 0) == 0 ? ".png" : ".svg";
    gp << "set terminal " << term << "\nset output "
       << GnuplotQuote((reports / (id + ext)).string()) << "\nset multiplot layout "
       << rows.size() << "," << columns.size() << " title "
       << GnuplotQuote("Thesis fig. " + exp.value("thesis_figure", std::string("?")) + ": " +
                       exp.value("title", id) + " (return, seed mean)")
       << "\nset grid\nset xlabel 'Iteration'\nset ylabel 'Return'\n"
       << "set key bottom right font ',8' samplen 2\n";
    if (std::isfinite(line)) gp << "set yrange [0:" << 1.2 * line << "]\n";
    for (size_t r = 0; r < rows.size(); ++r)
      for (size_t c = 0; c < columns.size(); ++c) {
        gp << "set title " << GnuplotQuote(columns[c] + ", " + rows[r]) << "\n";
        std::vector<std::string> list = items[r * columns.size() + c];
        if (std::isfinite(line))
          list.push_back(Fixed(line, 6) + " with lines dt 3 lc rgb 'black' notitle");
        if (r + c > 0) gp << "unset key\n";
        gp << "plot ";
        for (size_t i = 0; i < list.size(); ++i) gp << (i ? ", " : "") << list[i];
        gp << "\n";
      }
    gp << "unset multiplot\n";
  }
  return RunGnuplotScript((reports / "data" / (id + ".gp")).string(), gp.str(), error);
}

}  // namespace

bool WriteFigure(const std::string& experiment_dir, const std::string& reports_dir,
                 std::string* error) {
  nlohmann::json exp;
  if (!ReadJson(fs::path(experiment_dir) / "experiment.json", &exp, error)) return false;
  const std::string id = exp.at("id");
  if (exp.value("layout", std::string("figure")) == "table")
    return WriteRunTable(exp, experiment_dir, reports_dir, error);
  if (exp.value("layout", std::string("figure")) == "grid")
    return WriteGridFigure(exp, reports_dir, error);
  struct Curve {
    std::string label, csv;
    int seeds = 0;
  };
  std::vector<Curve> curves;
  for (const auto& run : exp.at("runs")) {
    const std::string csv = AggregatePath(reports_dir, id, run.at("name"));
    CsvTable t;
    std::string ignored;
    if (fs::exists(csv) && CsvTable::Read(csv, &t, &ignored) && t.rows() > 0)
      curves.push_back({run.at("label"), csv, std::max(0, t.Count("seeds", t.rows() - 1))});
  }
  if (curves.empty()) {
    *error = "no aggregated runs for " + id;
    return false;
  }
  const fs::path reports(reports_dir);
  const double line = exp.value("reference_return", NAN);
  const double optimum = exp.value("optimal_return", NAN);
  // Panel (a): the mean with its t-band, or, below kMinSeedsForInterval seeds, every seed thin
  // and the mean bold (a t-band from 2 seeds spans ±12.7 standard errors).
  auto returns_plot = [&]() {
    std::vector<std::string> items;
    for (size_t i = 0; i < curves.size(); ++i) {
      const Curve& c = curves[i];
      const std::string f = GnuplotQuote(c.csv) + " skip 1", colour = std::to_string(i + 1);
      if (c.seeds >= kMinSeedsForInterval)
        items.push_back(f + " using " + std::to_string(kColIteration) + ":" +
                        std::to_string(kColLower) + ":" + std::to_string(kColUpper) +
                        " with filledcurves lc " + colour +
                        " fs transparent solid 0.12 noborder notitle");
      else
        for (int s = 0; s < c.seeds; ++s)
          items.push_back(GnuplotQuote(SeedReturnsPath(c.csv)) + " skip 1 using 1:" +
                          std::to_string(s + 2) + " with lines lw 0.8 lc " + colour + " notitle");
      items.push_back(f + " using " + std::to_string(kColIteration) + ":" +
                      std::to_string(kColMean) + " with linespoints lw 2.5 lc " + colour + " pt " +
                      std::to_string(i + 5) + " title " + GnuplotQuote(c.label));
    }
    if (std::isfinite(line))
      items.push_back(Fixed(line, 6) + " with lines dt 2 lw 1.5 lc rgb 'black' title 'thesis "
                      "near-optimal line (" + Fixed(line, 0) + ")'");
    if (std::isfinite(optimum))
      items.push_back(Fixed(optimum, 6) + " with lines dt 3 lw 1.5 lc rgb 'gray40' title "
                      "'grid-DP optimum (" + Fixed(optimum, 1) + ")'");
    std::string out = "plot ";
    for (size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
    return out;
  };
  auto seconds_plot = [&](int column) {
    std::ostringstream o;
    o << "plot ";
    for (size_t i = 0; i < curves.size(); ++i)
      o << GnuplotQuote(curves[i].csv) << " skip 1 using " << kColIteration << ':' << column
        << " with linespoints lw 1.5 lc " << i + 1 << " pt " << i + 5 << " notitle"
        << (i + 1 < curves.size() ? ", " : "");
    return o.str();
  };
  bool few_seeds = false;
  for (const auto& c : curves) few_seeds = few_seeds || c.seeds < kMinSeedsForInterval;
  const std::string title = exp.value("title", id);
  const fs::path script = reports / "data" / (id + ".gp");
  std::ostringstream gp;
  gp << "set datafile separator ','\n";
  for (const std::string term : {"pngcairo size 1400,1100 font 'Sans,11'", "svg size 1400,1100"}) {
    const std::string ext = term.rfind("png", 0) == 0 ? ".png" : ".svg";
    // The key sits below panel (a), outside every data area; (b)–(d) use its colours.
    gp << "set terminal " << term << "\nset output " << GnuplotQuote((reports / (id + ext)).string())
       << "\nset multiplot layout 2,2 title "
       << GnuplotQuote("Thesis fig. " + exp.value("thesis_figure", std::string("?")) + ": " + title)
       << "\nset grid\nset xlabel 'Iteration'\n"
       << "set key outside below left Left reverse font ',9' maxcols 2\n";
    const double top = 1.15 * std::max(std::isfinite(line) ? line : 0.0,
                                       std::isfinite(optimum) ? optimum : 0.0);
    gp << "set title "
       << GnuplotQuote(few_seeds ? "(a) Discounted return: mean bold, each seed thin (< 5 seeds)"
                                 : "(a) Empirical discounted return (mean, 95% t-interval over seeds)")
       << "\nset ylabel 'Return'\n";
    if (top > 0) gp << "set yrange [0:" << top << "]\n";
    gp << returns_plot() << "\n";
    gp << "unset key\nset autoscale y\nset title '(b) Iteration time (colours as in (a))'\n"
       << "set ylabel 'Seconds'\n" << seconds_plot(kColIterationSeconds) << "\n";
    // panel_c: support_size draws |C| instead (figures 5.5–5.8 vary δ_lossy, which sets it).
    if (exp.value("panel_c", std::string("model_seconds")) == "support_size")
      gp << "set title '(c) Support size (|C| for CCME)'\nset ylabel 'States'\n"
         << seconds_plot(kColSupportSize) << "\nset ylabel 'Seconds'\n";
    else
      gp << "set title '(c) Model construction time'\n" << seconds_plot(kColModelSeconds) << "\n";
    gp << "set title '(d) Planning time'\n" << seconds_plot(kColPlanningSeconds) << "\n";
    gp << "unset multiplot\n";
  }
  return RunGnuplotScript(script.string(), gp.str(), error);
}


bool ListExperiments(const std::string& results_dir, std::vector<std::string>* dirs,
                     std::string* error) {
  if (!fs::is_directory(results_dir)) {
    *error = "no results directory " + results_dir;
    return false;
  }
  dirs->clear();
  for (const auto& e : fs::directory_iterator(results_dir))
    if (fs::exists(e.path() / "experiment.json")) dirs->push_back(e.path().string());
  std::sort(dirs->begin(), dirs->end());
  if (dirs->empty()) {
    *error = "no experiments (experiment.json) under " + results_dir;
    return false;
  }
  return true;
}

namespace {

// The last row of an aggregate CSV.
bool FinalRow(const std::string& csv, CsvTable* table, int* row, std::string* error) {
  if (!CsvTable::Read(csv, table, error)) return false;
  if (table->rows() == 0) {
    *error = csv + ": no rows";
    return false;
  }
  *row = table->rows() - 1;
  return true;
}

struct LineMet {
  std::string label;
  double mean = 0.0;
  bool met = false;
};

// The caption's sentence on the thesis's line: who met it at the last iteration, by how much.
std::string LineSentence(double line, const std::vector<LineMet>& verdicts) {
  if (!std::isfinite(line) || verdicts.empty()) return "";
  std::string met, missed;
  for (const auto& v : verdicts) {
    std::string& to = v.met ? met : missed;
    to += std::string(to.empty() ? "" : "; ") + v.label + " " + Fixed(v.mean) + " (" +
          (v.met ? "+" + Fixed(v.mean - line) : "short by " + Fixed(line - v.mean)) + ")";
  }
  return "Against the thesis's line of " + Fixed(line, 0) + " at the last iteration (seed mean): " +
         (met.empty() ? "no run met it" : "met by " + met) +
         (missed.empty() ? "" : std::string(met.empty() ? ": " : "; not met by ") + missed) + ".";
}

// Final returns per seed, read from the seeds' results.csv.
std::vector<double> FinalReturns(const fs::path& run_dir, int seeds) {
  std::vector<double> out;
  std::string error;
  for (const auto& dir : CompletedSeeds(run_dir, seeds)) {
    CsvTable t;
    if (CsvTable::Read((dir / "results.csv").string(), &t, &error) && t.rows() > 0)
      out.push_back(t.Number("return", t.rows() - 1));
  }
  return out;
}

}  // namespace

namespace {

// The index's tables and sections, one function each.

std::string ReturnsRow(const std::string& id, const std::string& label, const CsvTable& t, int r,
                       const std::vector<double>& finals, double line,
                       const nlohmann::json& exp) {
  const double mean = t.Number("mean", r);
  const bool met = mean >= line;
  const bool interval = static_cast<int>(finals.size()) >= kMinSeedsForInterval;
  std::ostringstream o;
  o << "<tr><td>" << id << "</td><td>" << Html(label) << "</td><td>" << t.Text("seeds", r)
    << "</td><td>" << t.Text("samples", r) << "</td><td>" << MeanAndSpreadText(finals)
    << "</td><td>"
    << (interval ? Fixed(t.Number("iqm", r)) + " [" + Fixed(t.Number("iqm_lower", r)) + ", " +
                       Fixed(t.Number("iqm_upper", r)) + "]"
                 : std::string("— (fewer than 5 seeds)"))
    << "</td><td>" << line << "</td><td>"
    << (exp.contains("optimal_return") ? Fixed(exp["optimal_return"].get<double>())
                                       : std::string("none (no grid DP)"))
    << "</td><td class='"
    << (met ? "met'>met, by " + Fixed(mean - line)
            : "notmet'>not met, short by " + Fixed(line - mean))
    << "</td></tr>\n";
  return o.str();
}

std::string TimingsRow(const std::string& id, const std::string& label, const CsvTable& t,
                       int r) {
  std::ostringstream o;
  o << "<tr><td>" << id << "</td><td>" << Html(label) << "</td><td>" << t.Text("samples", r)
    << "</td><td>" << Fixed(t.Number("model_seconds", r)) << "</td><td>"
    << Fixed(t.Number("planning_seconds", r)) << "</td><td>"
    << Fixed(t.Number("iteration_seconds", r)) << "</td><td>"
    << Fixed(t.Number("cumulative_seconds", r), 1) << "</td></tr>\n";
  return o.str();
}

bool ManifestRow(const std::string& id, const std::string& label, const fs::path& run_dir,
                 int seeds, std::string* row, std::string* error) {
  const auto done = CompletedSeeds(run_dir, seeds);
  nlohmann::json m;
  if (!ReadJson(done.front() / "manifest.json", &m, error)) return false;
  auto field = [&](const nlohmann::json& j, const char* key) {
    return j.contains(key) ? Html(j[key].is_string() ? j[key].get<std::string>() : j[key].dump())
                           : std::string("?");
  };
  const nlohmann::json build = m.value("build", nlohmann::json::object());
  std::ostringstream o;
  o << "<tr><td>" << id << "</td><td>" << Html(label) << "</td><td>" << done.size()
    << "</td><td>" << field(m, "algorithm") << "</td><td>" << field(m, "backend")
    << "</td><td><code>" << field(m, "config_hash") << "</code></td><td>"
    << field(m, "code_version") << "</td><td>" << field(build, "compiler") << "</td><td>"
    << field(m.value("machine", nlohmann::json::object()), "hostname") << "</td><td>"
    << field(build, "openmp_threads") << "</td></tr>\n";
  *row = o.str();
  return true;
}

// An experiment's section: title, caption with the line's verdict, the figure or table, and
// its seconds per stage.
std::string FigureSection(const std::string& dir, const nlohmann::json& exp,
                          const std::string& reports_dir, const std::vector<LineMet>& verdicts,
                          const std::vector<ClaimResult>* claims) {
  const std::string id = exp.at("id");
  const std::string figure = exp.value("thesis_figure", std::string("?"));
  const double line = exp.value("reference_return", NAN);
  const bool table = exp.value("layout", std::string("figure")) == "table";
  std::ostringstream o;
  o << "<h2 id='" << Html(id) << "'>Thesis figure " << Html(figure) << ": "
    << Html(exp.value("title", id)) << "</h2><p>" << Html(exp.value("caption", std::string()))
    << " " << Html(LineSentence(line, verdicts));
  if (claims) {
    const std::string v = FigureVerdicts(*claims, figure);
    if (!v.empty())
      o << " The thesis's claims on figure " << Html(figure) << ": <a href='claims.html'>" << v
        << "</a>.";
  }
  o << "</p>";
  o << "<p>Profile <b>" << Html(exp.value("profile", std::string("?"))) << "</b>";
  if (!table) {
    int fewest = 1 << 30;  // over the runs drawn (those with a completed seed)
    for (const auto& run : exp.at("runs")) {
      const int done = static_cast<int>(
          CompletedSeeds(RunResultsDir(dir, run), run.value("seeds", 20))
              .size());
      if (done > 0) fewest = std::min(fewest, done);
    }
    o << "; dashed: the thesis's near-optimal line (" << line << ")"
      << (exp.contains("optimal_return")
              ? "; dotted: this MDP's grid-DP optimum (" +
                    Fixed(exp["optimal_return"].get<double>()) + ", " +
                    Html(exp.value("optimal_return_method", std::string())) + ")"
              : std::string("; no grid-DP optimum (the state space is too large for one)"))
      << (fewest < kMinSeedsForInterval
              ? ". With fewer than 5 seeds, panel (a) draws each seed as a thin line and the "
                "mean bold, without an interval"
              : std::string());
  }
  o << ".</p>";
  if (table)
    o << ReadFileText(FigureOutputs(reports_dir, id, "table").front());
  else
    o << "<p><a href='" << id << ".svg'>SVG</a> · <a href='" << id
      << ".png'>PNG</a></p><img src='" << id << ".png' alt='" << id << "'>\n";
  o << StageSecondsTable(dir, exp);
  return o.str();
}

// Final return ÷ thesis line, per run name found in several experiments (rliable).
std::string AcrossTasksTable(const std::map<std::string, std::vector<std::vector<double>>>& scores,
                             const std::map<std::string, std::vector<std::string>>& tasks_of) {
  std::ostringstream o;
  o << "<h2>Across tasks: IQM of final return ÷ thesis line</h2><p>Runs of the same name in "
       "several experiments, seeds pooled, bootstrap stratified by experiment (rliable). 1 "
       "means the thesis's line.</p><table><tr><th>run</th><th>tasks</th><th>runs</th><th>"
       "IQM (95% CI)</th></tr>\n";
  for (const auto& [name, tasks] : scores) {
    if (tasks.size() < 2) continue;
    size_t runs = 0;
    for (const auto& t : tasks) runs += t.size();
    Rng rng(1);
    const IqmInterval q = IqmWithStratifiedBootstrap(tasks, rng);
    std::string ids;
    for (const auto& id : tasks_of.at(name)) ids += (ids.empty() ? "" : ", ") + id;
    o << "<tr><td>" << Html(name) << "</td><td>" << ids << "</td><td>" << runs << "</td><td>"
      << Fixed(q.iqm, 3) << " [" << Fixed(q.lower, 3) << ", " << Fixed(q.upper, 3)
      << "]</td></tr>\n";
  }
  return o.str() + "</table>\n";
}

}  // namespace

const std::vector<StandaloneFigure>& StandaloneFigures() {
  static const std::vector<StandaloneFigure> figures = {
      {"fig4_1", "4.1", "Vector-valued matching pursuit on [sin t, cos t, t]",
       "Made by `cmerl regression`: held-out error of matching pursuit with and without "
       "backfitting against kernel ridge regression on all training points, 20 runs."},
      {"fig4_2", "4.2", "Matching pursuit on scalar targets",
       "Made by `cmerl regression`, as figure 4.1 on three scalar targets of this project's "
       "choice (the thesis does not name its own)."},
      {"fig6_10", "6.10", "ACCME's last-layer group norms",
       "Made by `cmerl group-norms`: the row norms of W after the initial and the shrinkage "
       "phase of fig6_6's ACCME, per policy iteration."},
      {"figA_1", "A.1", "Regression MP against RKHS-norm MP for sparsifying B",
       "Made by `cmerl sparsify-basis`: the test error of CCME's embedding with B chosen by "
       "regression matching pursuit, or by sparsifying a dense embedding in the RKHS norm "
       "(Alg 24), on 10 sets of CCME's own 2000 transitions. The thesis finds very similar "
       "errors."},
  };
  return figures;
}

bool WriteIndex(const std::string& results_dir, const std::string& reports_dir,
                const ReportInputs& inputs, std::string* error) {
  std::vector<std::string> experiments;
  if (!ListExperiments(results_dir, &experiments, error)) return false;
  std::vector<ClaimSpec> specs;
  std::vector<UntestedClaim> untested;
  std::vector<ClaimResult> claims;
  std::string claims_line;
  const bool with_claims = !inputs.claims_registry.empty();
  if (with_claims) {
    FigureExperiments drawn;
    for (const auto& dir : experiments) {
      nlohmann::json exp;
      if (!ReadJson(fs::path(dir) / "experiment.json", &exp, error)) return false;
      // Linked only where the index has a section: an experiment with a drawn run.
      bool any = false;
      for (const auto& run : exp.at("runs"))
        any = any || fs::exists(AggregatePath(reports_dir, exp.at("id"), run.at("name")));
      if (any) drawn[exp.value("thesis_figure", std::string())].push_back(exp.at("id"));
    }
    if (!LoadClaimRegistry(inputs.claims_registry, &specs, &untested, error) ||
        !EvaluateClaims(inputs.claims_evidence, specs, &claims, error) ||
        !WriteClaimsPages(claims, untested, drawn, reports_dir, error))
      return false;
    claims_line = "<p><a href='claims.html'>The thesis's claims</a>, decided from these runs: " +
                  std::to_string(claims.size()) + " claims, " + VerdictCounts(claims) +
                  " (<a href='claims.csv'>claims.csv</a>).</p>\n";
  }
  std::string store_section;
  if (!inputs.store.empty()) {
    StoreComparison comparison;
    if (!CompareWithStore(results_dir, inputs.store, &comparison, error)) return false;
    store_section = StoreComparisonHtml(comparison, inputs.store);
    claims_line += "<p><a href='#store'>Compared with the evidence store</a>: " +
                   std::to_string(comparison.identical) + " seeds identical, " +
                   std::to_string(comparison.differ.size()) + " differ.</p>\n";
  }
  std::ostringstream returns, timings, manifests, figures;
  returns << "<h2>Final returns against the thesis's lines</h2><p>Mean over seeds with its 95% "
             "t-interval [in brackets] (as the thesis), and the interquartile mean with its 95% "
             "stratified-bootstrap interval (as rliable). Below 5 seeds an interval says nothing "
             "(from 2 seeds the t-interval spans ±12.7 standard errors): the seeds' minimum and "
             "maximum are given instead (in parentheses), and no IQM.</p><table><tr><th>"
             "experiment</th><th>run</th><th>seeds</th><th>samples</th><th>final return, mean"
             "</th><th>IQM (95% bootstrap CI)</th><th>thesis line</th><th>grid-DP optimum</th>"
             "<th>verdict (seed mean against the line)</th></tr>\n";
  timings << "<h2>Seconds per iteration (last iteration, seed mean)</h2><table><tr><th>"
             "experiment</th><th>run</th><th>samples</th><th>model</th><th>planning</th><th>"
             "iteration</th><th>whole run</th></tr>\n";
  manifests << "<h2>Runs: manifests</h2><table><tr><th>experiment</th><th>run</th><th>seeds"
               "</th><th>algorithm</th><th>backend</th><th>config hash (seed 1)</th><th>code "
               "version</th><th>compiler</th><th>machine</th><th>OpenMP threads</th></tr>\n";
  std::map<std::string, std::vector<std::vector<double>>> normalised;
  std::map<std::string, std::vector<std::string>> normalised_tasks;
  for (const auto& dir : experiments) {
    nlohmann::json exp;
    if (!ReadJson(fs::path(dir) / "experiment.json", &exp, error)) return false;
    const std::string id = exp.at("id");
    const double line = exp.value("reference_return", NAN);
    std::vector<LineMet> verdicts;
    for (const auto& run : exp.at("runs")) {
      const std::string name = run.at("name"), label = run.at("label");
      const std::string csv = AggregatePath(reports_dir, id, name);
      if (!fs::exists(csv)) continue;
      CsvTable t;
      int r;
      if (!FinalRow(csv, &t, &r, error)) return false;
      const int seeds = run.value("seeds", 20);
      const fs::path run_dir = RunResultsDir(dir, run);
      const std::vector<double> finals = FinalReturns(run_dir, seeds);
      returns << ReturnsRow(id, label, t, r, finals, line, exp);
      timings << TimingsRow(id, label, t, r);
      verdicts.push_back({label, t.Number("mean", r), t.Number("mean", r) >= line});
      if (std::isfinite(line) && line > 0) {
        std::vector<double> scores = finals;
        for (double& s : scores) s /= line;
        normalised[name].push_back(scores);
        normalised_tasks[name].push_back(id);
      }
      std::string row;
      if (!ManifestRow(id, label, run_dir, seeds, &row, error)) return false;
      manifests << row;
    }
    if (!verdicts.empty())
      figures << FigureSection(dir, exp, reports_dir, verdicts, with_claims ? &claims : nullptr);
  }
  std::vector<std::string> comparisons;  // chapter 7's
  for (const auto& dir : experiments) {
    nlohmann::json exp;
    if (ReadJson(fs::path(dir) / "experiment.json", &exp, error) && exp.value("comparison", false))
      comparisons.push_back(dir);
  }
  figures << ComplexityTable(comparisons);
  if (!WriteSummaryPage(comparisons, reports_dir, error) ||
      !WriteExports(experiments, reports_dir, error))
    return false;
  for (const auto& f : StandaloneFigures()) {
    if (!fs::exists(fs::path(reports_dir) / (f.id + ".png"))) continue;
    figures << "<h2>Thesis figure " << f.thesis_figure << ": " << Html(f.title) << "</h2><p>"
            << Html(f.caption) << "</p><p><a href='" << f.id << ".svg'>SVG</a> · <a href='"
            << f.id << ".csv'>CSV</a></p><img src='" << f.id << ".png' alt='" << f.id << "'>\n";
  }
  std::ostringstream html;
  html << "<!doctype html><html><head><meta charset='utf-8'><title>cmerl report</title>"
          "<style>body{font-family:sans-serif;max-width:1200px;margin:auto}table{border-collapse:"
          "collapse}td,th{border:1px solid #ccc;padding:4px 8px}.met{color:green}.notmet{color:"
          "#b00}img{max-width:100%}</style></head><body><h1>cmerl: reproduced figures</h1>\n"
       << claims_line <<
          "<p><a href='summary.html'>Summary of chapter 7's comparison</a>: per task and "
          "method, the final return, the samples to the thesis's line, seconds per iteration and "
          "DQN's sample efficiency against each.</p>\n"
          "<p>Every run in one long-format table, <a href='all_runs.csv'>all_runs.csv</a> "
          "(<code>pandas.read_csv</code>), and chapter 7's final returns as rliable's score "
          "dictionary, <a href='scores.json'>scores.json</a>.</p>\n"
       << "<p>Built from <code>" << Html(results_dir) << "</code>. Each figure's data are in "
          "<code>data/</code> (one CSV per run, the gnuplot script beside it).</p>\n"
       << returns.str() << "</table>\n" << AcrossTasksTable(normalised, normalised_tasks)
       << figures.str() << timings.str() << "</table>\n" << manifests.str()
       << "</table>\n" << store_section << kBrokenImagesScript << "</body></html>\n";
  return WriteFileAtomically((fs::path(reports_dir) / "index.html").string(), html.str(), error);
}

bool BuildReport(const std::string& results_dir, const std::string& reports_dir,
                 const ReportInputs& inputs, std::string* error) {
  std::vector<std::string> experiments;
  if (!ListExperiments(results_dir, &experiments, error)) return false;
  for (const auto& dir : experiments) {
    nlohmann::json exp;
    if (!ReadJson(fs::path(dir) / "experiment.json", &exp, error)) return false;
    bool any = false;
    for (const auto& run : exp.at("runs")) {
      const fs::path run_dir = RunResultsDir(dir, run);
      // A report of what exists: runs without a finished seed (not yet run) are left out.
      if (CompletedSeeds(run_dir, run.value("seeds", 20)).empty()) continue;
      if (!WriteRunAggregate(run_dir.string(), run.value("seeds", 20),
                             AggregatePath(reports_dir, exp.at("id"), run.at("name")), error))
        return false;
      any = true;
    }
    if (any && !WriteFigure(dir, reports_dir, error)) return false;
  }
  return WriteIndex(results_dir, reports_dir, inputs, error);
}

}  // namespace cmerl
