// `cmerl value-error` (pipelines/studies/diagnostics/value_error.h) against what it must give by construction.
#include "pipelines/studies/diagnostics/value_error.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "backends/base/params.h"
#include "backends/base/random.h"
#include "data/mdps/registry.h"
#include "data/rollout.h"

namespace cmerl {
namespace {

namespace fs = std::filesystem;

const std::string kData =
    std::string(CMERL_SOURCE_DIR) + "/data/reference/offline/cart_pole_ks_800.csv";

std::string WriteConfig(const std::string& name, const std::string& yaml) {
  const fs::path p = fs::temp_directory_path() / ("cmerl_value_error_" + name + ".yaml");
  std::ofstream(p) << yaml;
  return p.string();
}

// KS with σ_SA so narrow that each training (s, a)'s weights sit on its own s′ (the kernel to
// any other point underflows): α(s, a)ᵀv = v(s′). The plan is evaluated exactly and improved
// until stable, so v is greedy in itself, v(s′) = max_b Q̂(s′, b) = V̂(s′), and checked on its
// own training transitions every bias is 0 up to rounding. A row or action misaligned between
// α, the data and V̂ would leave biases of the size of v's spread (about 10 here), which the mean
// of |bias| sees even where signed errors cancel.
TEST(ValueError, OnItsOwnTransitionsANearestNeighbourModelHasNoBias) {
  const std::string config = WriteConfig(
      "nn", "algorithm: ks\nseed: 1\niterations: 1\nmdp: {name: cart_pole, noise: true}\n"
            "kernel: {state_scaling: [1, 0.25], state_action_scaling: [1, 0.25, 0.0001], "
            "state_bandwidth: 0.5}\nmodel: {bandwidth: 0.0005}\n"
            "loop: {horizon: 100, gamma: 0.99}\n"
            "planner: {evaluation: direct, improvements: 100}\n");
  ValueErrorReport r;
  std::string error;
  ASSERT_TRUE(MeasureValueError({config, {}, kData, 800, kData}, &r, &error)) << error;
  ASSERT_EQ(r.rows.size(), 3u);
  EXPECT_EQ(r.held_out, 800);
  EXPECT_EQ(r.rows[0].count, 800);
  EXPECT_EQ(r.rows[1].count + r.rows[2].count, 800);
  EXPECT_GT(r.rows[0].next_value_mean, 1.0);  // a plan with values worth comparing
  for (const ValueErrorRow& row : r.rows) {
    EXPECT_LT(row.bias_abs_mean, 1e-8) << row.subset;
    EXPECT_LT(std::abs(row.reward_error_mean), 1e-12) << row.subset;  // KS is given r
  }
}

// At a bandwidth that smooths (the quick profile's), held out on the rows after the first 600,
// the same numbers come out of the report's parts: all = the count-weighted greedy and other.
TEST(ValueError, TheSubsetsPartitionTheHeldOutTransitions) {
  const std::string config = WriteConfig(
      "smooth", "algorithm: ks\nseed: 1\niterations: 1\nmdp: {name: cart_pole, noise: true}\n"
                "kernel: {state_scaling: [1, 0.25], state_action_scaling: [1, 0.25, 0.0001], "
                "state_bandwidth: 0.5}\nmodel: {bandwidth: 0.136}\n"
                "loop: {horizon: 100, gamma: 0.99}\n");
  ValueErrorReport r;
  std::string error;
  ASSERT_TRUE(MeasureValueError({config, {}, kData, 600, ""}, &r, &error)) << error;
  EXPECT_EQ(r.held_out, 200);
  const ValueErrorRow &all = r.rows[0], &greedy = r.rows[1], &other = r.rows[2];
  EXPECT_EQ(greedy.count + other.count, 200);
  EXPECT_NEAR(all.bias_mean,
              (greedy.count * greedy.bias_mean + other.count * other.bias_mean) / 200.0, 1e-12);
  EXPECT_GT(all.bias_abs_mean, 0.0);
  // The TD error is (r − r̂) − γ·bias, and KS's r̂ is r.
  EXPECT_NEAR(all.td_mean, -0.99 * all.bias_mean, 1e-9);
}

// On the plan's own greedy episodes every action is the greedy one. With one decision per
// episode the start check is one step: V̂(s₁) − (r + γV̂(s′)) = Q̂(s₁, a₁) − r − γV̂(s′) = −δ₁, so
// the mean gap is minus the mean TD error of the same transitions (the tail's power of γ and
// the states it is taken at must be right for this to hold).
TEST(ValueError, RolloutsHoldOutThePlansOwnEpisodes) {
  const std::string config = WriteConfig(
      "rollouts", "algorithm: ks\nseed: 2\niterations: 1\nmdp: {name: cart_pole, noise: true}\n"
                  "kernel: {state_scaling: [1, 0.25], state_action_scaling: [1, 0.25, 0.0001], "
                  "state_bandwidth: 0.5}\nmodel: {bandwidth: 0.136}\n"
                  "loop: {horizon: 1, gamma: 0.99}\n");
  ValueErrorReport r;
  std::string error;
  ASSERT_TRUE(MeasureValueError({config, {}, kData, 800, "", 30}, &r, &error)) << error;
  EXPECT_EQ(r.start.episodes, 30);
  EXPECT_EQ(r.held_out, 30);
  EXPECT_EQ(r.rows[1].count, 30);  // greedy
  EXPECT_EQ(r.rows[2].count, 0);
  EXPECT_GT(r.start.start_value_mean, 1.0);
  EXPECT_NEAR(r.start.gap_mean, -r.rows[0].td_mean, 1e-9);
  // Over a whole horizon the start check stands beside the TD errors it sums.
  ASSERT_TRUE(MeasureValueError({config, {"loop.horizon=100"}, kData, 800, "", 5}, &r, &error))
      << error;
  EXPECT_EQ(r.held_out, 500);
  EXPECT_EQ(r.start.absorbed, 0);  // cart-pole has no absorbing state
  EXPECT_EQ(r.rows[2].count, 0);
  EXPECT_GT(r.start.tail_mean, 0.0);
}

// On the holding pattern a plan fitted on two random-action episodes crashes (`cmerl run`'s
// first 144 transitions gave a KS plan that crashed in 5 of 5 episodes, 299 steps). An episode
// ends before the horizon only in an absorbing state, so the episodes not counted as absorbed
// run all 100 steps, and every absorbed one at least one: the steps held out bound the count.
TEST(ValueError, CountsTheEpisodesThatEndAbsorbed) {
  std::string error;
  const auto mdp = MakeMdp("quad_holding", true, Params{}, &error);
  ASSERT_TRUE(mdp) << error;
  Rng rng(1);
  Dataset data(mdp->StateDim());
  const RewardGreedyPolicy any(*mdp);
  RolloutEpisodes(*mdp, any, {1.0, 1.0}, 100, 0.99, rng, &data);
  const std::string path = (fs::temp_directory_path() / "cmerl_value_error_quad.csv").string();
  ASSERT_TRUE(data.Save(path, &error)) << error;
  const std::string config = WriteConfig(
      "quad", "algorithm: ks\nseed: 1\niterations: 1\nmdp: {name: quad_holding, noise: true}\n"
              "kernel: {state_scaling: [0.2, 0.2, 0.2, 0.01, 0.01, 0.01, 1, 1, 1, 0.01, 0.01, "
              "0.01, 0], state_action_scaling: [0.2, 0.2, 0.2, 0.01, 0.01, 0.01, 1, 1, 1, 0.01, "
              "0.01, 0.01, 0, 0.01, 0.01], state_bandwidth: 1.25}\nmodel: {bandwidth: 0.136}\n"
              "loop: {horizon: 100, gamma: 0.99}\n");
  ValueErrorReport r;
  ASSERT_TRUE(MeasureValueError({config, {}, path, data.size(), "", 5}, &r, &error)) << error;
  EXPECT_EQ(r.start.episodes, 5);
  EXPECT_GT(r.start.absorbed, 0);
  EXPECT_GE(r.held_out, 100 * (5 - r.start.absorbed) + r.start.absorbed);
  ASSERT_EQ(r.start.per_episode.size(), 5u);
  double tails = 0.0;
  int absorbed = 0;
  for (const auto& e : r.start.per_episode) {
    if (e.absorbed) {
      EXPECT_LT(e.steps, 100);  // a crash ends the episode before the horizon
      EXPECT_EQ(e.tail, 0.0);   // and nothing follows it
    } else {
      EXPECT_EQ(e.steps, 100);
    }
    tails += e.tail;
    absorbed += e.absorbed;
  }
  EXPECT_EQ(absorbed, r.start.absorbed);
  EXPECT_NEAR(r.start.tail_mean, tails / 5, 1e-12);
}

TEST(ValueError, BadInputsAreOneLine) {
  const std::string ks = WriteConfig(
      "bad", "algorithm: ks\nseed: 1\niterations: 1\nmdp: {name: cart_pole}\n"
             "kernel: {state_scaling: [1, 0.25], state_action_scaling: [1, 0.25, 0.0001]}\n"
             "model: {bandwidth: 0.136}\n");
  ValueErrorReport r;
  std::string error;
  EXPECT_FALSE(MeasureValueError({ks, {}, kData, 0, ""}, &r, &error));
  EXPECT_EQ(error, "--train must be in [1, 800] (the rows of " + kData + "), got 0");
  EXPECT_FALSE(MeasureValueError({ks, {}, kData, 800, ""}, &r, &error));
  EXPECT_NE(error.find("no held-out transitions"), std::string::npos) << error;
  const std::string pcme = WriteConfig(
      "pcme", "algorithm: pcme\nseed: 1\niterations: 1\nmdp: {name: cart_pole}\n"
              "kernel: {state_scaling: [1, 0.25], state_action_scaling: [1, 0.25, 0.0001]}\n");
  EXPECT_FALSE(MeasureValueError({pcme, {}, kData, 100, ""}, &r, &error));
  EXPECT_NE(error.find("pcme does not plan a pseudo-MDP"), std::string::npos) << error;
  EXPECT_FALSE(MeasureValueError({ks, {}, kData, 100, kData, 5}, &r, &error));
  EXPECT_EQ(error, "--rollouts must be >= 0, and is not given with --held-out");
  EXPECT_FALSE(MeasureValueError({ks, {}, "/nonexistent.csv", 100, ""}, &r, &error));
  EXPECT_NE(error.find("/nonexistent.csv"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
}

}  // namespace
}  // namespace cmerl
