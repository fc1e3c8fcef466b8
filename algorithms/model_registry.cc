#include "algorithms/model_registry.h"

#include "algorithms/cme.h"
#include "algorithms/flam_admm.h"
#include "algorithms/kernel_smoothing.h"

namespace cmerl {

namespace {

using Maker = std::unique_ptr<TransitionModel> (*)(const std::string& name, const Mdp&,
                                                    const Params&, const std::string& backend,
                                                    std::string*);

template <bool kDelta>
std::unique_ptr<TransitionModel> MakeKernelSmoothing(const std::string& name, const Mdp& mdp,
                                                     const Params& p, const std::string& backend,
                                                     std::string* error) {
  if (!backend.empty()) {
    *error = name + " solves no linear system: remove 'backend: " + backend + "'";
    return nullptr;
  }
  KernelSmoothingOptions o;
  if (!MakeKernelSmoothingOptions(mdp, kDelta, p, &o, error)) return nullptr;
  if (!CheckAllUsed(p, name, error)) return nullptr;
  return std::make_unique<KernelSmoothingModel>(mdp, o);
}

template <bool kIncremental, Contraction kContraction, KernelSystemType kDefaultSystem>
std::unique_ptr<TransitionModel> MakeCme(const std::string& name, const Mdp& mdp, const Params& p,
                                         const std::string& backend, std::string* error) {
  CmeOptions o;
  o.incremental = kIncremental;
  o.contraction = kContraction;
  o.system.type = kDefaultSystem;
  if (!backend.empty() && !FromString(backend, &o.system.type)) {
    std::string known;
    for (const auto& n : KernelSystemNames()) known += (known.empty() ? "" : ", ") + n;
    *error = "unknown backend '" + backend + "' for " + name + " (compiled in: " + known + ")";
    return nullptr;
  }
  if (!IsCompiledIn(o.system.type)) {
    *error = "backend '" + backend + "' is not compiled in (configure with -DWITH_CHOLMOD=ON)";
    return nullptr;
  }
  if (!ReadKernelSystemOptions(p, &o.system, error)) return nullptr;
  if (!MakeCmeOptions(mdp, p, &o, error) || !CheckAllUsed(p, name, error)) return nullptr;
  return std::make_unique<CmeModel>(mdp, name, o);
}

std::unique_ptr<TransitionModel> MakeFlamAdmm(const std::string& name, const Mdp& mdp,
                                              const Params& p, const std::string& backend,
                                              std::string* error) {
  FlamAdmmOptions o;
  if (!backend.empty() && !FromString(backend, &o.least_squares)) {
    *error = "unknown backend '" + backend + "' for flam_admm (its F step: eigen or ceres)";
    return nullptr;
  }
  std::string unavailable;
  if (!CreateRidgeLeastSquares(o.least_squares, &unavailable)) {
    *error = unavailable;
    return nullptr;
  }
  if (!MakeFlamAdmmOptions(mdp, p, &o, error)) return nullptr;  // checks unknown keys itself
  return std::make_unique<FlamAdmmModel>(mdp, o);
}

struct Entry {
  const char* name;
  const char* description;
  Maker make;
};
constexpr auto kSchur = KernelSystemType::kSchur;
constexpr auto kLapack = KernelSystemType::kLapack;
const Entry kRegistry[] = {
    {"ks", "kernel smoothing (Nadaraya-Watson on the state-action kernel, eq. 2.59)",
     MakeKernelSmoothing<false>},
    {"kbrl", "KBRL (Ormoneit & Sen): KS with a per-action (delta) action kernel",
     MakeKernelSmoothing<true>},
    {"cme", "CME (Grunewalder et al. 2012), full CV every iteration, L1-normalised (eq. 2.58)",
     MakeCme<false, Contraction::kNormalise, kLapack>},
    {"cme_schur", "CME-Schur: CV at iterations 1,2,5, otherwise grown by the block inverse",
     MakeCme<true, Contraction::kNormalise, kSchur>},
    {"cme_schur_l1proj", "CME-Schur-L1ProjSparse: CME-Schur + L1-ball projection, sparse alpha",
     MakeCme<true, Contraction::kL1Projection, kSchur>},
    {"cme_schur_clip",
     "CME-Schur with negative weights clipped and renormalised (mass-preserving; not in the "
     "thesis)",
     MakeCme<true, Contraction::kClip, kSchur>},
    {"flam_admm", "FLAM-ADMM (Yao et al. 2014): L1-constrained factored linear action model",
     MakeFlamAdmm},
};

}  // namespace

std::vector<AlgorithmInfo> Algorithms() {
  std::vector<AlgorithmInfo> out;
  for (const auto& e : kRegistry) out.push_back({e.name, e.description});
  return out;
}

std::vector<std::string> AlgorithmNames() {
  std::vector<std::string> names;
  for (const auto& e : kRegistry) names.push_back(e.name);
  return names;
}

std::unique_ptr<TransitionModel> MakeModel(const std::string& name, const Mdp& mdp,
                                           const Params& params, const std::string& backend,
                                           std::string* error) {
  for (const auto& e : kRegistry)
    if (name == e.name) return e.make(name, mdp, params, backend, error);
  std::string known;
  for (const auto& n : AlgorithmNames()) known += (known.empty() ? "" : ", ") + n;
  *error = "unknown algorithm '" + name + "' (known: " + known + ")";
  return nullptr;
}

}  // namespace cmerl
