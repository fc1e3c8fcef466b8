// The CI regression on reported returns (pipelines/golden/golden.h): each group of
// data/reference/golden/runs.yaml is rerun by `cmerl golden --only GROUP` (single-threaded, its
// OpenBLAS kernels named, in its own process). It passes when the seed-mean returns lie in their
// band and, where the build and libraries match the goldens' (any x86-64 CPU with AVX2), every
// row is bit-identical. Nothing is skipped: the band compares on every machine. The log is
// printed either way, so CI shows which layers compared.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "data/atomic_file.h"
#include "pipelines/golden/golden.h"

namespace cmerl {
namespace {

std::vector<std::string> GroupNames() {
  GoldenSpec spec;
  std::string error;
  if (!LoadGoldenSpec(GoldenDir(), &spec, &error)) return {"unreadable_runs_yaml"};
  std::vector<std::string> names;
  for (const auto& g : spec.groups) names.push_back(g.name);
  return names;
}

struct Outcome {
  int code = -1;
  std::string log;
};

Outcome Golden(const std::string& group) {
  const std::string out =
      (std::filesystem::temp_directory_path() / ("cmerl_golden_" + group + ".log")).string();
  const int status =
      std::system((std::string(CMERL_BINARY) + " golden --only " + group + " >" + out + " 2>&1").c_str());
  Outcome o{WIFEXITED(status) ? WEXITSTATUS(status) : -1, ReadFileText(out)};
  std::filesystem::remove(out);
  return o;
}

class GoldenRegression : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenRegression, ReturnsEqualTheGoldens) {
  const Outcome o = Golden(GetParam());
  std::cout << o.log;
  EXPECT_EQ(o.code, 0) << o.log;
  EXPECT_NE(o.log.find(": band: return"), std::string::npos) << o.log;
  EXPECT_EQ(o.log.find("OUTSIDE"), std::string::npos) << o.log;
  EXPECT_EQ(o.log.find("DIFFERENT"), std::string::npos) << o.log;
}

INSTANTIATE_TEST_SUITE_P(regression, GoldenRegression, ::testing::ValuesIn(GroupNames()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace cmerl
