#include "reports/regression_figure.h"

#include <filesystem>
#include <sstream>
#include <vector>

#include "reports/report.h"

namespace cmerl {

namespace {

namespace fs = std::filesystem;


struct Panel {
  std::string target, formula;
  int components;
};

// Panels (a) and (b) of one target, as gnuplot commands.
std::string TargetPanels(const fs::path& data, const Panel& p, const std::string& letter_a,
                         const std::string& letter_b) {
  const std::string f = GnuplotQuote((data / ("regression_" + p.target + ".csv")).string());
  std::ostringstream gp;
  gp << "set title " << GnuplotQuote("(" + letter_a + ") " + p.formula + ", first run's 200 centres")
     << "\nset xlabel 't'\nset ylabel 'f(t)'\nunset logscale\nset key top left font ',8'\n"
     << "plot ";
  for (int j = 0; j < p.components; ++j)
    gp << f << " skip 1 using 1:" << j + 2 << " with lines lw 2 lc " << j + 1 << " title "
       << GnuplotQuote(p.components > 1 ? "f" + std::to_string(j) : "f") << ", ";
  gp << f << " skip 1 using " << p.components + 2
     << ":(-1.4) with points pt 2 ps 0.6 lc rgb 'forest-green' title 'centres'\n";
  auto series = [&](const std::string& method) {
    return GnuplotQuote((data / ("regression_" + p.target + "_" + method + ".csv")).string()) + " skip 1";
  };
  gp << "set title " << GnuplotQuote("(" + letter_b + ") held-out error, mean and 95% t-interval")
     << "\nset xlabel 'basis size'\nset ylabel 'error: mean of 1/2 |prediction - f|^2'\nset logscale xy\n"
     << "set key top right font ',8'\nplot " << series("matching_pursuit")
     << " using 1:2:3:4 with yerrorlines lw 2 lc 1 title 'matching pursuit', "
     << series("matching_pursuit_backfit")
     << " using 1:2:3:4 with yerrorlines lw 2 lc 2 title 'matching pursuit + backfit', "
     << series("kernel_regression")
     << " using 1:2:3:4 with yerrorbars pt 7 ps 1.2 lc 3 title 'kernel regression (all points)'\n";
  return gp.str();
}

}  // namespace

bool DrawRegressionFigures(const std::string& dir, int train, int runs, double noise,
                           std::string* error) {
  const fs::path data = fs::path(dir) / "data";
  const std::string setting = std::to_string(train) + " noisy samples (sigma " +
                              std::to_string(noise).substr(0, 4) + ") on [-2pi, 2pi], " +
                              std::to_string(runs) + " runs";
  const std::vector<std::pair<std::string, std::vector<Panel>>> figures = {
      {"fig4_1", {{"sin_cos_t", "[sin t, cos t, t]", 3}}},
      {"fig4_2",
       {{"sines", "sin t + sin(3t)/2", 1}, {"step", "sign(sin t)", 1}, {"chirp", "sin(t^2/4)", 1}}}};
  for (const auto& [id, panels] : figures) {
    std::ostringstream gp;
    gp << "set datafile separator ','\n";
    const int height = 100 + 420 * static_cast<int>(panels.size());
    for (const std::string& term : {"pngcairo size 1300," + std::to_string(height) + " font 'Sans,10'",
                                   "svg size 1300," + std::to_string(height)}) {
      const std::string ext = term.rfind("png", 0) == 0 ? ".png" : ".svg";
      gp << "set terminal " << term << "\nset output "
         << GnuplotQuote((fs::path(dir) / (id + ext)).string()) << "\nset multiplot layout "
         << panels.size() << ",2 title "
         << GnuplotQuote("Thesis fig. " + std::string(id == "fig4_1" ? "4.1" : "4.2") +
                  ": matching pursuit against kernel regression, " + setting)
         << "\nset grid\n";
      const char* letters = "abcdef";
      for (size_t i = 0; i < panels.size(); ++i)
        gp << TargetPanels(data, panels[i], std::string(1, letters[2 * i]),
                           std::string(1, letters[2 * i + 1]));
      gp << "unset multiplot\n";
    }
    if (!RunGnuplotScript((data / (id + ".gp")).string(), gp.str(), error)) return false;
  }
  return true;
}

}  // namespace cmerl
