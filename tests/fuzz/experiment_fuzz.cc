// An experiment file, as `cmerl reproduce` reads it from pipelines/experiments/thesis/.
// An experiment that loads must give, for every run and profile, a run config that parses: the
// reproduce command builds exactly these.
#include "pipelines/reproduce/experiment.h"
#include "pipelines/run/config.h"
#include "tests/fuzz/fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cmerl;
  const auto dir = fuzz::FreshScratch();
  fuzz::WriteFile(dir / "thesis" / "fuzzed.yaml", {reinterpret_cast<const char*>(data), size});
  std::vector<Experiment> experiments;
  if (!fuzz::Outcome([&](std::string* error) {
        return LoadExperiments(dir.string(), &experiments, error);
      }))
    return 0;
  for (const auto& e : experiments)
    for (const auto& run : e.runs)
      for (const auto& [name, profile] : e.profiles) {
        const Profile& p = RunProfile(e, run, name);
        if (p.seeds < 1 || p.iterations < 1) fuzz::Crash("a profile without seeds or iterations");
        RunConfig config;
        fuzz::Outcome([&](std::string* error) {
          return ParseRunConfig(RunConfigNode(e, run, 1, p.iterations), &config, error);
        });
      }
  return 0;
}
