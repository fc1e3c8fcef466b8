#pragma once
// The unit the explorative loop drives (thesis Alg 8). Each iteration it
// receives all data collected so far and the run's engine, learns (fits a model and plans,
// fits features and runs LSTD, or trains a network on a replay buffer), and hands back the
// greedy policy that collects the next trajectories and is evaluated. The loop knows nothing
// else about it, so pseudo-MDP learners (pseudo_mdp_learner.h), feature learners (PCME) and
// model-free ones (DQN) plug in alike; tests/algorithms/learners/learner_test.cc runs an LSPI
// learner, model-free and feature-based, through the unchanged loop.
#include <string>
#include <vector>

#include "algorithms/models/transition_model.h"
#include "algorithms/planning/pseudo_mdp.h"
#include "data/dataset.h"
#include "data/rollout.h"

namespace cmerl {

// What one update chose and cost: a row of the run's results (seconds go to timings.csv).
struct LearnerRecord {
  FitSummary fit;        // the model's or features' fit (zeros where there is none)
  PlanSummary plan;      // the planner's statistics (zeros for learners without one)
  int support_size = 0;  // states the weights range over (|S'| or |C|; 0 if none)
  int basis_size = 0;    // |B| or the number of features (0 if none)
  double model_seconds = 0.0, planning_seconds = 0.0;
};

// One update of a run as it first ran: what a resuming run replays (Learner::Resume).
struct UpdateStep {
  int samples = 0;       // the update saw the first `samples` transitions
  Rng engine;            // the engine as it was when the update began
  LearnerRecord record;  // what the update reported
};

class Learner {
 public:
  virtual ~Learner() = default;
  virtual std::string Name() const = 0;
  // Learns from all of `data` (D_k). Returns false with a one-line message on numerical
  // failure. Invalidates the policy of the previous update.
  virtual bool Update(const Dataset& data, Rng& rng, LearnerRecord* record, std::string* error) = 0;
  // A capacity hint before the first Update: the data will hold at most `samples` transitions
  // (TransitionModel::Reserve). Changes no result.
  virtual void Reserve(int samples) { (void)samples; }
  // The greedy policy of the last successful Update, valid until the next.
  virtual const Policy& GreedyPolicy() const = 0;
  // Q̂(s, a) under the last successful Update at each row of `states` (row i, column a): what
  // GreedyPolicy maximises. Diagnostics and the conformance suite read every learner through it.
  virtual Eigen::MatrixXd ActionValues(const RowMatrix& states) const = 0;
  // The pseudo-MDP the last Update planned (its model's weights α(s, a) over the support and the
  // plan's values v there: thesis §2.3, Alg 8), for a learner that plans one; null for the
  // others (PCME plans by LSTD on features, DQN plans nothing).
  virtual const PseudoMdpGreedyPolicy* PseudoMdpPlan() const { return nullptr; }
  // Brings a new learner to the state its earlier updates left, so a run killed after iteration
  // k resumes there with the same bytes as a run never stopped: replays `steps` (the
  // first k updates) on the prefixes of `data` (D_k). Afterwards GreedyPolicy is π_{k+1}. The
  // default replays every update; a learner that can skip work in all but the last (a planner
  // whose output the next update does not read) overrides it.
  virtual bool Resume(const Dataset& data, const std::vector<UpdateStep>& steps,
                      std::string* error) {
    for (const UpdateStep& step : steps) {
      Rng rng = step.engine;
      LearnerRecord record;
      if (!Update(data.Head(step.samples), rng, &record, error)) return false;
    }
    return true;
  }
  // The numerical backend in use, for manifests ("none" when it solves no system).
  virtual std::string Backend() const { return "none"; }
};

}  // namespace cmerl
