// `cmerl reproduce` end to end on a tiny experiment: the cache makes a rerun build nothing, and
// a run killed with SIGKILL part-way, then restarted, ends with the same results files as an
// uninterrupted one.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include "data/atomic_file.h"

namespace {

namespace fs = std::filesystem;

class Reproduce : public ::testing::Test {
 protected:
  void SetUp() override {
    // One directory per test: ctest runs these tests at the same time.
    dir_ = fs::temp_directory_path() /
           ("cmerl_reproduce_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "experiments");
    // Two runs × two seeds of two iterations: a few seconds in all.
    std::ofstream(dir_ / "experiments" / "tiny.yaml") << R"(id: tiny
title: "Tiny"
thesis_figure: "0"
caption: "a test experiment"
reference_return: 40
reference_grid_points: 51
base:
  mdp: {name: mountain_car, noise: true}
  kernel: {state_scaling: [1, 100], state_action_scaling: [1, 100, 0.04], state_bandwidth: 0.5}
  loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 3}
  planner: {evaluation: direct}
runs:
  - {name: ks, label: "KS", config: {algorithm: ks}}
  - {name: kbrl, label: "KBRL", config: {algorithm: kbrl}}
profiles:
  quick: {seeds: 2, iterations: 2}
)";
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Starts `cmerl reproduce` into dir_/name, logging to dir_/<log>.log; returns its pid.
  pid_t Start(const std::string& name, std::string log_name = "",
              const std::vector<std::string>& extra = {}) {
    if (log_name.empty()) log_name = name;
    const pid_t pid = fork();
    if (pid == 0) {
      setenv("CMERL_EXPERIMENTS", (dir_ / "experiments").c_str(), 1);
      setenv("OMP_NUM_THREADS", "1", 1);
      const std::string log = (dir_ / (log_name + ".log")).string();
      freopen(log.c_str(), "a", stdout);
      freopen(log.c_str(), "a", stderr);
      const std::string results = (dir_ / name / "results").string();
      const std::string reports = (dir_ / name / "reports").string();
      std::vector<std::string> args = {CMERL_BINARY, "reproduce", "--results", results,
                                       "--reports", reports};
      args.insert(args.end(), extra.begin(), extra.end());
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(CMERL_BINARY, argv.data());
      _exit(127);
    }
    return pid;
  }
  int Wait(pid_t pid) {
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  int CompletedRuns(const std::string& name) {
    int n = 0;
    std::error_code ec;
    for (const auto& e : fs::recursive_directory_iterator(dir_ / name / "results", ec))
      n += e.path().filename() == "node.key";
    return n;
  }
  // Kills a fresh start once `runs_done` runs are complete and `ms` more milliseconds passed.
  void KillAfter(const std::string& name, int runs_done, int ms) {
    const pid_t pid = Start(name);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (CompletedRuns(name) < runs_done && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::this_thread::sleep_for(std::chrono::milliseconds(ms));
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
  }
  std::string Log(const std::string& name) { return cmerl::ReadFileText(dir_ / (name + ".log")); }

  fs::path dir_;
};

TEST_F(Reproduce, KilledAndRestartedEqualsUninterruptedAndARerunIsCached) {
  ASSERT_EQ(Wait(Start("whole")), 0) << Log("whole");
  ASSERT_TRUE(fs::exists(dir_ / "whole" / "reports" / "index.html"));
  ASSERT_TRUE(fs::exists(dir_ / "whole" / "reports" / "tiny.png"));

  // Killed while the first run is computing, then as soon as one more run has finished (inside
  // the next). A tiny run takes tens of milliseconds once cmerl starts in a few (libtorch is
  // loaded only by a network), so the kills wait no longer than that.
  KillAfter("killed", 0, 30);
  const int after_first_kill = CompletedRuns("killed");
  KillAfter("killed", after_first_kill + 1, 0);
  EXPECT_LT(CompletedRuns("killed"), 4) << "the kill came too late to test anything";
  ASSERT_EQ(Wait(Start("killed")), 0) << Log("killed");

  for (const std::string run : {"ks", "kbrl"})
    for (const std::string seed : {"seed_1", "seed_2"}) {
      const fs::path a = dir_ / "whole" / "results" / "quick" / "tiny" / run / seed;
      const fs::path b = dir_ / "killed" / "results" / "quick" / "tiny" / run / seed;
      for (const std::string file : {"results.csv", "dataset.csv", "node.key"}) {
        ASSERT_TRUE(fs::exists(b / file)) << b / file;
        EXPECT_EQ(cmerl::ReadFileText(a / file), cmerl::ReadFileText(b / file)) << run << " " << seed << " " << file;
      }
      for (const auto& e : fs::directory_iterator(b))
        EXPECT_NE(e.path().extension(), ".tmp") << "a temporary file survived: " << e.path();
    }
  EXPECT_TRUE(fs::exists(dir_ / "killed" / "reports" / "index.html"));

  // Everything is cached now: nothing is built again.
  ASSERT_EQ(Wait(Start("whole", "rerun")), 0);
  EXPECT_NE(Log("rerun").find("reproduce: 0 nodes built, 9 cached"), std::string::npos)
      << Log("rerun");
}

// The grid layout (figures 4.3–4.7): runs drawn in the panels they name; a panel outside the
// grid is one line and nothing runs.
TEST_F(Reproduce, AGridLayoutDrawsItsPanelsAndAPanelOutsideIsOneLine) {
  const std::string experiment = R"(id: tiny
title: "Tiny grid"
thesis_figure: "0"
caption: "a test experiment"
reference_return: 40
reference_grid_points: 51
layout: grid
grid_rows: ["row A"]
grid_columns: ["left", "right"]
base:
  mdp: {name: mountain_car, noise: true}
  kernel: {state_scaling: [1, 100], state_action_scaling: [1, 100, 0.04], state_bandwidth: 0.5}
  loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 3}
  planner: {evaluation: direct}
runs:
  - {name: ks, label: "KS", panel: [0, 0], colour: 1, config: {algorithm: ks}}
  - {name: kbrl, label: "KBRL", panel: [0, PANEL], dashed: true, config: {algorithm: kbrl}}
profiles:
  quick: {seeds: 1, iterations: 1}
)";
  auto write = [&](const std::string& panel) {
    std::string text = experiment;
    text.replace(text.find("PANEL"), 5, panel);
    std::ofstream(dir_ / "experiments" / "tiny.yaml") << text;
  };
  write("1");
  ASSERT_EQ(Wait(Start("grid")), 0) << Log("grid");
  EXPECT_TRUE(fs::exists(dir_ / "grid" / "reports" / "tiny.png"));
  const std::string gp = cmerl::ReadFileText(dir_ / "grid" / "reports" / "data" / "tiny.gp");
  EXPECT_NE(gp.find("set multiplot layout 1,2"), std::string::npos) << gp;
  EXPECT_NE(gp.find("\"right, row A\""), std::string::npos) << gp;
  EXPECT_NE(gp.find("dt 2 title \"KBRL\""), std::string::npos) << gp;

