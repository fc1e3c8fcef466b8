// A dataset CSV (`data: {initial: FILE}` of a run config). The first byte picks the number of
// actions (1–9); the rest is the file. A dataset that loads has finite numbers and actions in
// range, and saves and loads back to the same bytes.
#include <cmath>

#include "data/atomic_file.h"
#include "data/dataset.h"
#include "tests/fuzz/fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cmerl;
  if (size == 0) return 0;
  const int num_actions = 1 + data[0] % 9;
  const auto dir = fuzz::FreshScratch();
  fuzz::WriteFile(dir / "data.csv", {reinterpret_cast<const char*>(data) + 1, size - 1});
  Dataset d;
  if (!fuzz::Outcome([&](std::string* error) {
        return Dataset::Load((dir / "data.csv").string(), num_actions, &d, error);
      }))
    return 0;
  for (int i = 0; i < d.size(); ++i) {
    if (d.actions()[i] < 0 || d.actions()[i] >= num_actions) fuzz::Crash("an action out of range");
    if (!std::isfinite(d.rewards()[i]) || !d.state(i).allFinite() || !d.next_state(i).allFinite())
      fuzz::Crash("a non-finite number accepted");
  }
  Dataset again;
  std::string error;
  if (!d.Save((dir / "again.csv").string(), &error) ||
      !Dataset::Load((dir / "again.csv").string(), num_actions, &again, &error))
    fuzz::Crash("a loaded dataset does not save and load: " + error);
  if (!again.Save((dir / "again2.csv").string(), &error)) fuzz::Crash(error);
  if (ReadFileText((dir / "again.csv").string()) != ReadFileText((dir / "again2.csv").string()))
    fuzz::Crash("save, load, save gives other bytes");
  return 0;
}
