#include "pipelines/reproduce/dag.h"

#include <dlfcn.h>
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>

namespace cmerl {
namespace {

namespace fs = std::filesystem;

// A diamond a → {b, c} → d and a lone e; each node writes one output file and counts builds.
class DagTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // One directory per test: ctest runs the tests of this file in parallel processes.
    dir_ = fs::temp_directory_path() /
           ("cmerl_dag_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::vector<DagNode> Graph(const std::map<std::string, std::string>& material = {}) {
    const std::vector<std::pair<std::string, std::vector<int>>> shape = {
        {"a", {}}, {"b", {0}}, {"c", {0}}, {"d", {1, 2}}, {"e", {}}};
    std::vector<DagNode> nodes;
    for (const auto& [name, inputs] : shape) {
      DagNode n;
      n.name = name;
      n.inputs = inputs;
      auto m = material.find(name);
      n.key_material = m == material.end() ? "v1" : m->second;
      n.stamp = (dir_ / (name + ".key")).string();
      n.outputs = {(dir_ / (name + ".out")).string()};
      const std::string out = n.outputs[0], nm = name;
      n.build = [this, out, nm](std::string*, std::string* error) {
        {
          std::lock_guard<std::mutex> lock(mu_);  // jobs = 2 builds from two threads
          ++builds_[nm];
        }
        if (fail_ == nm) {
          *error = "fails on purpose";
          return false;
        }
        std::ofstream(out) << nm;
        return true;
      };
      nodes.push_back(std::move(n));
    }
    return nodes;
  }

  DagStats Run(std::vector<DagNode> nodes, int jobs = 1, bool expect_ok = true) {
    DagOptions options;
    options.jobs = jobs;
    DagStats stats;
    std::string error;
    EXPECT_EQ(RunDag(&nodes, options, nullptr, &stats, &error), expect_ok) << error;
    return stats;
  }

  fs::path dir_;
  std::mutex mu_;
  std::map<std::string, int> builds_;
  std::string fail_;
};

TEST_F(DagTest, BuildsEverythingOnceThenNothing) {
  DagStats s = Run(Graph(), 2);
  EXPECT_EQ(s.built, 5);
  for (const auto& [name, n] : builds_) EXPECT_EQ(n, 1) << name;
  s = Run(Graph(), 2);
  EXPECT_EQ(s.built, 0);
  EXPECT_EQ(s.cached, 5);
}

// The jobs are threads of one process, and OpenBLAS's thread count is the process's: each job
// gets its share of the cores for BLAS as for OpenMP (with two 2-thread BLAS calls at once on
// 2 cores a grid spent a quarter of its samples spinning), and the count is restored after.
TEST_F(DagTest, EachJobGetsItsShareOfTheBlasThreads) {
  auto blas_threads = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  ASSERT_NE(blas_threads, nullptr) << "the build links OpenBLAS";
  const int before = blas_threads(), share = std::max(1, omp_get_max_threads() / 2);
  std::vector<DagNode> nodes = Graph();
  std::vector<std::pair<int, int>> seen;  // (BLAS, OpenMP) threads inside each build
  for (DagNode& n : nodes)
    n.build = [&](std::string*, std::string*) {
      std::lock_guard<std::mutex> lock(mu_);
      seen.emplace_back(blas_threads(), omp_get_max_threads());
      return true;
    };
  Run(std::move(nodes), 2);
  ASSERT_EQ(seen.size(), 5u);
  for (const auto& [blas, omp] : seen) {
    EXPECT_EQ(blas, share);
    EXPECT_EQ(omp, share);
  }
  EXPECT_EQ(blas_threads(), before);
}

TEST_F(DagTest, AChangedNodeRebuildsItsReadersOnly) {
  Run(Graph());
  builds_.clear();
  const DagStats s = Run(Graph({{"b", "v2"}}));
  EXPECT_EQ(s.built, 2);  // b and d
  EXPECT_EQ(builds_["b"], 1);
  EXPECT_EQ(builds_["d"], 1);
  EXPECT_EQ(builds_.count("a") + builds_.count("c") + builds_.count("e"), 0u);
}

TEST_F(DagTest, AMissingOutputIsRebuilt) {
  Run(Graph());
  builds_.clear();
  fs::remove(dir_ / "c.out");
  EXPECT_EQ(Run(Graph()).built, 1);
  EXPECT_EQ(builds_["c"], 1);
}

TEST_F(DagTest, AFailureLeavesNoStampSkipsItsReadersAndIsRetriedNextTime) {
  fail_ = "b";
  const DagStats s = Run(Graph(), 2, /*expect_ok=*/false);
  EXPECT_EQ(s.failed, 1);
  EXPECT_EQ(s.skipped, 1);  // d
  EXPECT_EQ(builds_.count("d"), 0u);
  EXPECT_EQ(builds_["c"], 1);  // the others still build
  EXPECT_EQ(builds_["e"], 1);
  EXPECT_FALSE(fs::exists(dir_ / "b.key"));
  fail_.clear();
  builds_.clear();
  EXPECT_EQ(Run(Graph()).built, 2);  // b, then d
  EXPECT_EQ(builds_["b"], 1);
  EXPECT_EQ(builds_["d"], 1);
}

TEST_F(DagTest, InputsAreBuiltBeforeTheirReaders) {
  std::vector<DagNode> nodes = Graph();
  std::mutex mu;
  int order = 0;
  std::map<std::string, int> when;
  for (auto& n : nodes) {
    auto build = n.build;
    const std::string name = n.name;
    n.build = [build, name, &mu, &order, &when](std::string* s, std::string* e) {
      {
        std::lock_guard<std::mutex> lock(mu);
        when[name] = order++;
      }
      return build(s, e);
    };
  }
  Run(nodes, 2);
  EXPECT_LT(when["a"], when["b"]);
  EXPECT_LT(when["a"], when["c"]);
  EXPECT_LT(when["b"], when["d"]);
  EXPECT_LT(when["c"], when["d"]);
}

TEST_F(DagTest, AnInputAfterItsReaderIsAnError) {
  std::vector<DagNode> nodes = Graph();
  nodes[0].inputs = {3};
  DagStats stats;
  std::string error;
  EXPECT_FALSE(RunDag(&nodes, {}, nullptr, &stats, &error));
  EXPECT_NE(error.find("not before it"), std::string::npos) << error;
}

}  // namespace
}  // namespace cmerl
