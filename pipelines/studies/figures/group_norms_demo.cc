#include "pipelines/studies/figures/group_norms_demo.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "algorithms/learners/pseudo_mdp_learner.h"
#include "algorithms/models/deep_cme/deep_cme.h"
#include "data/mdps/registry.h"
#include "pipelines/reproduce/experiment.h"
#include "pipelines/run/run_loop.h"
#include "reports/report.h"

namespace cmerl {

namespace {

std::vector<double> SortedDescending(const Eigen::VectorXd& v) {
  std::vector<double> out(v.data(), v.data() + v.size());
  std::sort(out.begin(), out.end(), std::greater<>());
  return out;
}

}  // namespace

bool WriteGroupNormsDemo(const GroupNormsOptions& options, const std::string& dir,
                         std::string* error) {
  std::vector<Experiment> experiments;
  if (!LoadExperiments(ExperimentsDir(), &experiments, error)) return false;
  const ExperimentRun* run = nullptr;
  for (const auto& e : experiments)
    if (e.id == "fig6_6")
      for (const auto& r : e.runs)
        if (r.name == "accme") run = &r;
  const auto e = std::find_if(experiments.begin(), experiments.end(),
                              [](const Experiment& x) { return x.id == "fig6_6"; });
  if (!run) {
    *error = "group norms: experiment fig6_6 with its run 'accme' not found";
    return false;
  }
  RunConfig config;
  if (!ParseRunConfig(RunConfigNode(*e, *run, static_cast<int>(options.seed), options.iterations),
                      &config, error))
    return false;
  auto mdp = MakeMdp(config.mdp, config.noise, config.mdp_params, error);
  if (!mdp) return false;
  auto learner = MakeLearner(config.algorithm, *mdp, LearnerSettingsOf(config), nullptr, error);
  if (!learner) return false;
  const auto& model =
      static_cast<const DeepCmeModel&>(static_cast<PseudoMdpLearner&>(*learner).model());
  std::ostringstream csv;
  csv << "k,phase,rank,norm\n";
  csv.precision(12);
  const auto record = [&](const IterationRecord& it) {
    const DeepCmeTraining& t = model.training();
    for (const auto& [phase, norms] :
         {std::pair{"initial", &t.norms_after_initial}, {"shrinkage", &t.norms_after_shrinkage}}) {
      const std::vector<double> sorted = SortedDescending(*norms);
      for (size_t j = 0; j < sorted.size(); ++j)
        csv << it.iteration << "," << phase << "," << j + 1 << "," << sorted[j] << "\n";
    }
    std::fprintf(stderr, "group norms: k = %d, |C| %d added, %d pruned, return %.2f\n",
                 it.iteration, t.added, t.pruned, it.mean_return);
  };
  RunResult result;
  if (!RunLearnerLoop(*mdp, *learner, config.loop, Dataset(mdp->StateDim()), config.seed, record,
                      &result, error))
    return false;
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/fig6_10.csv";
  std::ofstream(path) << csv.str();
  std::ostringstream plot;
  plot << "set datafile separator ','\nset key top right\nset logscale y\n"
       << "set xlabel 'row of W (sorted by norm; zero rows not drawn)'\nset ylabel '||w_j||_2'\n"
       << "set title 'ACCME-Top40Max, mountain car: last-layer group norms (thesis fig. 6.10)'\n";
  for (const std::string term : {"pngcairo size 1000,650 font 'Sans,10'", "svg size 1000,650"}) {
    plot << "set terminal " << term << "\nset output "
         << GnuplotQuote(dir + "/fig6_10" + (term[0] == 'p' ? ".png" : ".svg")) << "\nplot ";
    for (int k = 1; k <= options.iterations; ++k)
      for (const std::string phase : {"initial", "shrinkage"})
        plot << (k == 1 && phase == "initial" ? "" : ", ") << GnuplotQuote(path)
             << " using ($1 == " << k << " && strcol(2) eq '" << phase
             << "' && $4 > 0 ? $3 : 1/0):4 with lines lw 2 dt " << (phase == "initial" ? 2 : 1)
             << " lc " << k << " title 'k = " << k << ", end of the " << phase << " phase'";
    plot << "\n";
  }
  return RunGnuplotScript(dir + "/fig6_10.gp", plot.str(), error);
}

}  // namespace cmerl
