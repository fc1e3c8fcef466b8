// WriteFileAtomically under the case a shared results directory makes common: two processes
// writing the same file at once. Each write goes to its own temporary, so the file is always
// one writer's whole text, never a mix or a truncation, and no temporary survives.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "data/atomic_file.h"

namespace cmerl {
namespace {

namespace fs = std::filesystem;

TEST(AtomicFile, TwoProcessesWritingOneFileNeverInterleave) {
  const fs::path dir = fs::temp_directory_path() / "cmerl_atomic_file_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "experiment.json").string();
  const std::string a(200000, 'a'), b(100000, 'b');  // different lengths: a mix would show
  const pid_t child = fork();
  if (child == 0) {
    std::string error;
    for (int i = 0; i < 100; ++i)
      if (!WriteFileAtomically(path, b, &error)) _exit(1);
    _exit(0);
  }
  std::string error;
  int mixed = 0;
  for (int i = 0; i < 100; ++i) {
    ASSERT_TRUE(WriteFileAtomically(path, a, &error)) << error;
    const std::string now = ReadFileText(path);
    mixed += now != a && now != b;
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the child's write failed";
  EXPECT_EQ(mixed, 0);
  const std::string last = ReadFileText(path);
  EXPECT_TRUE(last == a || last == b);
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_NE(e.path().extension(), ".tmp") << "a temporary file survived: " << e.path();
  EXPECT_NE(TemporaryPathFor(path), TemporaryPathFor(path));  // never reused in a process
  fs::remove_all(dir);
}

}  // namespace
}  // namespace cmerl
