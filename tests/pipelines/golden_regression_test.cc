// The CI regression on reported returns: each fixed-seed run of data/reference/golden/runs.yaml
// is rerun by `cmerl golden --only NAME` (single-threaded, in its own process) and must print
// the same samples and return, to 12 significant digits, at every iteration as its golden CSV.
// Goldens made on another instruction set are not compared (the command exits 3): the test
// skips, saying so. `make golden` regenerates them (README: when that is right).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>

#include "data/atomic_file.h"
#include "pipelines/golden.h"

namespace cmerl {
namespace {

std::vector<std::string> GoldenNames() {
  std::vector<GoldenRun> runs;
  std::string error;
  std::vector<std::string> names;
  if (!LoadGoldenRuns(GoldenDir(), &runs, &error)) return {"unreadable_runs_yaml"};
  for (const auto& r : runs) names.push_back(r.name);
  return names;
}

class GoldenRegression : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenRegression, ReturnsEqualTheGoldens) {
  const std::string out = (std::filesystem::temp_directory_path() /
                           ("cmerl_golden_" + GetParam() + ".log")).string();
  const std::string cmd = std::string(CMERL_BINARY) + " golden --only " + GetParam() + " >" +
                          out + " 2>&1";
  const int status = std::system(cmd.c_str());
  const std::string log = cmerl::ReadFileText(out);
  std::filesystem::remove(out);
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code == 3) GTEST_SKIP() << log;
  EXPECT_EQ(code, 0) << log;
  EXPECT_NE(log.find("returns identical"), std::string::npos) << log;
}

INSTANTIATE_TEST_SUITE_P(regression, GoldenRegression, ::testing::ValuesIn(GoldenNames()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace cmerl
