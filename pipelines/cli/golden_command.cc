// cmerl golden: the regression groups against their goldens, bit for bit where the build
// matches theirs, within the band everywhere.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "pipelines/cli/command.h"
#include "pipelines/golden/golden.h"

namespace cmerl::cli {

namespace {

// The golden runs are compared bit for bit, which needs one thread (OpenBLAS's LAPACK takes
// other paths per thread count) and OpenBLAS's kernels chosen by name, not by its CPU detection
// (pipelines/golden/golden.h). OpenBLAS reads both when it loads, so the command re-executes itself
// with them set when they are not.
void ReexecForGoldens(char** argv, const std::string& openblas_core) {
  auto is = [](const char* name, const std::string& want) {
    const char* v = std::getenv(name);
    return want.empty() ? v == nullptr : v && want == v;
  };
  const std::string core = openblas_core == "auto" ? "" : openblas_core;
  if (is("OMP_NUM_THREADS", "1") && is("OPENBLAS_NUM_THREADS", "1") &&
      is("OPENBLAS_CORETYPE", core))
    return;
  setenv("OMP_NUM_THREADS", "1", 1);
  setenv("OPENBLAS_NUM_THREADS", "1", 1);
  if (core.empty()) unsetenv("OPENBLAS_CORETYPE");
  else setenv("OPENBLAS_CORETYPE", core.c_str(), 1);
  execv("/proc/self/exe", argv);
  // OpenBLAS is loaded with the threads and kernels it chose: the bits would not be the goldens'.
  std::fprintf(stderr, "cmerl: error: could not re-execute single-threaded for the goldens\n");
  std::exit(2);
}

int Golden(const std::string& dir, const std::string& only, bool write) {
  GoldenSpec spec;
  std::string error;
  if (!LoadGoldenSpec(dir, &spec, &error)) return Fail(error);
  if (!only.empty()) {
    std::erase_if(spec.groups, [&](const GoldenGroup& g) { return g.name != only; });
    if (spec.groups.empty()) return Fail("no golden group '" + only + "' in " + dir + "/runs.yaml");
  }
  PinEigenCacheSizes();
  int failed = 0;
  for (const auto& group : spec.groups) {
    if (write) {
      if (!WriteGoldenGroup(dir, group, only.empty(), &error)) return Fail(error);
      std::printf("wrote %s/%s.csv (%zu seeds)\n", dir.c_str(), group.name.c_str(),
                  group.seeds.size());
      continue;
    }
    const GoldenCheck check = CheckGoldenGroup(dir, spec, group);
    failed += !check.Passed();
    std::fprintf(check.Passed() ? stdout : stderr, "%s%s", check.Passed() ? "" : "FAILED: ",
                 check.report.c_str());
  }
  return failed ? 1 : 0;
}

}  // namespace

void AddGoldenCommand(CLI::App& app, char** argv, Commands* commands) {
  struct GoldenOptions {
#if defined(__x86_64__)
    std::string openblas_core = "Haswell";  // OpenBLAS's AVX2 kernels, the goldens' (machine.json)
#else
    std::string openblas_core = "auto";
#endif
    std::string dir = GoldenDir(), only;
    bool write = false;
  };
  auto o = std::make_shared<GoldenOptions>();
  auto* golden = app.add_subcommand(
      "golden",
      "rerun the regression groups (MDP x algorithm, several seeds each) and compare them with "
      "their goldens: bit for bit where the build and libraries match the goldens' (any x86-64 "
      "CPU with AVX2), and the seed-mean returns within their band everywhere (exit 1: either "
      "failed)");
  golden->add_option("--dir", o->dir, "goldens (runs.yaml, <group>.csv, machine.json)")
      ->capture_default_str();
  golden->add_option("--only", o->only, "one group, e.g. mountain_car_ks");
  golden->add_flag("--write", o->write, "regenerate the goldens instead (make golden)");
  golden->add_option("--openblas-core", o->openblas_core,
                     "OpenBLAS kernels to run with (OPENBLAS_CORETYPE); 'auto' lets OpenBLAS pick "
                     "per CPU: the bits then differ and only the band compares")
      ->capture_default_str();
  commands->push_back({golden, [o, argv] {
                         ReexecForGoldens(argv, o->openblas_core);
                         return Golden(o->dir, o->only, o->write);
                       }});
}

}  // namespace cmerl::cli
