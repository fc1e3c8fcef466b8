// Conformance over every registered learner and MDP (in the manner of OpenSpiel's simulation
// test on every game): a new model or MDP gets these checks by its registry line alone.
//   - a model's weights keep the pseudo-MDP's contraction: every row ‖α‖₁ ≤ 1 (Lemma 3), finite
//     (learners without a model, PCME: finite action values, actions in range);
//   - all-actions weights equal per-action weights;
//   - the same seed gives the same run, bit for bit;
//   - noise-off stepping is deterministic;
//   - an out-of-range parameter is one line and exit 2 (each declared bound, crossed).
// Kernels are generic (scaling 1/range² per state dimension and action coordinate), data small
// (60 transitions), so every pair runs in well under a second or two.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "algorithms/common/kernel_config.h"
#include "algorithms/learners/registry.h"
#include "data/atomic_file.h"
#include "data/mdps/registry.h"
#include "pipelines/run/run_loop.h"
#include "pipelines/run/run_output.h"

namespace cmerl {
namespace {

std::unique_ptr<Mdp> Make(const std::string& name, bool noise) {
  std::string error;
  auto mdp = MakeMdp(name, noise, Params(), &error);
  EXPECT_NE(mdp, nullptr) << error;
  return mdp;
}

// 1/range² per state dimension (the box) and per action coordinate (over the action set).
LearnerSettings GenericSettings(const Mdp& mdp) {
  const Eigen::VectorXd range = mdp.StateUpper() - mdp.StateLower();
  const int ad = static_cast<int>(mdp.ActionValue(0).size());
  Eigen::VectorXd lo = mdp.ActionValue(0), hi = lo;
  for (int a = 1; a < mdp.NumActions(); ++a) {
    lo = lo.cwiseMin(mdp.ActionValue(a));
    hi = hi.cwiseMax(mdp.ActionValue(a));
  }
  std::vector<double> s, sa;
  for (int i = 0; i < mdp.StateDim(); ++i) s.push_back(1.0 / (range[i] * range[i]));
  sa = s;
  for (int j = 0; j < ad; ++j)
    sa.push_back(hi[j] > lo[j] ? 1.0 / ((hi[j] - lo[j]) * (hi[j] - lo[j])) : 1.0);
  LearnerSettings settings;
  settings.kernel.Set("state_scaling", s);
  settings.kernel.Set("state_action_scaling", sa);
  settings.planner.evaluation.mode = EvaluationMode::kAuto;
  return settings;
}

// The generic settings, and what a learner needs beyond them on this MDP: PCME's fixed grid of
// state features is for low-dimensional states (§4.3: the quadrocopter learns φ); the deep CMEs
// train a small network briefly.
LearnerSettings SettingsFor(const std::string& algorithm, const Mdp& mdp) {
  LearnerSettings settings = GenericSettings(mdp);
  AlgorithmInfo info;
  if (FindAlgorithm(algorithm, &info) && info.conformance) info.conformance(mdp, &settings.model);
  return settings;
}

Dataset RandomData(const Mdp& mdp, int episodes, int horizon, std::uint64_t seed) {
  Dataset data(mdp.StateDim());
  Rng rng(seed);
  const ConstantPolicy any(0);
  RolloutEpisodes(mdp, any, std::vector<double>(episodes, 1.0), horizon, 0.99, rng, &data);
  return data;
}

// A learner of `algorithm` after one update on `data`; null (and a test failure) otherwise.
std::unique_ptr<Learner> UpdatedLearner(const std::string& algorithm, const Mdp& mdp,
                                        const Dataset& data) {
  std::string error;
  auto learner = MakeLearner(algorithm, mdp, SettingsFor(algorithm, mdp), nullptr, &error);
  EXPECT_NE(learner, nullptr) << error;
  Rng rng(2);
  LearnerRecord record;
  if (!learner || !learner->Update(data, rng, &record, &error)) {
    ADD_FAILURE() << algorithm << ": " << error;
    return nullptr;
  }
  return learner;
}

// Rows `first` onwards of *states: uniform draws over the MDP's box (seeded, the same each call).
void FillWithBoxStates(const Mdp& mdp, Eigen::Index first, RowMatrix* states) {
  Rng draw(3);
  for (Eigen::Index i = first; i < states->rows(); ++i)
    for (int d = 0; d < mdp.StateDim(); ++d)
      (*states)(i, d) = Uniform(draw, mdp.StateLower()[d], mdp.StateUpper()[d]);
}

using Pair = std::tuple<std::string, std::string>;  // algorithm, MDP

class LearnerConformance : public ::testing::TestWithParam<Pair> {};

TEST_P(LearnerConformance, WeightsContractAndAllActionsEqualPerAction) {
  const auto& [algorithm, mdp_name] = GetParam();
  auto mdp = Make(mdp_name, true);
  ASSERT_NE(mdp, nullptr);
  const Dataset data = RandomData(*mdp, 3, 20, 1);
  const auto learner = UpdatedLearner(algorithm, *mdp, data);
  ASSERT_NE(learner, nullptr);
  const PseudoMdpGreedyPolicy* plan = learner->PseudoMdpPlan();
  AlgorithmInfo info;
  ASSERT_TRUE(FindAlgorithm(algorithm, &info));
  ASSERT_EQ(plan != nullptr, info.plans_pseudo_mdp);
  if (!plan) return;  // no weights to contract (ActionValuesAreFiniteAndTheGreedyActionsTheirMax)
  const TransitionModel& model = plan->model();
  // The support and random states of the box.
  RowMatrix states(model.Support().rows() + 20, mdp->StateDim());
  states.topRows(model.Support().rows()) = model.Support();
  FillWithBoxStates(*mdp, model.Support().rows(), &states);
  const auto all = model.WeightsAllActions(states, mdp->NumActions(), nullptr);
  ASSERT_EQ(static_cast<int>(all.size()), mdp->NumActions());
  for (int a = 0; a < mdp->NumActions(); ++a) {
    const WeightMatrix one = model.Weights(states, a);
    ASSERT_EQ(one.rows(), states.rows());
    ASSERT_EQ(one.cols(), model.Support().rows());
    const Eigen::MatrixXd x =
        one.is_sparse() ? Eigen::MatrixXd(one.sparse()) : Eigen::MatrixXd(one.dense());
    const Eigen::MatrixXd y =
        all[a].is_sparse() ? Eigen::MatrixXd(all[a].sparse()) : Eigen::MatrixXd(all[a].dense());
    EXPECT_TRUE(x.allFinite()) << "action " << a;
    // The same solve with a different number of right-hand sides: BLAS blocks it differently
    // and rounds differently: by up to 4.8e-12 on the quadrocopter's ill-conditioned systems on
    // an AVX-512 machine (earlier machines stayed within 1e-12); a wrong action or column order
    // differs by O(0.1).
    EXPECT_LE((x - y).cwiseAbs().maxCoeff(), 1e-9) << "action " << a;
    for (Eigen::Index i = 0; i < x.rows(); ++i)
      ASSERT_LE(x.row(i).lpNorm<1>(), 1.0 + 1e-9) << "action " << a << " row " << i;
  }
  const int act = learner->GreedyPolicy().Act(states.row(0).transpose());
  EXPECT_GE(act, 0);
  EXPECT_LT(act, mdp->NumActions());
}

// Every learner, whatever its shape: after an update its Q̂ is finite at the support of the
// data and at random states of the box, and its greedy policy picks a maximiser of that Q̂.
TEST_P(LearnerConformance, ActionValuesAreFiniteAndTheGreedyActionsTheirMax) {
  const auto& [algorithm, mdp_name] = GetParam();
  auto mdp = Make(mdp_name, true);
  ASSERT_NE(mdp, nullptr);
  const Dataset data = RandomData(*mdp, 3, 20, 1);
  const auto learner = UpdatedLearner(algorithm, *mdp, data);
  ASSERT_NE(learner, nullptr);
  RowMatrix states(data.size() + 20, mdp->StateDim());
  for (int i = 0; i < data.size(); ++i) states.row(i) = data.state(i).transpose();
  FillWithBoxStates(*mdp, data.size(), &states);
  const Eigen::MatrixXd q = learner->ActionValues(states);
  ASSERT_EQ(q.rows(), states.rows());
  ASSERT_EQ(q.cols(), mdp->NumActions());
  EXPECT_TRUE(q.allFinite());
  const std::vector<int> greedy = learner->GreedyPolicy().ActMany(states);
  ASSERT_EQ(static_cast<Eigen::Index>(greedy.size()), states.rows());
  for (Eigen::Index i = 0; i < states.rows(); ++i) {
    ASSERT_GE(greedy[i], 0);
    ASSERT_LT(greedy[i], mdp->NumActions());
    // A maximiser, up to the rounding of a Q̂ computed in another order (float networks).
    EXPECT_GE(q(i, greedy[i]), q.row(i).maxCoeff() - 1e-6 * (1.0 + std::abs(q.row(i).maxCoeff())))
        << "state " << i << ": action " << greedy[i];
  }
}

TEST_P(LearnerConformance, TheSameSeedGivesTheSameRun) {
  const auto& [algorithm, mdp_name] = GetParam();
  auto mdp = Make(mdp_name, true);
  ASSERT_NE(mdp, nullptr);
  LoopOptions loop;
  loop.iterations = 2;
  loop.horizon = 15;
  loop.eval_episodes = 2;
  RunResult runs[2];
  std::string error;
  for (auto& r : runs) {
    auto learner = MakeLearner(algorithm, *mdp, SettingsFor(algorithm, *mdp), nullptr, &error);
    ASSERT_NE(learner, nullptr) << error;
    ASSERT_TRUE(
        RunLearnerLoop(*mdp, *learner, loop, Dataset(mdp->StateDim()), 5, nullptr, &r, &error))
        << error;
  }
  ASSERT_EQ(runs[0].data.size(), runs[1].data.size());
  for (int i = 0; i < runs[0].data.size(); ++i) {
    ASSERT_EQ(runs[0].data.state(i), runs[1].data.state(i));
    ASSERT_EQ(runs[0].data.actions()[i], runs[1].data.actions()[i]);
  }
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(runs[0].iterations[k].mean_return, runs[1].iterations[k].mean_return);
    EXPECT_EQ(runs[0].iterations[k].fit.bandwidth, runs[1].iterations[k].fit.bandwidth);
    EXPECT_EQ(runs[0].iterations[k].plan.max_residual, runs[1].iterations[k].plan.max_residual);
  }
}

// A run killed after iteration 3 and resumed from its checkpoint (Learner::Resume replays the
// learner's updates) ends as a run never stopped: the same results rows and transitions, bit
// for bit, over two iterations learnt after the resume. Stopping after 3 puts a fit that does
// not relearn (relearn_at 1, 2, 5) right after the resume, so what a replay restores of an
// earlier relearn (σ_SA, λ, a grown system) is what the next fit reads. Every learner, on
// mountain car: what is restored (records, transitions, engines, the learner's replayed
// updates) does not depend on the MDP, and the quadrocopter's 81 and 169 actions make each run
// slow.
class ResumeConformance : public ::testing::TestWithParam<std::string> {};

TEST_P(ResumeConformance, AResumedRunEqualsARunNeverStopped) {
  const std::string algorithm = GetParam(), mdp_name = "mountain_car";
  auto mdp = Make(mdp_name, true);
  ASSERT_NE(mdp, nullptr);
  LoopOptions loop;
  loop.horizon = 15;
  loop.eval_episodes = 2;
  const auto run = [&](int iterations, const Checkpointing* checkpointing, RunResult* r) {
    std::string error;
    auto learner = MakeLearner(algorithm, *mdp, SettingsFor(algorithm, *mdp), nullptr, &error);
    ASSERT_NE(learner, nullptr) << error;
    LoopOptions l = loop;
    l.iterations = iterations;
    ASSERT_TRUE(RunLearnerLoop(*mdp, *learner, l, Dataset(mdp->StateDim()), 5, nullptr, r,
                               &error, checkpointing))
        << error;
  };
  const std::string dir = ::testing::TempDir() + "resume_" + algorithm + "_" + mdp_name;
  std::filesystem::create_directories(dir);
  const Checkpointing checkpointing{dir + "/checkpoint.bin", "conformance", nullptr};
  std::filesystem::remove(checkpointing.path);
  RunResult straight, stopped, resumed;
  run(5, nullptr, &straight);
  run(3, &checkpointing, &stopped);  // its checkpoint stays: as if killed in iteration 4
  run(5, &checkpointing, &resumed);
  EXPECT_EQ(stopped.resumed_after, 0);
  EXPECT_EQ(resumed.resumed_after, 3);
  const RunConfig c;
  EXPECT_EQ(ResultsCsv(c, resumed), ResultsCsv(c, straight));
  ASSERT_EQ(resumed.data.size(), straight.data.size());
  for (int i = 0; i < straight.data.size(); ++i) {
    ASSERT_EQ(resumed.data.state(i), straight.data.state(i)) << i;
    ASSERT_EQ(resumed.data.actions()[i], straight.data.actions()[i]) << i;
    ASSERT_EQ(resumed.data.rewards()[i], straight.data.rewards()[i]) << i;
    ASSERT_EQ(resumed.data.next_state(i), straight.data.next_state(i)) << i;
  }
  std::filesystem::remove_all(dir);
}

std::vector<Pair> Pairs() {
  std::vector<Pair> out;
  for (const auto& a : AlgorithmNames())
    for (const auto& m : MdpNames()) out.emplace_back(a, m);
  return out;
}

INSTANTIATE_TEST_SUITE_P(Registry, LearnerConformance, ::testing::ValuesIn(Pairs()),
                         [](const auto& info) {
                           return std::get<0>(info.param) + "_on_" + std::get<1>(info.param);
                         });

INSTANTIATE_TEST_SUITE_P(Registry, ResumeConformance, ::testing::ValuesIn(AlgorithmNames()),
                         [](const auto& info) { return info.param; });

class MdpConformance : public ::testing::TestWithParam<std::string> {};

TEST_P(MdpConformance, NoiseOffSteppingIsDeterministic) {
  auto mdp = Make(GetParam(), false);
  ASSERT_NE(mdp, nullptr);
  Rng a(1), b(99);
  State s = mdp->Reset(a), t = mdp->Reset(b);
  ASSERT_EQ(s, t);
  for (int step = 0; step < 12; ++step) {
    const int action = step % mdp->NumActions();
    s = mdp->Step(s, action, a);
    t = mdp->Step(t, action, b);
    ASSERT_EQ(s, t) << "step " << step;
    ASSERT_TRUE(s.allFinite());
  }
  // And with noise the draws matter (the switch is real).
  auto noisy = Make(GetParam(), true);
  Rng c(1), d(99);
  EXPECT_NE(noisy->Step(noisy->Reset(c), 0, c), noisy->Step(noisy->Reset(d), 0, d));
}

// Noisy random episodes stay in the MDP's box (what grid DP, the figures, DQN's and the deep
// CMEs' input scaling and every learner's random states assume), wrapped coordinates included,
// and earn finite rewards.
TEST_P(MdpConformance, StatesStayInTheBoxAndRewardsAreFinite) {
  auto mdp = Make(GetParam(), true);
  ASSERT_NE(mdp, nullptr);
  const Eigen::VectorXd lo = mdp->StateLower(), hi = mdp->StateUpper();
  // One known exception: cart-pole's θ̇ is not clamped by its dynamics, and random actions take
  // it past the box's ±10 (to −10.86 at step 48 of the first episode here). Widening the box
  // changes DQN's and the deep CMEs' input scaling and the grid-DP optimum, so every stored
  // cart-pole result of theirs; until then this test shows the excursion is real.
  const bool cart_pole_velocity = GetParam() == "cart_pole";
  double widest = 0.0;
  Rng rng(5);
  int steps = 0;
  for (int episode = 0; episode < 20; ++episode) {
    State s = mdp->Reset(rng);
    for (int t = 0; t < 100; ++t, ++steps) {
      for (int d = 0; d < mdp->StateDim(); ++d) {
        if (cart_pole_velocity && d == 1) {
          widest = std::max(widest, std::abs(s[d]));
          continue;
        }
        ASSERT_TRUE(s[d] >= lo[d] && s[d] <= hi[d])
            << "episode " << episode << " step " << t << ": s[" << d << "] = " << s[d]
            << " outside [" << lo[d] << ", " << hi[d] << "]";
      }
      if (mdp->IsAbsorbing(s)) break;
      const int a = UniformInt(rng, 0, mdp->NumActions() - 1);
      ASSERT_TRUE(std::isfinite(mdp->Reward(s, a))) << "episode " << episode << " step " << t;
      s = mdp->Step(s, a, rng);
    }
  }
  EXPECT_GT(steps, 100);
  if (cart_pole_velocity) {
    EXPECT_GT(widest, hi[1]) << "the box holds θ̇ now: drop the exception";
  }
}

TEST_P(MdpConformance, AnUnknownParameterIsOneLine) {
  Params p;
  p.Set("no_such_parameter", 1.0);
  std::string error;
  EXPECT_EQ(MakeMdp(GetParam(), true, p, &error), nullptr);
  EXPECT_NE(error.find("no_such_parameter"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
}

// Every declared parameter of every MDP: its default builds the MDP, and a value past each
// declared bound is one line naming the key.
TEST_P(MdpConformance, EveryDeclaredBoundIsOneLine) {
  const ParamSpecs specs = MdpParamSpecs(GetParam());
  ASSERT_FALSE(specs.empty());
  std::string error;
  for (const auto& s : specs) {
    SCOPED_TRACE(s.name);
    Params defaults;
    if (!s.fallback.empty()) defaults.Set(s.name, s.fallback);
    EXPECT_NE(MakeMdp(GetParam(), true, defaults, &error), nullptr) << error;
    for (const bool below : {true, false}) {
      const double bound = below ? s.lower : s.upper;
      if (!std::isfinite(bound)) continue;
      const bool open = below ? s.lower_open : s.upper_open;
      const double past = open ? bound : bound + (below ? -1.0 : 1.0);
      Params bad;
      bad.Set(s.name, std::vector<double>(std::max<size_t>(1, s.fallback.size()), past));
      EXPECT_EQ(MakeMdp(GetParam(), true, bad, &error), nullptr);
      EXPECT_NE(error.find("mdp." + s.name), std::string::npos) << error;
      EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Registry, MdpConformance, ::testing::ValuesIn(MdpNames()));

// Every declared bound of every algorithm's model: section and of the kernel: section, crossed
// on the command line (lower bounds below, upper bounds above): one line, exit 2, no output.
TEST(ParameterConformance, OutOfRangeIsOneLineAndExitTwo) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "cmerl_conformance_params";
  fs::create_directories(dir);
  const std::string config = (dir / "c.yaml").string();
  const std::string kernel = "state_scaling: [1, 100], state_action_scaling: [1, 100, 0.04]";
  int crossed = 0;
  auto cross = [&](const std::string& algorithm, const std::string& section, const ParamSpec& spec,
                   double bad) {
    const std::string value = spec.kind == ParamKind::kList ? "[" + std::to_string(bad) + ", " +
                                                                  std::to_string(bad) + ", " +
                                                                  std::to_string(bad) + "]"
                                                            : std::to_string(bad);
    std::ofstream out(config);
    out << "algorithm: " << algorithm << "\niterations: 50\nmdp: {name: mountain_car}\n";
    if (section == "kernel")
      out << "kernel: {" << kernel << ", " << spec.name << ": " << value << "}\n";
    else
      out << "kernel: {" << kernel << "}\nmodel: {" << spec.name << ": " << value << "}\n";
    out.close();
    const std::string err = (dir / "err").string();
    const int status = std::system((std::string(CMERL_BINARY) + " run --config " + config +
                                    " --out " + (dir / "out").string() + " 2>" + err)
                                       .c_str());
    const std::string text = ReadFileText(err);
    EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 2) << algorithm << " " << spec.name;
    EXPECT_NE(text.find(section + "." + spec.name + " must be"), std::string::npos)
        << algorithm << ": " << text;
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
    EXPECT_FALSE(fs::exists(dir / "out"));  // checked before any output location is made
    ++crossed;
  };
  auto bounds = [](const ParamSpec& spec) {
    std::vector<double> bad;
    if (std::isfinite(spec.lower)) bad.push_back(spec.lower - (spec.lower_open ? 0.0 : 1.0));
    if (std::isfinite(spec.upper)) bad.push_back(spec.upper + (spec.upper_open ? 0.0 : 1.0));
    return bad;
  };
  for (const auto& info : Algorithms())
    for (const auto& spec : info.model)
      for (double bad : bounds(spec)) cross(info.name, "model", spec, bad);
  for (const auto& spec : KernelParamSpecs())
    if (spec.name == "state_bandwidth")  // the scalings' lengths are checked against the MDP
      for (double bad : bounds(spec)) cross("ks", "kernel", spec, bad);
  EXPECT_GT(crossed, 40);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace cmerl
