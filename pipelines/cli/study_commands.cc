// cmerl regression, group-norms, sparsify-basis and value-error: the figures that are not a
// loop's returns (4.1–4.2, 6.10, A.1), and the diagnostic of a model's plan.
#include <cstdio>
#include <memory>

#include "data/atomic_file.h"
#include "pipelines/cli/command.h"
#include "pipelines/run/run_directory.h"
#include "pipelines/studies/diagnostics/value_error.h"
#include "pipelines/studies/figures/basis_sparsification_demo.h"
#include "pipelines/studies/figures/group_norms_demo.h"
#include "pipelines/studies/figures/regression_demo.h"

namespace cmerl::cli {

void AddStudyCommands(CLI::App& app, Commands* commands) {
  auto* regression = app.add_subcommand(
      "regression",
      "thesis figures 4.1 and 4.2: matching pursuit (with and without backfitting) against "
      "kernel regression on supervised targets; writes OUT/fig4_1.png|svg|csv and fig4_2.*");
  auto rd = std::make_shared<RegressionDemoOptions>();
  auto regression_out = std::make_shared<std::string>("out/reports");
  regression->add_option("--out", *regression_out, "report directory")->capture_default_str();
  regression->add_option("--runs", rd->runs, "repetitions (fresh samples each)")
      ->capture_default_str();
  regression->add_option("--train", rd->train, "training points per run")->capture_default_str();
  regression->add_option("--seed", rd->seed, "random seed")->capture_default_str();

  auto* norms = app.add_subcommand(
      "group-norms",
      "thesis figure 6.10: ACCME's last-layer group norms after its initial and shrinkage "
      "phases, fig6_6's run for K iterations; writes OUT/fig6_10.png|svg|csv");
  auto gn = std::make_shared<GroupNormsOptions>();
  auto norms_out = std::make_shared<std::string>("out/reports");
  norms->add_option("--out", *norms_out, "report directory")->capture_default_str();
  norms->add_option("--iterations", gn->iterations, "policy iterations k = 1..K")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  norms->add_option("--seed", gn->seed, "random seed")->capture_default_str();

  auto* sparsify = app.add_subcommand(
      "sparsify-basis",
      "thesis figure A.1: CCME's basis B by regression matching pursuit against a dense "
      "embedding sparsified by RKHS-norm matching pursuit, by test error on CCME's own "
      "mountain-car and cart-pole data; writes OUT/figA_1.png|svg|csv");
  auto bs = std::make_shared<BasisSparsificationOptions>();
  auto sparsify_out = std::make_shared<std::string>("out/reports");
  sparsify->add_option("--out", *sparsify_out, "report directory")->capture_default_str();
  sparsify->add_option("--sets", bs->sets, "training sets drawn from the collected data")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sparsify->add_option("--seed", bs->seed, "random seed (the collecting run's too)")
      ->capture_default_str();

  auto* value_error = app.add_subcommand(
      "value-error",
      "does a model's plan overrate where its actions lead? Fits a config's pseudo-MDP learner "
      "once on the first N transitions of a dataset, plans, and prints on held-out transitions "
      "the mean of alpha(s,a)'v - V(s'), the model's expected next value minus the plan's value "
      "at the real next state (all, greedy and other actions)");
  auto ve = std::make_shared<ValueErrorOptions>();
  value_error->add_option("--config", ve->config, "run config (its learner must plan a pseudo-MDP)")
      ->required();
  value_error->add_option("--set", ve->overrides, "override a config key, as `run --set`");
  value_error->add_option("--data", ve->data, "dataset.csv to fit on (a run's own, for example)")
      ->required();
  value_error->add_option("--train", ve->train, "fit on the first N transitions")->required();
  value_error->add_option("--held-out", ve->held_out,
                          "dataset.csv of held-out transitions (default: --data's rows after N)");
  value_error->add_option("--rollouts", ve->rollouts,
                          "hold out instead K greedy episodes of the fitted plan (its own "
                          "actions), and compare its value at the start with what they earn")
      ->check(CLI::NonNegativeNumber);
  value_error->add_option("--ranking", ve->ranking,
                          "also rank the actions at N held-out states: the model's Q(s,a) "
                          "against the simulator's one-step look-ahead r + gamma E V(s'_a) "
                          "under the plan's own value (Spearman, argmax agreement, regret)")
      ->check(CLI::NonNegativeNumber);
  value_error->add_option("--lookahead-episodes", ve->lookahead_episodes,
                          "also evaluate K episodes of the plan's policy and of the look-ahead "
                          "policy argmax_a r + gamma E V(s'_a), the plan's value with the "
                          "simulator as its model (a diagnostic: it reads the true dynamics)")
      ->check(CLI::NonNegativeNumber);
  value_error->add_option("--ranking-samples", ve->ranking_samples,
                          "simulated successors per state and action for --ranking and "
                          "--lookahead-episodes")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);

  commands->push_back({regression, [rd, regression_out] {
                         std::string error;
                         if (!WriteRegressionDemo(*rd, *regression_out, &error)) return Fail(error);
                         std::printf("wrote %s/fig4_1.png and fig4_2.png\n", regression_out->c_str());
                         return 0;
                       }});
  commands->push_back({norms, [gn, norms_out] {
                         std::string error;
                         if (!EnsureWritableDirectory(*norms_out, &error))
                           return Fail("--out: " + error);
                         if (!WriteGroupNormsDemo(*gn, *norms_out, &error)) return Fail(error);
                         std::printf("wrote %s/fig6_10.png\n", norms_out->c_str());
                         return 0;
                       }});
  commands->push_back({sparsify, [bs, sparsify_out] {
                         std::string error;
                         if (!EnsureWritableDirectory(*sparsify_out, &error))
                           return Fail("--out: " + error);
                         if (!WriteBasisSparsificationDemo(*bs, *sparsify_out, &error))
                           return Fail(error);
                         std::printf("wrote %s/figA_1.png\n", sparsify_out->c_str());
                         return 0;
                       }});
  commands->push_back({value_error, [ve] {
                         std::string error;
                         ValueErrorReport report;
                         if (!MeasureValueError(*ve, &report, &error)) return Fail(error);
                         std::fputs(FormatValueError(report).c_str(), stdout);
                         return 0;
                       }});
}

}  // namespace cmerl::cli
