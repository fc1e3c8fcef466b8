#pragma once
// `cmerl reproduce --plan`: what a profile will cost before it runs. Every finished run under
// the results directory (any profile) contributes its per-iteration seconds, split into model,
// planning and the rest (collecting and evaluating trajectories); per (algorithm, MDP) each
// stage is fitted as a power law in the samples n, seconds ≈ c·n^b (log-log least squares over
// the iterations with n ≥ 400, seeds and experiments pooled). A run of K iterations is then
// predicted as the sum of the three stages at n = 200, 400, … (two trajectories of the horizon
// per iteration). Where a pair has runs whose manifest records one OpenMP thread, only those are
// fitted: the plan prices one thread per run. Runs whose (algorithm, MDP) never ran here are
// listed as unknown, not guessed.
#include <array>
#include <map>
#include <string>
#include <vector>

namespace cmerl {

struct PowerLaw {
  double log_c = 0.0, b = 0.0;
  int points = 0;
  double At(double n) const;
};

struct CostModel {
  // "algorithm mdp" → model, planning and rest stages
  std::map<std::string, std::vector<PowerLaw>> stages;
  std::map<std::string, std::vector<std::string>> runs;  // the run directories fitted, per key
};

// Fits on every complete run (timings.csv beside a manifest.json) under each of `dirs` (a
// results tree, the evidence store; a missing one is skipped), leaving out the run directory
// `exclude` (for validation).
bool FitCostModel(const std::vector<std::string>& dirs, const std::string& exclude,
                  CostModel* out, std::string* error);

// Predicted seconds of K iterations of `samples_per_iteration` each, and (when given) their
// split into the model, planning and rest stages; false when the model has no data for
// (algorithm, mdp).
bool PredictRunSeconds(const CostModel& model, const std::string& algorithm,
                       const std::string& mdp, int iterations, int samples_per_iteration,
                       double* seconds, std::array<double, 3>* stages = nullptr);

struct PlannedRun {
  std::string experiment, name, algorithm, mdp;
  int iterations = 0, samples_per_iteration = 200;
  bool cached = false;
};

// The plan as text: per experiment its runs (pending of all), estimated core-hours of the
// pending runs (one thread each), and its longest run; the same core-hours by (algorithm, MDP)
// and stage, largest first; the total; the wall time on `slots`
// parallel slots, longest runs first (LPT); the unknown runs; and a validation line: the
// largest fitted run predicted by a model fitted without it, against what it measured.
std::string PlanReport(const std::vector<std::string>& dirs, const std::vector<PlannedRun>& runs,
                       int slots, std::string* error);

}  // namespace cmerl
