#pragma once
// A transition model and the pseudo-MDP planner as one learner (thesis Alg 8 lines 6–17): fit
// the model on D_k, build the finite pseudo-MDP over its support, solve it by policy iteration,
// and act greedily through the model at continuous states.
#include <memory>

#include "algorithms/learners/learner.h"

namespace cmerl {

class PseudoMdpLearner final : public Learner {
 public:
  PseudoMdpLearner(const Mdp& mdp, std::unique_ptr<TransitionModel> model, double gamma,
                   const PolicyIterationOptions& planner)
      : mdp_(mdp), model_(std::move(model)), gamma_(gamma), planner_(planner) {}
  std::string Name() const override { return model_->Name(); }
  void Reserve(int samples) override { model_->Reserve(samples); }
  bool Update(const Dataset& data, Rng& rng, LearnerRecord* record, std::string* error) override;
  // Planning reads only the model, and the next fit does not read the plan: replays the
  // model's fits (TransitionModel::Replay) and plans once, after the last.
  bool Resume(const Dataset& data, const std::vector<UpdateStep>& steps,
              std::string* error) override;
  const Policy& GreedyPolicy() const override { return *policy_; }
  Eigen::MatrixXd ActionValues(const RowMatrix& states) const override {
    return policy_->ActionValues(states);
  }
  const PseudoMdpGreedyPolicy* PseudoMdpPlan() const override { return policy_.get(); }
  std::string Backend() const override { return model_->Backend(); }
  const TransitionModel& model() const { return *model_; }

 private:
  const Mdp& mdp_;
  std::unique_ptr<TransitionModel> model_;
  double gamma_;
  PolicyIterationOptions planner_;
  std::unique_ptr<PseudoMdpGreedyPolicy> policy_;  // reads model_: reset before each fit
};

}  // namespace cmerl
