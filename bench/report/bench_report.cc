// cmerl_bench_report BENCH.json OUT_DIR: the benchmark page. Each benchmark's time beside its
// floor, max(flops ÷ peak, bytes ÷ bandwidth), with the peak (best BM_Gemm GFLOP/s) and the
// bandwidth (best BM_Stream GB/s) measured in the same run: OUT_DIR/index.html (a table and
// figures of time against n per backend) and OUT_DIR/*.png by gnuplot.
#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Row {
  std::string family, label, name;
  int n = 0;
  double seconds = 0.0, flops = 0.0, bytes = 0.0;
};

double Seconds(const nlohmann::json& b) {
  const std::string unit = b.value("time_unit", "ns");
  const double scale = unit == "ms" ? 1e-3 : unit == "us" ? 1e-6 : unit == "s" ? 1.0 : 1e-9;
  return b.at("real_time").get<double>() * scale;
}

std::string Fmt(const char* f, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: cmerl_bench_report BENCH.json OUT_DIR\n");
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::fprintf(stderr, "cmerl_bench_report: error: cannot read %s\n", argv[1]);
    return 2;
  }
  // Google Benchmark writes the coefficient of variation of an all-zero counter as a bare
  // `-nan`, which is not JSON: read it as null.
  std::stringstream raw;
  raw << in.rdbuf();
  std::string text = raw.str();
  for (const std::string bad : {"-nan", "nan", "NaN", "-NaN", "-inf", "inf"}) {
    for (size_t at = text.find(": " + bad); at != std::string::npos; at = text.find(": " + bad, at))
      text.replace(at, bad.size() + 2, ": null");
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cmerl_bench_report: error: %s: %s\n", argv[1], e.what());
    return 2;
  }
  const std::filesystem::path out = argv[2];
  std::filesystem::create_directories(out);

  double peak = 0.0, bandwidth = 0.0;  // flop/s, byte/s
  std::vector<Row> rows;
  for (const auto& b : j.at("benchmarks")) {
    if (b.value("run_type", "iteration") != "iteration" || b.contains("error_occurred")) continue;
    Row r;
    r.name = b.at("name").get<std::string>();
    r.family = r.name.substr(0, r.name.find('/'));
    r.label = b.value("label", "");
    const auto slash = r.name.find('/');
    if (slash != std::string::npos && std::isdigit(static_cast<unsigned char>(r.name[slash + 1])))
      r.n = std::stoi(r.name.substr(slash + 1));
    r.seconds = Seconds(b);
    r.flops = b.contains("flops") && b["flops"].is_number() ? b["flops"].get<double>() : 0.0;
    r.bytes = b.contains("bytes") && b["bytes"].is_number() ? b["bytes"].get<double>() : 0.0;
    if (r.family == "BM_Gemm") peak = std::max(peak, r.flops / r.seconds);
    if (r.family == "BM_Stream") bandwidth = std::max(bandwidth, r.bytes / r.seconds);
    rows.push_back(r);
  }
  if (peak <= 0.0 || bandwidth <= 0.0) {
    std::fprintf(stderr, "cmerl_bench_report: error: no BM_Gemm / BM_Stream results in %s\n", argv[1]);
    return 2;
  }

  std::ostringstream html;
  html << "<!doctype html><html><head><meta charset=\"utf-8\"><title>cmerl benchmarks</title>"
          "<style>body{font-family:sans-serif;margin:2em}td,th{padding:2px 8px;text-align:right}"
          "th{background:#eee}td:first-child,td:nth-child(2){text-align:left}</style></head><body>"
       << "<h1>cmerl benchmarks</h1><p>Host " << j["context"].value("host_name", "?") << ", "
       << j["context"].value("num_cpus", 0) << " CPUs, " << j["context"].value("date", "")
       << ". Floors from this run: peak " << Fmt("%.1f", peak / 1e9)
       << " GFLOP/s (best BM_Gemm), bandwidth " << Fmt("%.1f", bandwidth / 1e9)
       << " GB/s (best STREAM triad). floor = max(flops / peak, bytes / bandwidth); ratio = "
          "time / floor. The machine is shared: times are noisy.</p>";
  html << "<table><tr><th>benchmark</th><th>label</th><th>n</th><th>seconds</th>"
          "<th>floor s</th><th>ratio</th><th>bound by</th><th>GFLOP/s</th><th>ratio to nominal "
          "floor (230 GFLOP/s, 85 GB/s)</th></tr>";
  // Series for the figures: family → label → (n, seconds, floor).
  std::map<std::string, std::map<std::string, std::vector<std::array<double, 3>>>> series;
  for (const auto& r : rows) {
    const double fc = r.flops / peak, fm = r.bytes / bandwidth, floor = std::max(fc, fm);
    html << "<tr><td>" << r.family << "</td><td>" << r.label << "</td><td>" << r.n << "</td><td>"
         << Fmt("%.4g", r.seconds) << "</td><td>" << (floor > 0 ? Fmt("%.3g", floor) : "")
         << "</td><td>" << (floor > 0 ? Fmt("%.1f", r.seconds / floor) : "") << "</td><td>"
         << (floor > 0 ? (fc >= fm ? "flops" : "bytes") : "") << "</td><td>"
         << (r.flops > 0 ? Fmt("%.1f", r.flops / r.seconds / 1e9) : "") << "</td><td>"
         << (floor > 0 ? Fmt("%.1f", r.seconds / std::max(r.flops / 230e9, r.bytes / 85e9)) : "")
         << "</td></tr>\n";
    if (r.family != "BM_Gemm" && r.family != "BM_Stream" && r.n > 0)
      series[r.family][r.label].push_back({double(r.n), r.seconds, floor});
  }
  html << "</table>";

  for (const auto& [family, labels] : series) {
    const std::string stem = family.substr(3);
    std::ofstream dat(out / (stem + ".dat"));
    std::ostringstream plot;
    plot << "set terminal pngcairo size 800,500\nset output '" << (out / (stem + ".png")).string()
         << "'\nset logscale xy\nset xlabel 'n'\nset ylabel 'seconds'\nset key left top\n"
         << "set title '" << family << ": time (solid) and floor (dashed)'\nplot ";
    int index = 0;
    for (const auto& [label, points] : labels) {
      dat << "# " << label << "\n";
      for (const auto& p : points) dat << p[0] << " " << p[1] << " " << p[2] << "\n";
      dat << "\n\n";
      const std::string name = label.empty() ? family : label;
      plot << (index ? ", " : "") << "'" << (out / (stem + ".dat")).string() << "' index " << index
           << " using 1:2 with linespoints lc " << index + 1 << " title '" << name << "', '' index "
           << index << " using 1:($3 > 0 ? $3 : 1/0) with lines dt 2 lc " << index + 1
           << " notitle";
      ++index;
    }
    plot << "\n";
    dat.close();
    const auto script = out / (stem + ".gp");
    std::ofstream(script) << plot.str();
    if (std::system(("gnuplot '" + script.string() + "'").c_str()) != 0)
      std::fprintf(stderr, "cmerl_bench_report: warning: gnuplot failed on %s\n", script.c_str());
    html << "<h2>" << family << "</h2><img src=\"" << stem << ".png\">";
  }
  html << "</body></html>\n";
  std::ofstream(out / "index.html") << html.str();
  std::printf("peak %.1f GFLOP/s, bandwidth %.1f GB/s; wrote %s\n", peak / 1e9, bandwidth / 1e9,
              (out / "index.html").c_str());
  return 0;
}