  write("2");
  EXPECT_NE(Wait(Start("bad")), 0);
  const std::string log = Log("bad");
  EXPECT_NE(log.find("run kbrl: a grid layout needs"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir_ / "bad" / "results" / "quick" / "tiny"));
}

// same_as (chapter 7's comparisons): a run shared by two experiments is computed once, under
// the experiment that owns it, and both figures draw it; a reference to nothing is one line.
TEST_F(Reproduce, ASameAsRunIsComputedOnceAndDrawnInBothFigures) {
  std::ofstream(dir_ / "experiments" / "zcompare.yaml") << R"(id: zcompare
title: "Comparison"
thesis_figure: "0"
caption: "draws tiny's KS beside its own KBRL"
reference_return: 40
reference_grid_points: 51
base:
  mdp: {name: mountain_car, noise: true}
  kernel: {state_scaling: [1, 100], state_action_scaling: [1, 100, 0.04], state_bandwidth: 0.5}
  loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 3}
  planner: {evaluation: direct}
runs:
  - {name: shared_ks, label: "KS from tiny", same_as: tiny/ks}
  - {name: kbrl, label: "own KBRL", config: {algorithm: kbrl}}
profiles:
  quick: {seeds: 1, iterations: 2}
)";
  ASSERT_EQ(Wait(Start("shared")), 0) << Log("shared");
  // tiny: 2 runs × 2 seeds; zcompare: its own KBRL × 1 seed; the shared KS is not run again.
  EXPECT_EQ(CompletedRuns("shared"), 5);
  EXPECT_NE(Log("shared").find("5 runs, 0 cached, 5 to run"), std::string::npos) << Log("shared");
  const fs::path reports = dir_ / "shared" / "reports";
  EXPECT_TRUE(fs::exists(reports / "zcompare.png"));
  // The shared curve's aggregate is tiny's KS: both seeds, as tiny's profile says.
  EXPECT_EQ(cmerl::ReadFileText(reports / "data" / "zcompare_shared_ks.csv"),
            cmerl::ReadFileText(reports / "data" / "tiny_ks.csv"));
  const std::string json = cmerl::ReadFileText(dir_ / "shared" / "results" / "quick" /
                                               "zcompare" / "experiment.json");
  EXPECT_NE(json.find("\"results\": \"tiny/ks\""), std::string::npos) << json;
  EXPECT_NE(cmerl::ReadFileText(reports / "index.html").find("KS from tiny"), std::string::npos);

  std::string text = cmerl::ReadFileText(dir_ / "experiments" / "zcompare.yaml");
  text.replace(text.find("tiny/ks"), 7, "tiny/nope");
  std::ofstream(dir_ / "experiments" / "zcompare.yaml") << text;
  EXPECT_NE(Wait(Start("dangling")), 0);
  EXPECT_NE(Log("dangling").find("zcompare: run shared_ks: same_as tiny/nope does not exist"),
            std::string::npos)
      << Log("dangling");
  EXPECT_FALSE(fs::exists(dir_ / "dangling" / "results" / "quick"));
}

