#include "pipelines/run/run_checkpoint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "data/atomic_file.h"

namespace cmerl {
namespace {

RunCheckpoint Example() {
  RunCheckpoint c;
  c.key = "source config";
  Rng rng(11);
  c.data = Dataset(2);
  for (int k = 1; k <= 3; ++k) {
    c.engines_before_update.push_back(rng);
    IterationRecord r;
    r.iteration = k;
    r.samples = 4 * k;
    r.mean_return = 1.0 / 3.0 + k;  // not exact in decimal: must come back bit for bit
    r.fit.bandwidth = std::nextafter(0.2, 1.0);
    r.plan.weights.mass_p10 = -0.0;
    c.iterations.push_back(r);
    for (int i = 0; i < 4; ++i) {
      const State s = State::Random(2), next = State::Random(2);
      c.data.Append(s, i % 3, Uniform(rng, -1, 1), next);
    }
  }
  c.engine_after = rng;
  return c;
}

std::string PathFor(const std::string& name) { return ::testing::TempDir() + name; }

TEST(RunCheckpoint, SaveThenLoadRestoresEveryBit) {
  const RunCheckpoint c = Example();
  const std::string path = PathFor("checkpoint_roundtrip.bin");
  std::string error;
  ASSERT_TRUE(SaveRunCheckpoint(path, c, &error)) << error;
  RunCheckpoint back;
  ASSERT_EQ(LoadRunCheckpoint(path, c.key, &back, &error), CheckpointLoad::kLoaded) << error;
  ASSERT_EQ(back.iterations.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(std::memcmp(&back.iterations[k], &c.iterations[k], sizeof(IterationRecord)), 0);
    EXPECT_EQ(back.engines_before_update[k], c.engines_before_update[k]);
  }
  EXPECT_EQ(back.engine_after, c.engine_after);
  ASSERT_EQ(back.data.size(), 12);
  for (int i = 0; i < 12; ++i) {
    EXPECT_EQ(back.data.state(i), c.data.state(i));
    EXPECT_EQ(back.data.actions()[i], c.data.actions()[i]);
    EXPECT_EQ(back.data.rewards()[i], c.data.rewards()[i]);
    EXPECT_EQ(back.data.next_state(i), c.data.next_state(i));
  }
  std::filesystem::remove(path);
}

TEST(RunCheckpoint, AbsentOtherKeyAndDamagedAreToldApart) {
  const std::string path = PathFor("checkpoint_cases.bin");
  std::filesystem::remove(path);
  RunCheckpoint back;
  std::string error;
  EXPECT_EQ(LoadRunCheckpoint(path, "k", &back, &error), CheckpointLoad::kAbsent);
  const RunCheckpoint c = Example();
  ASSERT_TRUE(SaveRunCheckpoint(path, c, &error)) << error;
  EXPECT_EQ(LoadRunCheckpoint(path, "another build", &back, &error), CheckpointLoad::kOtherKey);
  EXPECT_TRUE(error.empty());
  // Cut short by a byte (a disk that lost the tail), and with a byte after its end.
  const std::string bytes = ReadFileText(path);
  for (const std::string& damaged : {bytes.substr(0, bytes.size() - 1), bytes + "x"}) {
    std::ofstream(path, std::ios::binary) << damaged;
    error.clear();
    EXPECT_EQ(LoadRunCheckpoint(path, c.key, &back, &error), CheckpointLoad::kUnreadable);
    EXPECT_NE(error.find(path), std::string::npos) << error;
    EXPECT_NE(error.find("delete it"), std::string::npos) << error;
  }
  std::ofstream(path, std::ios::binary) << "not a checkpoint at all";
  EXPECT_EQ(LoadRunCheckpoint(path, c.key, &back, &error), CheckpointLoad::kUnreadable);
  std::filesystem::remove(path);
}

// A file whose counts promise more than it holds, or whose contents the resume could not use
// (an iteration's samples beyond the transitions, a non-finite number, a negative action), is
// unreadable before anything is allocated or replayed.
TEST(RunCheckpoint, InconsistentContentsAreUnreadable) {
  const std::string path = PathFor("checkpoint_inconsistent.bin");
  std::string error;
  const auto unreadable = [&](const RunCheckpoint& c) {
    EXPECT_TRUE(SaveRunCheckpoint(path, c, &error)) << error;
    RunCheckpoint back;
    return LoadRunCheckpoint(path, c.key, &back, &error) == CheckpointLoad::kUnreadable;
  };
  RunCheckpoint c = Example();
  c.iterations[2].samples = 13;  // 12 transitions
  EXPECT_TRUE(unreadable(c));
  c = Example();
  c.iterations[1].samples = 2;  // fewer than the iteration before
  EXPECT_TRUE(unreadable(c));
  c = Example();
  State s = State::Zero(2);
  c.data.Append(s, 0, std::nan(""), s);
  EXPECT_TRUE(unreadable(c));
  c = Example();
  c.data.Append(s, -1, 0.0, s);
  EXPECT_TRUE(unreadable(c));
  // The iteration count overwritten with 2^40: refused, not allocated.
  ASSERT_TRUE(SaveRunCheckpoint(path, Example(), &error)) << error;
  std::string bytes = ReadFileText(path);
  const std::uint64_t huge = std::uint64_t{1} << 40;
  const std::size_t at = 8 + std::strlen("cmerl-checkpoint 1\n") + 8 + Example().key.size();
  std::memcpy(bytes.data() + at, &huge, sizeof huge);
  std::ofstream(path, std::ios::binary) << bytes;
  RunCheckpoint back;
  EXPECT_EQ(LoadRunCheckpoint(path, Example().key, &back, &error), CheckpointLoad::kUnreadable);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace cmerl
