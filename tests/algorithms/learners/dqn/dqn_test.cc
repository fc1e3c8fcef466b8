// DQN against hand computations: its first update is one Adam step along ∇θ ½(Q(s, a) − y)²
// with y = r + γ max Q⁻(s′, ·) from the target network, replayed here on a reference network;
// updates are counted per transition; and a seeded run learns mountain car.
#include "algorithms/learners/dqn/dqn.h"

#include <gtest/gtest.h>

#include "data/mdps/registry.h"
#include "pipelines/run/run_loop.h"

namespace cmerl {
namespace {

std::unique_ptr<Learner> Make(const Mdp& mdp, Params given, std::string* error) {
  Params model;
  if (!ValidateParams(DqnParamSpecs(), given, "model", "dqn", &model, error)) return nullptr;
  const PolicyIterationOptions planner;
  return MakeDqnLearner({"dqn", mdp, Params(), model, "", 0.9, planner}, error);
}

// One transition, one update, minibatch 1, no clip: one Adam step along
// g = (Q(s, a) − y) ∇θ Q(s, a) with y = r + 0.9 max Q_θ₀(s′, ·) (the target starts as θ₀).
TEST(DqnTest, FirstUpdateIsOneAdamStepOnTheTdError) {
  std::string error;
  auto mdp = MakeMdp("mountain_car", true, Params(), &error);
  Params p;
  p.Set("hidden", std::vector<double>{6, 5});
  p.Set("updates_per_transition", 1);
  p.Set("minibatch_size", 1);
  p.Set("huber", 0.0);
  p.Set("init_std", 0.5);
  p.Set("learning_rate", 1e-3);
  auto learner = Make(*mdp, p, &error);
  ASSERT_TRUE(learner) << error;
  Dataset data(2);
  const State s = Eigen::Vector2d(-0.5, 0.01), s1 = Eigen::Vector2d(-0.49, 0.02);
  data.Append(s, 2, 0.3, s1);
  // The same initial network, drawn from the same engine state, as the reference.
  NeuralNetworkOptions o;
  o.inputs = 2;
  o.hidden = {6, 5};
  o.linear_outputs = 3;
  o.init_std = 0.5;
  o.learning_rate = 1e-3;
  o.double_precision = false;
  Rng reference_rng(8), rng(8);
  auto reference = CreateNeuralNetwork(o, reference_rng, &error);
  ASSERT_TRUE(reference) << error;
  const BoxScaling box(mdp->StateLower(), mdp->StateUpper());
  const RowMatrix x = box.Apply(s.transpose()), x1 = box.Apply(s1.transpose());
  RowMatrix q, q1;
  reference->Predict(x, &q);
  reference->Predict(x1, &q1);
  const double y = 0.3 + 0.9 * q1.row(0).maxCoeff();
  const double td = q(0, 2) - y;
  LearnerRecord record;
  ASSERT_TRUE(learner->Update(data, rng, &record, &error)) << error;
  EXPECT_EQ(record.fit.solver_iterations, 1);
  EXPECT_NEAR(record.fit.solver_residual, 0.5 * td * td, 1e-5 * (1 + td * td));
  // The reference takes the step the test expects: dℓ/dQ = td on action a only (the network's
  // backward pass is checked against finite differences in neural_network_test.cc), one Adam
  // step; the learner's Q must then be the reference's.
  const RowMatrix probe = (RowMatrix(3, 2) << -0.5, 0.01, -1.0, 0.0, 0.2, -0.03).finished();
  RowMatrix q_before;  // the reference's Q on the probe before its step
  reference->Predict(box.Apply(probe), &q_before);
  RowMatrix out, seed_gradient = RowMatrix::Zero(1, 3);
  reference->Forward(x, &out);
  seed_gradient(0, 2) = td;
  reference->Backward(seed_gradient);
  reference->Step();
  RowMatrix q_expected;
  reference->Predict(box.Apply(probe), &q_expected);
  const Eigen::MatrixXd q_learnt = learner->ActionValues(probe);
  EXPECT_LT((q_learnt - q_expected).lpNorm<Eigen::Infinity>(), 1e-6);
  EXPECT_GT((q_learnt - q_before).lpNorm<Eigen::Infinity>(), 1e-6);  // the step moved Q
}

TEST(DqnTest, MakesItsUpdatesAfterEachTransition) {
  std::string error;
  auto mdp = MakeMdp("mountain_car", true, Params(), &error);
  Params p;
  p.Set("hidden", std::vector<double>{8});
  p.Set("updates_per_transition", 3);
  p.Set("target_refresh", 7);
  auto learner = Make(*mdp, p, &error);
  ASSERT_TRUE(learner) << error;
  Dataset data(2);
  Rng rng(1);
  const ConstantPolicy any(1);
  Rollout(*mdp, any, 1.0, 10, 0.99, rng, &data);
  LearnerRecord record;
  ASSERT_TRUE(learner->Update(data, rng, &record, &error)) << error;
  EXPECT_EQ(record.fit.solver_iterations, 30);  // 10 transitions × 3
  EXPECT_EQ(static_cast<const DqnLearner&>(*learner).updates(), 30);
}

TEST(DqnTest, InvalidSettingsAreOneLine) {
  std::string error;
  auto mdp = MakeMdp("cart_pole", true, Params(), &error);
  Params p;
  p.Set("hidden", std::vector<double>{3.5});
  EXPECT_FALSE(Make(*mdp, p, &error));
  EXPECT_NE(error.find("whole widths"), std::string::npos) << error;
  const PolicyIterationOptions planner;
  Params model;
  ASSERT_TRUE(ValidateParams(DqnParamSpecs(), Params(), "model", "dqn", &model, &error));
  EXPECT_FALSE(MakeDqnLearner({"dqn", *mdp, Params(), model, "lapack", 0.99, planner}, &error));
  EXPECT_NE(error.find("backend"), std::string::npos) << error;
}

// Seeded: DQN on mountain car (action repeat 5, as fig3_1) reaches 30 within 600 samples
// (seen: 40.34 at 600 with this seed and build).
TEST(DqnTest, LearnsMountainCarSeeded) {
  RunConfig config;
  std::string error;
  YAML::Node root = YAML::Load(R"(
experiment: test
algorithm: dqn
seed: 1
iterations: 3
mdp: {name: mountain_car, noise: true, action_repeat: 5, start_sigma: [0.01, 0.001]}
kernel: {state_scaling: [1, 100], state_action_scaling: [1, 100, 0.04]}
loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 20}
)");
  ASSERT_TRUE(ParseRunConfig(root, &config, &error)) << error;
  RunResult result;
  ASSERT_TRUE(RunExplorativePseudoPi(config, nullptr, &result, &error)) << error;
  EXPECT_GE(result.iterations.back().mean_return, 30.0);
}

}  // namespace
}  // namespace cmerl
