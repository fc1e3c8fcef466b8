// The run config and its `--set` overrides, as `cmerl run --config FILE --set K=V…` reads them.
// Input: the YAML file, then (after a line "%%") one override per line.
// A config that loads and validates must give back, from its canonical YAML (the manifest's
// copy), the same config hash: the manifest reproduces the run.
#include <sstream>

#include "pipelines/run/config.h"
#include "pipelines/run/run_loop.h"
#include "tests/fuzz/fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cmerl;
  const auto parts = fuzz::Sections({reinterpret_cast<const char*>(data), size}, 2);
  const auto path = fuzz::FreshScratch() / "config.yaml";
  fuzz::WriteFile(path, parts[0]);
  std::vector<std::string> overrides;
  std::istringstream lines{std::string(parts[1])};
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) overrides.push_back(line);
  RunConfig config;
  const bool ok = fuzz::Outcome([&](std::string* error) {
    return LoadRunConfig(path.string(), overrides, &config, error) &&
           ValidateRunConfig(config, error);
  });
  if (!ok) return 0;
  fuzz::WriteFile(path, config.canonical_yaml);
  RunConfig again;
  const bool reloaded = fuzz::Outcome(
      [&](std::string* error) { return LoadRunConfig(path.string(), {}, &again, error); });
  if (!reloaded) fuzz::Crash("the canonical YAML of an accepted config does not load");
  if (again.hash != config.hash)
    fuzz::Crash("the canonical YAML loads with another hash: " + config.canonical_yaml);
  return 0;
}
