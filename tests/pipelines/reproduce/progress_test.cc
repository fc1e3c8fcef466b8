#include "pipelines/reproduce/progress.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace cmerl {
namespace {

std::string Contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string text;
  for (int c; (c = std::fgetc(f)) != EOF;) text += static_cast<char>(c);
  return text;
}

// Piped to a log, each update is a line of its own (a run's iterations), and each finished
// node one more; no terminal control codes.
TEST(ProgressDisplay, ALogGetsALinePerUpdateAndPerFinishedRun) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  ProgressDisplay p(2, false, f);
  p.Started("fig3_1 ks seed 1");
  p.Update("fig3_1 ks seed 1", "iteration 1/10 return 3.5");
  p.Update("fig3_1 ks seed 1", "iteration 2/10 return 7.25");
  p.Finished("fig3_1 ks seed 1", true, true, "final return 7.25");
  p.Done();
  const std::string text = Contents(f);
  std::fclose(f);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3) << text;
  EXPECT_NE(text.find("[0/2 runs] elapsed 0s fig3_1 ks seed 1 iteration 2/10 return 7.25\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("[1/2 runs]"), std::string::npos) << text;
  EXPECT_NE(text.find("final return 7.25\n"), std::string::npos) << text;
  EXPECT_EQ(text.find('\033'), std::string::npos) << text;
}

}  // namespace
}  // namespace cmerl
