#include "pipelines/run_loop.h"

#include <filesystem>

#include "algorithms/model_registry.h"
#include "data/mdps/registry.h"
#include "data/rollout.h"
#include "backends/stopwatch.h"

namespace cmerl {

namespace {

struct Parts {
  std::unique_ptr<Mdp> mdp;
  std::unique_ptr<TransitionModel> model;
  Dataset initial;
};

bool Build(const RunConfig& config, Parts* parts, std::string* error) {
  parts->mdp = MakeMdp(config.mdp, config.noise, config.mdp_params, error);
  if (!parts->mdp) return false;
  parts->model = MakeModel(config.algorithm, *parts->mdp, config.model_params, config.backend, error);
  if (!parts->model) return false;
  parts->initial = Dataset(parts->mdp->StateDim());
  if (!config.initial_data.empty()) {
    // A relative path is the repository's (experiments name data/reference/…): from the working
    // directory when it is there, else from the source tree.
    std::string path = config.initial_data;
    if (std::filesystem::path(path).is_relative() && !std::filesystem::exists(path))
      path = std::string(CMERL_SOURCE_DIR) + "/" + path;
    if (!Dataset::Load(path, parts->mdp->NumActions(), &parts->initial, error))
      return false;
    if (parts->initial.size() > 0 && parts->initial.state_dim() != parts->mdp->StateDim()) {
      *error = config.initial_data + ": states have " +
               std::to_string(parts->initial.state_dim()) + " dimensions, " + config.mdp +
               " has " + std::to_string(parts->mdp->StateDim());
      return false;
    }
  }
  return true;
}

}  // namespace

bool ValidateRunConfig(const RunConfig& config, std::string* error) {
  Parts parts;
  return Build(config, &parts, error);
}

bool RunExplorativePseudoPi(const RunConfig& config, const ProgressFn& progress, RunResult* result,
                            std::string* error) {
  Parts parts;
  if (!Build(config, &parts, error)) return false;
  const Mdp& mdp = *parts.mdp;
  TransitionModel& model = *parts.model;
  const LoopOptions& loop = config.loop;
  Rng rng(config.seed);

  Dataset data = std::move(parts.initial);
  const RewardGreedyPolicy initial_policy(mdp);
  std::unique_ptr<PseudoMdpGreedyPolicy> policy;  // π_k; null means π₀
  result->iterations.clear();

  for (int k = 1; k <= loop.iterations; ++k) {
    IterationRecord rec;
    rec.iteration = k;
    Stopwatch iteration_start;

    // Collect: one trajectory from π_k and one from its ε-greedy ν^{π_k} (Alg 8 line 5).
    Stopwatch start;
    const Policy& current = policy ? static_cast<const Policy&>(*policy) : initial_policy;
    RolloutEpisodes(mdp, current, {0.0, loop.epsilon}, loop.horizon, loop.gamma, rng, &data);
    rec.collect_seconds = start.Seconds();
    rec.samples = data.size();

    // Model (line 6).
    start = Stopwatch();
    policy.reset();  // it reads the model about to be refitted
    if (!model.Fit(data, rng, &rec.fit, error)) {
      *error = "iteration " + std::to_string(k) + ": " + *error;
      return false;
    }
    rec.model_seconds = start.Seconds();
    rec.support_size = static_cast<int>(model.Support().rows());

    // Plan (lines 7–17).
    start = Stopwatch();
    PlanResult plan = PlanPseudoMdp(mdp, model, loop.gamma, config.planner);
    rec.planning_seconds = start.Seconds();
    rec.plan = plan.summary;
    policy = std::move(plan.policy);

    // Evaluate π_{k+1}.
    start = Stopwatch();
    const EvaluationResult eval =
        EvaluatePolicy(mdp, *policy, loop.eval_episodes, loop.horizon, loop.gamma, rng);
    rec.evaluate_seconds = start.Seconds();
    rec.mean_return = eval.mean_return;
    rec.return_std = eval.std_return;
    rec.iteration_seconds = iteration_start.Seconds();
    result->iterations.push_back(rec);
    if (progress) progress(rec);
  }
  result->data = std::move(data);
  result->backend = model.Backend();
  return true;
}

}  // namespace cmerl
