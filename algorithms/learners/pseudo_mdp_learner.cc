#include "algorithms/learners/pseudo_mdp_learner.h"

#include "backends/base/stopwatch.h"

namespace cmerl {

bool PseudoMdpLearner::Update(const Dataset& data, Rng& rng, LearnerRecord* record,
                              std::string* error) {
  policy_.reset();  // it reads the model about to be refitted
  Stopwatch start;
  if (!model_->Fit(data, rng, &record->fit, error)) return false;
  record->model_seconds = start.Seconds();
  record->support_size = static_cast<int>(model_->Support().rows());
  record->basis_size = model_->BasisSize();
  start = Stopwatch();
  PlanResult plan = PlanPseudoMdp(mdp_, *model_, gamma_, planner_);
  record->planning_seconds = start.Seconds();
  if (!plan.policy) {
    *error = plan.error;
    return false;
  }
  record->plan = plan.summary;
  policy_ = std::move(plan.policy);
  return true;
}

bool PseudoMdpLearner::Resume(const Dataset& data, const std::vector<UpdateStep>& steps,
                              std::string* error) {
  if (steps.empty()) return true;
  policy_.reset();
  for (std::size_t j = 0; j + 1 < steps.size(); ++j) {
    Rng rng = steps[j].engine;
    if (!model_->Replay(data.Head(steps[j].samples), rng, steps[j].record.fit, error)) return false;
  }
  Rng rng = steps.back().engine;
  LearnerRecord record;
  return Update(data.Head(steps.back().samples), rng, &record, error);
}

}  // namespace cmerl
