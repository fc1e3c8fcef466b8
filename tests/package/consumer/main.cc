// Rolls out random transitions on cart-pole, fits kernel smoothing on them and checks the
// weights: each row a distribution (mass 1), as Nadaraya–Watson weights are.
#include <cmath>
#include <cstdio>

#include <cmerl/algorithms/learners/registry.h>
#include <cmerl/data/mdps/registry.h>

int main() {
  std::string error;
  auto mdp = cmerl::MakeMdp("cart_pole", true, cmerl::Params(), &error);
  if (!mdp) return std::fprintf(stderr, "%s\n", error.c_str()), 1;
  cmerl::Rng rng(1);
  cmerl::Dataset data(mdp->StateDim());
  cmerl::State s = mdp->Reset(rng);
  for (int t = 0; t < 200; ++t) {
    const int a = cmerl::UniformInt(rng, 0, mdp->NumActions() - 1);
    const cmerl::State next = mdp->Step(s, a, rng);
    data.Append(s, a, mdp->Reward(s, a), next);
    s = next;
  }
  cmerl::LearnerSettings settings;
  settings.kernel.Set("state_scaling", std::vector<double>{1, 0.25});
  settings.kernel.Set("state_action_scaling", std::vector<double>{1, 0.25, 0.0001});
  settings.model.Set("bandwidth", 0.3);
  auto model = cmerl::MakeTransitionModel("ks", *mdp, settings, nullptr, &error);
  cmerl::FitSummary summary;
  if (!model || !model->Fit(data, rng, &summary, &error))
    return std::fprintf(stderr, "%s\n", error.c_str()), 1;
  const cmerl::WeightMatrix w = model->Weights(data.States(), 0);
  double worst = 0.0;
  for (Eigen::Index i = 0; i < w.rows(); ++i) worst = std::max(worst, std::abs(w.RowSum(i) - 1));
  std::printf("consumer: %s fitted on %d transitions, %lld x %lld weights, max |mass - 1| %.2e\n",
              model->Name().c_str(), data.size(), static_cast<long long>(w.rows()),
              static_cast<long long>(w.cols()), worst);
  return worst < 1e-12 ? 0 : 1;
}
