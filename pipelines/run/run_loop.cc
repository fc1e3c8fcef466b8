#include "pipelines/run/run_loop.h"

#include "backends/base/one_line.h"
#include "backends/base/stopwatch.h"
#include "data/mdps/registry.h"
#include "data/rollout.h"
#include "pipelines/run/data_root.h"
#include "pipelines/run/run_checkpoint.h"

namespace cmerl {

namespace {

struct Parts {
  std::unique_ptr<Mdp> mdp;
  std::unique_ptr<Learner> learner;
  EffectiveParameters parameters;
  Dataset initial;
};

bool Build(const RunConfig& config, Parts* parts, std::string* error) {
  parts->mdp = MakeMdp(config.mdp, config.noise, config.mdp_params, error);
  if (!parts->mdp) return false;
  parts->learner = MakeLearner(config.algorithm, *parts->mdp, LearnerSettingsOf(config),
                               &parts->parameters, error);
  if (!parts->learner) return false;
  parts->initial = Dataset(parts->mdp->StateDim());
  if (!config.initial_data.empty()) {
    // A relative path is the repository's (experiments name data/reference/…): from the working
    // directory when it is there, else from the data root.
    const std::string path = ResolveDataPath(config.initial_data);
    if (!Dataset::Load(path, parts->mdp->NumActions(), &parts->initial, error))
      return false;
    if (parts->initial.size() > 0 && parts->initial.state_dim() != parts->mdp->StateDim()) {
      *error = path + ": states have " +
               std::to_string(parts->initial.state_dim()) + " dimensions, " + config.mdp +
               " has " + std::to_string(parts->mdp->StateDim());
      return false;
    }
  }
  return true;
}

}  // namespace

LearnerSettings LearnerSettingsOf(const RunConfig& config) {
  LearnerSettings settings;
  settings.kernel = config.kernel_params;
  settings.model = config.model_params;
  settings.backend = config.backend;
  settings.backend_options = config.backend_params;
  settings.gamma = config.loop.gamma;
  settings.planner = config.planner;
  return settings;
}

bool ValidateRunConfig(const RunConfig& config, std::string* error,
                       EffectiveParameters* parameters) {
  Parts parts;
  if (Build(config, &parts, error)) {
    if (parameters) *parameters = parts.parameters;
    return true;
  }
  *error = OneLine(*error);  // messages quote the config's names
  return false;
}

bool RunExplorativePseudoPi(const RunConfig& config, const ProgressFn& progress, RunResult* result,
                            std::string* error, const Checkpointing* checkpointing) {
  Parts parts;
  if (!Build(config, &parts, error)) return false;
  result->parameters = parts.parameters;
  return RunLearnerLoop(*parts.mdp, *parts.learner, config.loop, std::move(parts.initial),
                        config.seed, progress, result, error, checkpointing);
}

namespace {

// Restores the loop from a checkpoint of at most `iterations` iterations: records, D_k, the
// engine, and the learner by replaying its updates. False (with `error` set) on failure; false
// with `error` empty when there is nothing to resume.
bool ResumeFromCheckpoint(const Checkpointing& checkpointing, int iterations, Learner& learner,
                          Rng* rng, Dataset* data, RunResult* result,
                          std::vector<Rng>* engines, std::string* error) {
  RunCheckpoint c;
  error->clear();
  // Absent, or another config's or build's: start afresh. Unreadable: `error` says so.
  if (LoadRunCheckpoint(checkpointing.path, checkpointing.key, &c, error) != CheckpointLoad::kLoaded)
    return false;
  if (c.data.state_dim() != data->state_dim()) {
    *error = checkpointing.path + ": its states have " + std::to_string(c.data.state_dim()) +
             " dimensions, the MDP's " + std::to_string(data->state_dim()) +
             "; delete it to start the run afresh";
    return false;
  }
  const int k = static_cast<int>(c.iterations.size());
  if (k == 0 || k > iterations) return false;
  if (checkpointing.on_resume) checkpointing.on_resume(k);
  const Stopwatch start;
  std::vector<UpdateStep> steps(k);
  for (int j = 0; j < k; ++j)
    steps[j] = {c.iterations[j].samples, c.engines_before_update[j], c.iterations[j]};
  if (!learner.Resume(c.data, steps, error)) {
    *error = "resuming from " + checkpointing.path + ": " + *error;
    return false;
  }
  result->resume_seconds = start.Seconds();
  result->resumed_after = k;
  result->iterations = std::move(c.iterations);
  *engines = std::move(c.engines_before_update);
  *rng = c.engine_after;
  *data = std::move(c.data);
  return true;
}

}  // namespace

bool RunLearnerLoop(const Mdp& mdp, Learner& learner, const LoopOptions& loop, Dataset data,
                    std::uint64_t seed, const ProgressFn& progress, RunResult* result,
                    std::string* error, const Checkpointing* checkpointing) {
  Rng rng(seed);
  // Each iteration collects one trajectory from π_k and one from its ε-greedy ν^{π_k}: at most
  // that many episodes of `horizon` transitions, the capacity the learner may reserve.
  const std::vector<double> collect_epsilons = {0.0, loop.epsilon};
  learner.Reserve(data.size() +
                  static_cast<int>(collect_epsilons.size()) * loop.iterations * loop.horizon);
  const RewardGreedyPolicy initial_policy(mdp);
  const Policy* policy = &initial_policy;  // π_k: π₀ until the first update
  result->iterations.clear();
  std::vector<Rng> engines;  // before each update, for the checkpoint
  if (checkpointing) {
    if (ResumeFromCheckpoint(*checkpointing, loop.iterations, learner, &rng, &data, result,
                             &engines, error))
      policy = &learner.GreedyPolicy();
    else if (!error->empty())
      return false;
  }

  for (int k = static_cast<int>(result->iterations.size()) + 1; k <= loop.iterations; ++k) {
    IterationRecord rec;
    rec.iteration = k;
    Stopwatch iteration_start;

    // Collect (Alg 8 line 5).
    Stopwatch start;
    RolloutEpisodes(mdp, *policy, collect_epsilons, loop.horizon, loop.gamma, rng, &data);
    rec.collect_seconds = start.Seconds();
    rec.samples = data.size();

    // Learn: fit and plan (lines 6–17).
    engines.push_back(rng);
    if (!learner.Update(data, rng, &rec, error)) {
      *error = "iteration " + std::to_string(k) + ": " + *error;
      return false;
    }
    policy = &learner.GreedyPolicy();

    // Evaluate π_{k+1}.
    start = Stopwatch();
    const EvaluationResult eval =
        EvaluatePolicy(mdp, *policy, loop.eval_episodes, loop.horizon, loop.gamma, rng);
    rec.evaluate_seconds = start.Seconds();
    rec.mean_return = eval.mean_return;
    rec.return_std = eval.std_return;
    rec.iteration_seconds = iteration_start.Seconds();
    result->iterations.push_back(rec);
    // Reported (run.log) before it is checkpointed, so a checkpointed iteration is always in the
    // log; a kill between the two reruns it, and the log shows both.
    if (progress) progress(rec);
    if (checkpointing &&
        !SaveRunCheckpoint(checkpointing->path,
                           {checkpointing->key, result->iterations, engines, rng, data}, error))
      return false;
  }
  result->data = std::move(data);
  result->backend = learner.Backend();
  return true;
}

}  // namespace cmerl
