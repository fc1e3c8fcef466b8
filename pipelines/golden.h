#pragma once
// The regression on reported returns (issue: CI must catch any change in the returns the
// project reports). data/reference/golden/runs.yaml defines a small fixed-seed set of runs
// (MDP × algorithm × seed); <name>.csv beside it holds each run's results.csv as it was when
// the goldens were last made, and machine.json the instruction set they were made on.
//
// The runs are bit-deterministic for one build on one instruction set with one thread (every
// random draw comes from the run's seeded engine; OpenBLAS and -march=native code differ
// between instruction sets, and OpenBLAS's LAPACK between thread counts), so a check compares
// every iteration's samples and return as printed (12 significant digits): any change fails.
// On a machine whose instruction set differs from machine.json the comparison would test the
// CPU, not the code: CheckGolden reports that as kOtherMachine instead.
#include <string>
#include <vector>

#include "pipelines/config.h"

namespace cmerl {

std::string GoldenDir();  // the source tree's data/reference/golden

struct GoldenRun {
  std::string name;  // "<mdp>_<algorithm>_seed<s>", also the file name
  RunConfig config;
};
bool LoadGoldenRuns(const std::string& dir, std::vector<GoldenRun>* runs, std::string* error);

// The CPU's vendor, model and numerics-relevant ISA flags, e.g. "GenuineIntel | ... | avx2 fma".
std::string InstructionSet();

// Runs one golden run and writes dir/<name>.csv (and dir/machine.json).
bool WriteGolden(const std::string& dir, const GoldenRun& run, std::string* error);

enum class GoldenCheck { kSame, kDifferent, kOtherMachine };
// Runs one golden run and compares it with dir/<name>.csv; `report` says what differs.
GoldenCheck CheckGolden(const std::string& dir, const GoldenRun& run, std::string* report);

}  // namespace cmerl
