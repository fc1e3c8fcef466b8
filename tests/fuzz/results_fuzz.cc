// One seed's results as the store keeps them (results.csv, timings.csv and manifest.json,
// separated by lines "%%"), read by `cmerl claims` and `cmerl report`: every statistic a claim
// can name is computed from them, and is finite or absent.
#include <cmath>

#include "reports/claims.h"
#include "reports/csv_table.h"
#include "tests/fuzz/fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cmerl;
  const auto files = fuzz::Sections({reinterpret_cast<const char*>(data), size}, 3);
  const auto profile = fuzz::FreshScratch() / "paper";
  const auto seed = profile / "fig" / "run" / "seed_1";
  fuzz::WriteFile(seed / "results.csv", files[0]);
  fuzz::WriteFile(seed / "timings.csv", files[1]);
  fuzz::WriteFile(seed / "manifest.json", files[2]);
  for (const char* statistic : {"final_return", "mean_return", "samples_to_line", "support_size",
                                "seconds_per_iteration", "exponent"}) {
    ClaimSpec claim;
    claim.id = "fuzz";
    claim.statistic = statistic;
    claim.budget = 1000;
    claim.stage = "model_seconds";
    claim.line = 40.0;
    std::map<int, double> values;
    std::vector<std::string> versions;
    fuzz::Outcome([&](std::string* error) {
      return RunStatistic({profile.string()}, claim, "fig/run", &values, &versions, error);
    });
    for (const auto& [s, v] : values)
      if (!std::isfinite(v)) fuzz::Crash(std::string("a non-finite ") + statistic);
  }
  CsvTable table;
  fuzz::Outcome([&](std::string* error) {
    return CsvTable::Parse(std::string(files[0]), "results.csv", &table, error);
  });
  return 0;
}
