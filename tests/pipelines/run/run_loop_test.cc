#include "pipelines/run/run_loop.h"

#include <gtest/gtest.h>

#include <cmath>

#include "data/dataset.h"

namespace cmerl {
namespace {

RunConfig Parse(const std::string& yaml) {
  RunConfig c;
  std::string error;
  EXPECT_TRUE(ParseRunConfig(YAML::Load(yaml), &c, &error)) << error;
  return c;
}

const char* kCartPoleKs = R"(
algorithm: ks
seed: 1
iterations: 8
mdp: {name: cart_pole, noise: true}
kernel: {state_scaling: [1, 0.25], state_action_scaling: [1, 0.25, 0.0001], state_bandwidth: 0.5}
model: {bandwidth: 0.136}
loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 20}
planner: {evaluation: direct}
)";

TEST(RunLoop, CollectsTwoTrajectoriesPerIterationAndRecordsEachIteration) {
  RunConfig c = Parse(kCartPoleKs);
  c.loop.iterations = 2;
  RunResult r;
  std::string error;
  int calls = 0;
  ASSERT_TRUE(RunExplorativePseudoPi(c, [&](const IterationRecord&) { ++calls; }, &r, &error))
      << error;
  ASSERT_EQ(r.iterations.size(), 2u);
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(r.iterations[0].samples, 200);
  EXPECT_EQ(r.iterations[1].samples, 400);
  EXPECT_EQ(r.iterations[1].support_size, 400);
  EXPECT_EQ(r.data.size(), 400);
  EXPECT_DOUBLE_EQ(r.iterations[1].fit.bandwidth, 0.136);
  EXPECT_LE(r.iterations[1].plan.max_residual, 1e-8);
}

// A learning test with a fixed seed and a margin. Baselines on this MDP (100 episodes each):
// the best constant action returns 26.3, uniformly random actions 24.3; the noise-free optimum
// is 52.7. KS at a bandwidth its CV picks on this task (0.136) averages 35.2 over iterations
// 6–8 (1200–1600 samples) with seed 1 (34.8, 35.7, 35.1); assert 31, clear of every baseline.
TEST(RunLoop, KernelSmoothingLearnsTheCartPoleSwingUp) {
  const RunConfig c = Parse(kCartPoleKs);
  RunResult r;
  std::string error;
  ASSERT_TRUE(RunExplorativePseudoPi(c, nullptr, &r, &error)) << error;
  for (const auto& it : r.iterations)
    std::printf("iteration %d  n=%d  return %.3f\n", it.iteration, it.samples, it.mean_return);
  const double last3 = (r.iterations[5].mean_return + r.iterations[6].mean_return +
                        r.iterations[7].mean_return) / 3.0;
  EXPECT_GE(last3, 31.0);
}

// Every example config parses, and one that starts from a dataset finds it (paths are relative
// to the repository root, where the README runs them): the offline cart-pole study's 4000
// KS-collected transitions, every state finite, every reward the cart-pole's (1 + cos θ)/2.
TEST(ExampleConfigs, ParseAndFindTheirData) {
  const std::string root = CMERL_SOURCE_DIR;
  for (const char* name : {"ks_mountain_car", "ks_cart_pole", "offline_cart_pole"}) {
    RunConfig c;
    std::string error;
    ASSERT_TRUE(LoadRunConfig(root + "/pipelines/experiments/examples/" + name + ".yaml", {}, &c,
                              &error))
        << name << ": " << error;
    if (c.initial_data.empty()) continue;
    Dataset d;
    ASSERT_TRUE(Dataset::Load(root + "/" + c.initial_data, 3, &d, &error)) << error;
    EXPECT_EQ(d.size(), 4000);
    EXPECT_EQ(d.state_dim(), 2);
    for (int i = 0; i < d.size(); ++i) {
      ASSERT_TRUE(d.state(i).allFinite() && d.next_state(i).allFinite());
      EXPECT_NEAR(d.rewards()[i], 0.5 * (1.0 + std::cos(d.state(i)[0])), 1e-12);
    }
  }
}

}  // namespace
}  // namespace cmerl