// --list-runs builds nothing; two --shard processes split the four runs between them, build
// nothing else, and a plain call afterwards finds every run cached and draws the report.
TEST_F(Reproduce, ShardsSplitTheRunsAndAPlainCallDrawsThem) {
  ASSERT_EQ(Wait(Start("sharded", "list", {"--list-runs"})), 0) << Log("list");
  const std::string list = Log("list");
  EXPECT_NE(list.find("pending tiny ks seed 1"), std::string::npos) << list;
  EXPECT_NE(list.find("pending tiny kbrl seed 2"), std::string::npos) << list;
  EXPECT_EQ(CompletedRuns("sharded"), 0);

  ASSERT_EQ(Wait(Start("sharded", "shard1", {"--shard", "1/2"})), 0) << Log("shard1");
  EXPECT_EQ(CompletedRuns("sharded"), 2);
  EXPECT_TRUE(fs::exists(dir_ / "sharded/results/quick/tiny/ks/seed_1/node.key"));
  EXPECT_TRUE(fs::exists(dir_ / "sharded/results/quick/tiny/kbrl/seed_1/node.key"));
  EXPECT_FALSE(fs::exists(dir_ / "sharded/reports/index.html"));
  ASSERT_EQ(Wait(Start("sharded", "shard2", {"--shard", "2/2"})), 0) << Log("shard2");
  EXPECT_EQ(CompletedRuns("sharded"), 4);

  ASSERT_EQ(Wait(Start("sharded", "draw")), 0) << Log("draw");
  EXPECT_NE(Log("draw").find("4 runs, 4 cached, 0 to run"), std::string::npos) << Log("draw");
  EXPECT_TRUE(fs::exists(dir_ / "sharded/reports/index.html"));

  EXPECT_NE(Wait(Start("sharded", "bad", {"--shard", "3/2"})), 0);
  EXPECT_NE(Log("bad").find("--shard I/N needs 1 <= I <= N"), std::string::npos) << Log("bad");
  EXPECT_NE(Wait(Start("sharded", "bad2", {"--shard", "1/0"})), 0);
  EXPECT_NE(Log("bad2").find("--shard takes I/N"), std::string::npos) << Log("bad2");
}

}  // namespace
