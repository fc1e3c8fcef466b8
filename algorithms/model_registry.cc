#include "algorithms/model_registry.h"

#include "algorithms/kernel_smoothing.h"

namespace cmerl {

namespace {

template <bool kDelta>
std::unique_ptr<TransitionModel> MakeKernelSmoothing(const Mdp& mdp, const Params& p,
                                                     std::string* error) {
  KernelSmoothingOptions o;
  if (!MakeKernelSmoothingOptions(mdp, kDelta, p, &o, error)) return nullptr;
  if (!CheckAllUsed(p, kDelta ? "kbrl" : "ks", error)) return nullptr;
  return std::make_unique<KernelSmoothingModel>(mdp, o);
}

struct Entry {
  const char* name;
  std::unique_ptr<TransitionModel> (*make)(const Mdp&, const Params&, std::string*);
};
const Entry kRegistry[] = {
    {"ks", MakeKernelSmoothing<false>},
    {"kbrl", MakeKernelSmoothing<true>},
};

}  // namespace

std::vector<std::string> AlgorithmNames() {
  std::vector<std::string> names;
  for (const auto& e : kRegistry) names.push_back(e.name);
  return names;
}

std::unique_ptr<TransitionModel> MakeModel(const std::string& name, const Mdp& mdp,
                                           const Params& params, std::string* error) {
  for (const auto& e : kRegistry)
    if (name == e.name) return e.make(mdp, params, error);
  std::string known;
  for (const auto& n : AlgorithmNames()) known += (known.empty() ? "" : ", ") + n;
  *error = "unknown algorithm '" + name + "' (known: " + known + ")";
  return nullptr;
}

}  // namespace cmerl
