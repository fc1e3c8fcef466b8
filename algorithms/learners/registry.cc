#include "algorithms/learners/registry.h"

#include "algorithms/common/kernel_config.h"
#include "algorithms/learners/dqn/dqn.h"
#include "algorithms/learners/pcme/pcme.h"
#include "algorithms/learners/pseudo_mdp_learner.h"
#include "algorithms/models/ccme/ccme.h"
#include "algorithms/models/cme/cme.h"
#include "algorithms/models/deep_cme/deep_cme.h"
#include "algorithms/models/flam/flam_admm.h"
#include "algorithms/models/kernel_smoothing/kernel_smoothing.h"
#include "backends/base/backend_names.h"

namespace cmerl {

namespace {

// One line per learner: name, description, its model: parameters, and either its transition
// model (planned as a pseudo-MDP) or, for learners of another shape, the learner itself.
struct Entry {
  const char* name;
  const char* description;
  ParamSpecs (*model_params)();
  const char* backends;            // what `backend:` accepts, for `cmerl list algorithms --verbose`
  ModelFactory make = nullptr;     // defined in the model family's folder
  LearnerFactory learner = nullptr;  // defined in the learner's folder; used when make is null
  // What the conformance suite (tests/conformance/) sets on the model: section beyond its
  // defaults so that a run on a small random dataset is quick; null for nothing.
  void (*conformance)(const Mdp& mdp, Params* model) = nullptr;
};
// The conformance suite's settings, beyond the defaults: a quick run on a small dataset.
void QuickDeepCme(const Mdp&, Params* model) {
  model->Set("hidden", std::vector<double>{32, 32});  // Table 6.1's net takes seconds
  model->Set("minibatches", 60);
}
void QuickPcme(const Mdp& mdp, Params* model) {
  // §4.3: the fixed grid of state features is for low-dimensional states; the quadrocopter
  // learns φ.
  if (mdp.StateDim() > 3) model->Set("learn_state_features", 1.0);
}
void QuickDqn(const Mdp&, Params* model) { model->Set("hidden", std::vector<double>{16, 16}); }

const Entry kRegistry[] = {
    {.name = "ks",
     .description = "kernel smoothing (Nadaraya-Watson on the state-action kernel, eq. 2.59)",
     .model_params = KernelSmoothingParamSpecs,
     .backends = "",
     .make = MakeKernelSmoothingModel<false>},
    {.name = "kbrl",
     .description = "KBRL (Ormoneit & Sen): KS with a per-action (delta) action kernel",
     .model_params = KernelSmoothingParamSpecs,
     .backends = "",
     .make = MakeKernelSmoothingModel<true>},
    {.name = "cme",
     .description = "CME (Grunewalder et al. 2012), full CV every iteration, L1-normalised (eq. "
                    "2.58)",
     .model_params = CmeParamSpecs,
     .backends = "kernel systems (default lapack)",
     .make = MakeCmeModel<false, Contraction::kNormalise, KernelSystemType::kLapack>},
    {.name = "cme_schur",
     .description = "CME-Schur: CV at iterations 1,2,5, otherwise grown by the block inverse",
     .model_params = CmeParamSpecs,
     .backends = "kernel systems (default schur)",
     .make = MakeCmeModel<true, Contraction::kNormalise, KernelSystemType::kSchur>},
    {.name = "cme_schur_l1proj",
     .description = "CME-Schur-L1ProjSparse: CME-Schur + L1-ball projection, sparse alpha",
     .model_params = CmeParamSpecs,
     .backends = "kernel systems (default schur)",
     .make = MakeCmeModel<true, Contraction::kL1Projection, KernelSystemType::kSchur>},
    {.name = "cme_schur_clip",
     .description = "CME-Schur with negative weights clipped and renormalised (mass-preserving; "
                    "not in the thesis)",
     .model_params = CmeParamSpecs,
     .backends = "kernel systems (default schur)",
     .make = MakeCmeModel<true, Contraction::kClip, KernelSystemType::kSchur>},
    {.name = "flam_admm",
     .description = "FLAM-ADMM (Yao et al. 2014): L1-constrained factored linear action model",
     .model_params = FlamAdmmParamSpecs,
     .backends = "least squares (default eigen)",
     .make = MakeFlamAdmmModel},
    {.name = "ccme",
     .description = "CCME-LassoSparse (ch. 5): compressed CME, lasso contraction (eq. C.5)",
     .model_params = CcmeParamSpecs,
     .backends = "lassos (default coordinate_descent)",
     .make = MakeCcmeModel<CcmeContraction::kLassoSparse>},
    {.name = "ccme_l1proj",
     .description = "CCME with the chapter-3 L1-ball projection as its contraction (Fig 5.1-5.4)",
     .model_params = CcmeParamSpecs,
     .backends = "lassos (default coordinate_descent; C's compression only)",
     .make = MakeCcmeModel<CcmeContraction::kL1Projection>},
    {.name = "ccme_clip",
     .description = "CCME with negative weights clipped and renormalised (mass-preserving; not in "
                    "the thesis)",
     .model_params = CcmeParamSpecs,
     .backends = "lassos (default coordinate_descent; C's compression only)",
     .make = MakeCcmeModel<CcmeContraction::kClip>},
    {.name = "dccme",
     .description = "DCCME-Softmax (ch. 6): a ReLU network's softmax weights over a delta-lossy C",
     .model_params = DeepCmeParamSpecs,
     .backends = "lassos for C (default coordinate_descent)",
     .make = MakeDeepCmeModel<DeepCmeVariant::kSoftmax>,
     .conformance = QuickDeepCme},
    {.name = "dccme_topn",
     .description = "DCCME-TopNMax (ch. 6): as dccme, softmax over the N largest logits only",
     .model_params = DeepCmeParamSpecs,
     .backends = "lassos for C (default coordinate_descent)",
     .make = MakeDeepCmeModel<DeepCmeVariant::kTopNMax>,
     .conformance = QuickDeepCme},
    {.name = "accme",
     .description = "ACCME (ch. 6, Alg 23): TopNMax, every successor joins C, pruned by group "
                    "shrinkage",
     .model_params = DeepCmeParamSpecs,
     .backends = "none used (C is not delta-lossy)",
     .make = MakeDeepCmeModel<DeepCmeVariant::kActive>,
     .conformance = QuickDeepCme},
    {.name = "accme_r",
     .description = "ACCME-R (ch. 6, eq. 6.7): ACCME that learns the reward on psi and plans with "
                    "it",
     .model_params = DeepCmeParamSpecs,
     .backends = "none used (C is not delta-lossy)",
     .make = MakeDeepCmeModel<DeepCmeVariant::kActiveReward>,
     .conformance = QuickDeepCme},
    {.name = "pcme",
     .description = "PCME (ch. 4): parametric CME on matching-pursuit features, planned by LSTD "
                    "or BRM with conservative policy updates",
     .model_params = PcmeParamSpecs,
     .backends = "",
     .learner = MakePcmeLearner,
     .conformance = QuickPcme},
    {.name = "dqn",
     .description = "DQN (App. A.2): model-free Q-network on an experience replay, the baseline",
     .model_params = DqnParamSpecs,
     .backends = "",
     .learner = MakeDqnLearner,
     .conformance = QuickDqn},
};

}  // namespace

std::vector<AlgorithmInfo> Algorithms() {
  std::vector<AlgorithmInfo> out;
  for (const auto& e : kRegistry)
    out.push_back({.name = e.name,
                   .description = e.description,
                   .model = e.model_params(),
                   .backends = e.backends,
                   .plans_pseudo_mdp = e.make != nullptr,
                   .conformance = e.conformance});
  return out;
}

bool FindAlgorithm(const std::string& name, AlgorithmInfo* out) {
  for (const auto& a : Algorithms())
    if (a.name == name) {
      *out = a;
      return true;
    }
  return false;
}

std::vector<std::string> AlgorithmNames() {
  std::vector<std::string> names;
  for (const auto& e : kRegistry) names.push_back(e.name);
  return names;
}

namespace {

const Entry* Find(const std::string& name, std::string* error) {
  for (const auto& e : kRegistry)
    if (name == e.name) return &e;
  *error = "unknown algorithm '" + name + "' (known: " + JoinNames(AlgorithmNames()) + ")";
  return nullptr;
}

// Checks the kernel: and model: sections against the entry's declarations.
bool Validate(const Entry& e, const LearnerSettings& settings, EffectiveParameters* eff,
              std::string* error) {
  *eff = EffectiveParameters();
  eff->backend = "none";
  return ValidateParams(KernelParamSpecs(), settings.kernel, "kernel", e.name, &eff->kernel,
                        error) &&
         ValidateParams(e.model_params(), settings.model, "model", e.name, &eff->model, error);
}

std::unique_ptr<TransitionModel> MakeModel(const Entry& e, const Mdp& mdp,
                                           const LearnerSettings& settings,
                                           EffectiveParameters* eff, std::string* error) {
  return e.make({e.name, mdp, eff->kernel, eff->model, settings.backend,
                 settings.backend_options, &eff->backend, &eff->backend_options},
                error);
}

}  // namespace

std::unique_ptr<Learner> MakeLearner(const std::string& name, const Mdp& mdp,
                                     const LearnerSettings& settings,
                                     EffectiveParameters* effective, std::string* error) {
  const Entry* e = Find(name, error);
  EffectiveParameters local;
  EffectiveParameters* eff = effective ? effective : &local;
  if (!e || !Validate(*e, settings, eff, error)) return nullptr;
  if (!e->make && !settings.backend_options.values().empty()) {
    *error = name + " has no backend: remove the backend: options";
    return nullptr;
  }
  if (!e->make)
    return e->learner({name, mdp, eff->kernel, eff->model, settings.backend, settings.gamma,
                       settings.planner},
                      error);
  auto model = MakeModel(*e, mdp, settings, eff, error);
  if (!model) return nullptr;
  return std::make_unique<PseudoMdpLearner>(mdp, std::move(model), settings.gamma,
                                            settings.planner);
}

std::unique_ptr<TransitionModel> MakeTransitionModel(const std::string& name, const Mdp& mdp,
                                                     const LearnerSettings& settings,
                                                     EffectiveParameters* effective,
                                                     std::string* error) {
  const Entry* e = Find(name, error);
  EffectiveParameters local;
  EffectiveParameters* eff = effective ? effective : &local;
  if (!e || !Validate(*e, settings, eff, error)) return nullptr;
  if (!e->make) {
    *error = name + " has no transition model (it plans on its own, not on a pseudo-MDP)";
    return nullptr;
  }
  return MakeModel(*e, mdp, settings, eff, error);
}

}  // namespace cmerl
