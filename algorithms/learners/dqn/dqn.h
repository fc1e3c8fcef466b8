#pragma once
// DQN (Mnih et al. 2015; thesis App. A.2), the model-free baseline, as a Learner: a ReLU MLP
// Q_θ(s, ·) with one output per action (hidden {25, 50, 100, 200, 300}; the quadrocopter adds
// 500), trained by Adam on minibatches from an experience replay, with a frozen target network
// Q_θ⁻ refreshed every `target_refresh` updates:
//   y = r + γ max_a′ Q_θ⁻(s′, a′)   (y = r after a transition out of an absorbing state),
//   loss ½ (Q_θ(s, a) − y)² with the TD error clipped to ±huber in the gradient (Mnih 2015).
// "Updates were made online after each new sample" (App. A.2): each Update walks the transitions
// new since the last one, in order, and after each makes `updates_per_transition` minibatch
// updates from the replay of every transition up to it. The loop collects each iteration's 200
// transitions with the previous iteration's policy, as it does for every learner, so the
// samples on the x-axis count alike. Choices the thesis leaves open (stated in the configs):
// minibatch 32, the replay holds every transition (at most 7000 here), the learning rate 1e-3
// (the OCR reads "1x10^-2"), weights N(0, 0.1²), inputs scaled to [−1, 1] by the state box.
#include <memory>

#include "algorithms/common/box_scaling.h"
#include "algorithms/learners/learner_factory.h"
#include "backends/base/param_spec.h"
#include "backends/neural_network.h"

namespace cmerl {

struct DqnOptions {
  NeuralNetworkOptions network;  // inputs and linear_outputs set from the MDP
  int updates_per_transition = 5;
  int target_refresh = 100;      // 2-D tasks; 2000 on the quadrocopter (App. A.2)
  int minibatch_size = 32;
  double huber = 1.0;            // TD-error clip; 0 for the plain squared loss
  double gamma = 0.99;
  bool IsValid(std::string* error) const;
};

class DqnLearner final : public Learner {
 public:
  DqnLearner(const Mdp& mdp, std::string name, const DqnOptions& options);
  std::string Name() const override { return name_; }
  bool Update(const Dataset& data, Rng& rng, LearnerRecord* record, std::string* error) override;
  const Policy& GreedyPolicy() const override { return policy_; }
  std::string Backend() const override { return "libtorch"; }

  // Q_θ(s, ·) for each row of `states` (rows × |A|).
  Eigen::MatrixXd ActionValues(const RowMatrix& states) const override;
  int updates() const { return updates_; }

 private:
  class Greedy final : public Policy {
   public:
    explicit Greedy(const DqnLearner& dqn) : dqn_(dqn) {}
    int Act(const State& s) const override { return ActMany(s.transpose()).front(); }
    std::vector<int> ActMany(const RowMatrix& states) const override;

   private:
    const DqnLearner& dqn_;
  };

  // One minibatch update from transitions [0, last]; returns its mean ½ clipped TD loss.
  double MinibatchUpdate(const Dataset& data, const RowMatrix& inputs, const RowMatrix& next,
                         int last, Rng& rng);

  const Mdp& mdp_;
  std::string name_;
  DqnOptions options_;
  BoxScaling scaling_;
  std::unique_ptr<NeuralNetwork> online_, target_;
  int n_seen_ = 0, updates_ = 0;
  Greedy policy_{*this};
};

ParamSpecs DqnParamSpecs();
std::unique_ptr<Learner> MakeDqnLearner(const LearnerInputs& in, std::string* error);

}  // namespace cmerl
