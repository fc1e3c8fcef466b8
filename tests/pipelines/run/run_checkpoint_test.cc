#include "pipelines/run/run_checkpoint.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace cmerl
