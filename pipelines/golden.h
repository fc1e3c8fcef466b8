#pragma once
// The regression on reported returns, in two layers that hold wherever `make test` runs.
// data/reference/golden/runs.yaml defines groups (MDP × algorithm), each run for seeds 1..N;
// beside it, per group, <group>.csv (the seeds' results.csv rows as made) and <group>.band.json
// (the band of its seed-mean returns), and machine.json (what the bits depend on).
//
// Layer 1, bit-exact. A run is a pure function of its config and seed, and its bits depend on
// the build and the numerical libraries only, not on the CPU, once (a) the code is compiled for
// a portable target (x86-64-v3, CMakeLists.txt's CMERL_ARCH), (b) OpenBLAS is told which kernels
// to use (OPENBLAS_CORETYPE=Haswell: its own detection picks per CPU), (c) Eigen's product
// blocking uses fixed cache sizes (it reads them from CPUID otherwise) and (d) one thread runs.
// `cmerl golden` sets all four, so every column of every row must equal the golden's text (12
// significant digits) on any x86-64 CPU with AVX2 and FMA, Intel or AMD. Where the build or the
// libraries differ from machine.json (another compiler, glibc, OpenBLAS, Eigen, -march), bits
// would move for reasons other than the code: that layer then says why it did not compare.
//
// Layer 2, the band, always compared. At each checkpoint iteration the mean over the N seeds of
// the return must lie within band_width standard errors (sd over seeds / √N, recorded when the
// goldens were made) of the golden mean. It sees changes that move returns by more than the
// band (a lost contraction, a myopic planner), not rounding-sized ones.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipelines/config.h"

namespace cmerl {

std::string GoldenDir();  // the source tree's data/reference/golden

struct GoldenGroup {
  std::string name;              // "<mdp>_<algorithm>", also the files' stem
  std::vector<RunConfig> seeds;  // seeds 1..N, in order
};

struct GoldenSpec {
  std::vector<GoldenGroup> groups;
  std::vector<int> checkpoints;  // iterations whose seed-mean return the band holds
  double band_width = 5.0;       // half-width of the band, in standard errors of the mean
};
bool LoadGoldenSpec(const std::string& dir, GoldenSpec* spec, std::string* error);

// What a run's bits depend on besides the code: compiler, -march, Eigen, glibc, OpenBLAS and
// the kernels it chose, threads; and, for the reader only, the CPU.
nlohmann::ordered_json NumericsFingerprint();
// "" when `recorded` and `now` agree on everything but the CPU; else what differs.
std::string FingerprintMismatch(const nlohmann::json& recorded, const nlohmann::json& now);

// Pins Eigen's cache sizes (its GEMM blocking, hence summation order, follows them).
void PinEigenCacheSizes();

// Runs every seed of `group` and writes <group>.csv, <group>.band.json and machine.json.
bool WriteGoldenGroup(const std::string& dir, const GoldenSpec& spec, const GoldenGroup& group,
                      std::string* error);

struct GoldenCheck {
  bool bit_exact_compared = false;
  bool bit_exact_same = false;
  bool band_ok = false;
  std::string report;  // a line per layer
  bool Passed() const { return band_ok && (!bit_exact_compared || bit_exact_same); }
};
// Runs every seed of `group` and compares it with its goldens, both layers.
GoldenCheck CheckGoldenGroup(const std::string& dir, const GoldenSpec& spec,
                             const GoldenGroup& group);

}  // namespace cmerl
