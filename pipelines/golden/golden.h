#pragma once
// The regression on reported returns, in two layers that hold wherever `make test` runs.
// data/reference/golden/runs.yaml defines groups (MDP × algorithm), each run for seeds 1..N;
// beside it, per group, <group>.csv (the seeds' results.csv rows as made) and machine.json
// (what the bits depend on).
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
// Layer 2, the band, always compared. Per seed, each band statistic is averaged over the run's
// iterations: the return, the contracted weights' median mass Σα (the pseudo-MDP's effective
// discount), the planner's sweeps (its solver's work, growing with the horizon) and the mean
// planned value (the solution's scale, whatever solver found it). The seed mean of each must lie
// within the band around the golden's seed mean, both computed from the CSV rows: half-width
// t_{1−α/2, N−1} · √2 · sd/√N (sd over the golden's N seeds with N − 1), the two-sided 1 − α
// interval of the difference of two independent N-seed means, with α = 1e-4 per statistic, at
// least 1e-9 (KS's mass is exactly 1). Where bits differ each seed's trajectory diverges, yet
// its seed mean stays a draw of the same statistic, so a sound build fails the band with
// probability α per statistic. It sees changes that move a statistic by more than the band (a
// lost contraction, a myopic planner), not rounding-sized ones.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipelines/run/config.h"

namespace cmerl {

std::string GoldenDir();  // the data root's data/reference/golden (pipelines/run/data_root.h)

struct GoldenGroup {
  std::string name;              // "<mdp>_<algorithm>", also the files' stem
  std::vector<RunConfig> seeds;  // seeds 1..N, in order
};

struct GoldenSpec {
  std::vector<GoldenGroup> groups;
  std::vector<std::string> band_statistics = {"return", "mass_median", "sweeps",
                                              "value_mean"};  // columns
  double band_alpha = 1e-4;  // a sound build falls outside the band with this probability
};
bool LoadGoldenSpec(const std::string& dir, GoldenSpec* spec, std::string* error);

// What a run's bits depend on besides the code: compiler, -march, Eigen, glibc, OpenBLAS and
// the kernels it chose, the threads OpenMP and OpenBLAS run with; and, for the reader only, the
// CPU.
nlohmann::ordered_json NumericsFingerprint();
// "" when `recorded` and `now` agree on everything but the CPU; else what differs.
std::string FingerprintMismatch(const nlohmann::json& recorded, const nlohmann::json& now);

// Pins Eigen's cache sizes (its GEMM blocking, hence summation order, follows them).
void PinEigenCacheSizes();

// Runs every seed of `group` and writes <group>.csv and machine.json.
// Refuses a single group (all_groups false) when the build's fingerprint differs from
// machine.json, which the other groups' CSVs were made with.
bool WriteGoldenGroup(const std::string& dir, const GoldenGroup& group, bool all_groups,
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
