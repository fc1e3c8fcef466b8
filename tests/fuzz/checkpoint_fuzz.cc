// A run's checkpoint file, read when a run resumes. A checkpoint that loads is one the resume
// can use as it is: samples that grow and stay within the transitions, finite numbers and
// actions that are indices.
#include <cmath>

#include "pipelines/run/run_checkpoint.h"
#include "tests/fuzz/fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cmerl;
  const auto path = fuzz::FreshScratch() / "checkpoint.bin";
  fuzz::WriteFile(path, {reinterpret_cast<const char*>(data), size});
  RunCheckpoint c;
  CheckpointLoad load = CheckpointLoad::kAbsent;
  fuzz::Outcome([&](std::string* error) {
    load = LoadRunCheckpoint(path.string(), "fuzz", &c, error);
    return load != CheckpointLoad::kUnreadable;
  });
  if (load != CheckpointLoad::kLoaded) return 0;
  if (c.engines_before_update.size() != c.iterations.size()) fuzz::Crash("engines per iteration");
  int previous = 0;
  for (const auto& it : c.iterations) {
    if (it.samples < previous || it.samples > c.data.size())
      fuzz::Crash("an iteration's samples outside the checkpoint's transitions");
    previous = it.samples;
  }
  for (int i = 0; i < c.data.size(); ++i)
    if (c.data.actions()[i] < 0 || !std::isfinite(c.data.rewards()[i]) ||
        !c.data.state(i).allFinite() || !c.data.next_state(i).allFinite())
      fuzz::Crash("a transition with a negative action or a non-finite number");
  return 0;
}
