// cmerl list, simulate and optimum: what the registries hold, an MDP's steps, and the best
// return an MDP allows.
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "algorithms/common/kernel_config.h"
#include "algorithms/learners/registry.h"
#include "algorithms/planning/grid_dp.h"
#include "backends/kernel_system.h"
#include "backends/lasso.h"
#include "backends/least_squares.h"
#include "data/mdps/registry.h"
#include "data/rollout.h"
#include "pipelines/cli/command.h"
#include "pipelines/reproduce/experiment.h"
#include "pipelines/run/config.h"

namespace cmerl::cli {

namespace {

int List(const std::string& what, bool verbose) {
  std::vector<std::string> names;
  if (what == "mdps") {
    for (const auto& n : MdpNames()) {
      names.push_back(n);
      if (verbose) {
        const std::string params = DescribeParams(MdpParamSpecs(n), "    ");
        names.push_back("  mdp: (its own keys)\n" + params.substr(0, params.size() - 1));
      }
    }
  }
  else if (what == "algorithms") {
    for (const auto& a : Algorithms()) {
      names.push_back(a.name + "\t" + a.description);
      if (!verbose) continue;
      names.push_back("  model: (its own section)\n" + DescribeParams(a.model, "    ") +
                      "  kernel: (shared by the kernel models)\n" +
                      DescribeParams(KernelParamSpecs(), "    ") + "  backend: " +
                      (a.backends.empty() ? "none (it solves no linear system)"
                                          : a.backends + "; cmerl list backends --verbose"));
    }
  }
  else if (what == "experiments") {
    std::string error;
    std::vector<Experiment> experiments;
    if (!LoadExperiments(ExperimentsDir(), &experiments, &error)) return Fail(error);
    for (const auto& e : experiments) names.push_back(e.id + "\t" + e.title);
  } else if (what == "backends") {
    // By capability: the CME family's kernel systems, FLAM-ADMM's least-squares step, CCME's lasso.
    for (const auto& n : KernelSystemNames()) {
      KernelSystemType t;
      FromString(n, &t);
      names.push_back(n + "\tkernel system (cme*)" + (IsExact(t) ? "" : ", approximate"));
      const std::string options = DescribeParams(KernelSystemParamSpecs(t), "    ");
      if (verbose) names.push_back(options.empty() ? "    (no options)" : options.substr(0, options.size() - 1));
    }
    for (const auto& n : LeastSquaresNames()) names.push_back(n + "\tleast squares (flam_admm)");
    for (const auto& n : LassoNames()) {
      LassoType t;
      FromString(n, &t);
      names.push_back(n + "\tlasso (ccme*: the compression set and LassoSparse)");
      if (verbose) {
        const std::string options = DescribeParams(LassoParamSpecs(t), "    ");
        names.push_back(options.substr(0, options.size() - 1));
      }
    }
  }
  else return Fail("list: expected mdps, algorithms, experiments or backends, got '" + what + "'");
  for (const auto& n : names) std::printf("%s\n", n.c_str());
  return 0;
}

// `--set k=v` MDP parameters (values parsed as YAML) into Params.
bool MdpOverrides(const std::vector<std::string>& sets, Params* params, std::string* error) {
  for (const auto& s : sets) {
    YAML::Node node(YAML::NodeType::Map);
    if (!ApplyOverride(s, &node, error) || !YamlToParams(node, "mdp", params, error)) return false;
  }
  return true;
}

int Simulate(const std::string& mdp_name, int steps, long long seed, const std::string& noise,
             const std::string& policy_name, const std::vector<std::string>& sets) {
  if (noise != "on" && noise != "off") return Fail("--noise must be on or off");
  if (steps < 0) return Fail("--steps must be >= 0");
  if (seed < 0) return Fail("--seed must be >= 0");
  Params params;
  std::string error;
  if (!MdpOverrides(sets, &params, &error)) return Fail(error);
  auto mdp = MakeMdp(mdp_name, noise == "on", params, &error);
  if (!mdp) return Fail(error);
  int fixed = -1;
  if (policy_name != "random") {
    char* end = nullptr;
    const long a = std::strtol(policy_name.c_str(), &end, 10);
    if (end == policy_name.c_str() || *end != '\0' || a < 0 || a >= mdp->NumActions())
      return Fail("--policy must be 'random' or an action index in [0, " +
                  std::to_string(mdp->NumActions() - 1) + "]");
    fixed = static_cast<int>(a);
  }
  Rng rng(static_cast<std::uint64_t>(seed));
  const int d = mdp->StateDim();
  std::printf("t");
  for (int i = 0; i < d; ++i) std::printf(",s%d", i);
  std::printf(",a,r");
  for (int i = 0; i < d; ++i) std::printf(",s'%d", i);
  std::printf("\n");
  State s = mdp->Reset(rng);
  for (int t = 0; t < steps; ++t) {
    const int a = fixed >= 0 ? fixed : UniformInt(rng, 0, mdp->NumActions() - 1);
    const double r = mdp->Reward(s, a);
    const State next = mdp->Step(s, a, rng);
    std::printf("%d", t);
    for (int i = 0; i < d; ++i) std::printf(",%.10g", s[i]);
    std::printf(",%d,%.10g", a, r);
    for (int i = 0; i < d; ++i) std::printf(",%.10g", next[i]);
    std::printf("\n");
    s = next;
  }
  return 0;
}

// The best return the configured MDP allows from its start, by grid DP (algorithms/grid_dp.h):
// noise off, that policy on the noisy MDP, a DP over sampled noise and its policy on the noisy
// MDP.
int Optimum(const std::string& mdp_name, const std::vector<std::string>& sets, int points,
            int noisy_points, int noise_samples, int episodes, int horizon, double gamma) {
  Params params;
  std::string error;
  if (!MdpOverrides(sets, &params, &error)) return Fail(error);
  auto clean = MakeMdp(mdp_name, false, params, &error);
  auto noisy = clean ? MakeMdp(mdp_name, true, params, &error) : nullptr;
  if (!noisy) return Fail(error);
  GridDpOptions o;
  o.points = points;
  o.horizon = horizon;
  o.gamma = gamma;
  GridDpResult r;
  if (!GridOptimalReturn(*clean, o, &r, &error)) return Fail(error);
  std::printf("%s: noise-off grid-DP optimum from the start: %.3f (%d states, horizon %d)\n",
              mdp_name.c_str(), r.start_return, r.num_states, horizon);
  Rng rng(1);
  const GridGreedyPolicy policy(*clean, o, r.values);
  const EvaluationResult e = EvaluatePolicy(*noisy, policy, episodes, horizon, gamma, rng);
  std::printf("  that policy on the noisy MDP: %.3f (sd %.3f over %d episodes)\n",
              e.mean_return, e.std_return, episodes);
  if (noise_samples > 0) {
    GridDpOptions n = o;
    n.points = noisy_points;
    n.noise_samples = noise_samples;
    GridDpResult rn;
    if (!GridOptimalReturn(*noisy, n, &rn, &error)) return Fail(error);
    std::printf("  grid DP over %d sampled noisy successors per state-action (%d states): %.3f\n",
                noise_samples, rn.num_states, rn.start_return);
    // That value is optimistic (a max over noisy sample means); its greedy policy's return on
    // the noisy MDP is achievable, a lower bound on the optimum.
    Rng noisy_rng(1);
    const GridGreedyPolicy noisy_policy(*clean, n, rn.values);
    const EvaluationResult en =
        EvaluatePolicy(*noisy, noisy_policy, episodes, horizon, gamma, noisy_rng);
    std::printf("  its greedy policy on the noisy MDP: %.3f (sd %.3f over %d episodes)\n",
                en.mean_return, en.std_return, episodes);
  }
  return 0;
}

}  // namespace

void AddInspectCommands(CLI::App& app, Commands* commands) {
  struct ListOptions {
    std::string what;
    bool verbose = false;
  };
  auto lo = std::make_shared<ListOptions>();
  auto* list = app.add_subcommand("list", "list mdps, algorithms, experiments or backends");
  list->add_option("what", lo->what, "mdps | algorithms | experiments | backends")->required();
  list->add_flag("--verbose,-v", lo->verbose,
                 "mdps, algorithms and backends: every parameter with its type, default, range and "
                 "doc");
  commands->push_back({list, [lo] { return List(lo->what, lo->verbose); }});

  struct SimulateOptions {
    std::string mdp, noise = "on", policy = "random";
    int steps = 10;
    long long seed = 1;
    std::vector<std::string> sets;
  };
  auto so = std::make_shared<SimulateOptions>();
  auto* sim = app.add_subcommand(
      "simulate", "roll out an MDP and print CSV: t, s0.., a, r, s'0.. (a is 0-based)");
  sim->add_option("--mdp", so->mdp, "MDP name (cmerl list mdps)")->required();
  sim->add_option("--steps", so->steps, "decisions to simulate")->capture_default_str();
  sim->add_option("--seed", so->seed, "random seed")->capture_default_str();
  sim->add_option("--noise", so->noise, "on | off (off: deterministic start and steps)")
      ->capture_default_str();
  sim->add_option("--policy", so->policy, "random | an action index")->capture_default_str();
  sim->add_option("--set", so->sets, "MDP parameter override, e.g. action_repeat=1");
  commands->push_back(
      {sim, [so] { return Simulate(so->mdp, so->steps, so->seed, so->noise, so->policy, so->sets); }});

  struct OptimumOptions {
    std::string mdp;
    std::vector<std::string> sets;
    int points = 401, noisy_points = 201, noise_samples = 32, episodes = 200, horizon = 100;
    double gamma = 0.99;
  };
  auto oo = std::make_shared<OptimumOptions>();
  auto* opt = app.add_subcommand(
      "optimum", "the best return an MDP allows from its start state, by fine-grid DP");
  opt->add_option("--mdp", oo->mdp, "MDP name (cmerl list mdps)")->required();
  opt->add_option("--set", oo->sets, "MDP parameter override, e.g. action_repeat=3");
  opt->add_option("--points", oo->points, "grid points per dimension (noise off)")
      ->capture_default_str();
  opt->add_option("--noisy-points", oo->noisy_points, "grid points per dimension (noisy DP)")
      ->capture_default_str();
  opt->add_option("--noise-samples", oo->noise_samples,
                  "sampled successors per state-action; 0: skip")
      ->capture_default_str();
  opt->add_option("--episodes", oo->episodes, "episodes to evaluate on the noisy MDP")
      ->capture_default_str();
  opt->add_option("--horizon", oo->horizon, "decisions")->capture_default_str();
  opt->add_option("--gamma", oo->gamma, "discount")->capture_default_str();
  commands->push_back({opt, [oo] {
                         return Optimum(oo->mdp, oo->sets, oo->points, oo->noisy_points,
                                        oo->noise_samples, oo->episodes, oo->horizon, oo->gamma);
                       }});
}

}  // namespace cmerl::cli
