// Integration tests of the `cmerl` command line's contract: bad input gets one line on stderr,
// a non-zero exit and no results file; a fixed seed gives byte-identical results.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "data/atomic_file.h"

namespace {

namespace fs = std::filesystem;

struct Output {
  int exit_code = -1;
  std::string out, err;
};

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("cmerl_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  Output Run(const std::string& args, const std::string& env = "",
             const std::string& binary = CMERL_BINARY) {
    const std::string out = (dir_ / "stdout").string(), err = (dir_ / "stderr").string();
    const std::string cmd = env + " " + binary + " " + args + " >" + out + " 2>" + err;
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, cmerl::ReadFileText(out), cmerl::ReadFileText(err)};
  }

  std::string WriteConfig(const std::string& name, const std::string& yaml) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << yaml;
    return p.string();
  }

  // A small, fast, valid KS run on mountain car.
  std::string SmallConfig(const std::string& extra = "") {
    return "algorithm: ks\nseed: 3\niterations: 3\n"
           "mdp: {name: mountain_car, noise: true, action_repeat: 4}\n"
           "kernel: {state_scaling: [1, 100], state_action_scaling: [1, 100, 0.04], "
           "state_bandwidth: 0.5}\n"
           "loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 5}\n"
           "planner: {evaluation: direct}\n" +
           extra;
  }

  // The contract for bad input: exit non-zero, exactly one line naming the problem, no files.
  void ExpectBadInput(const std::string& args, const std::string& message,
                      const std::string& env = "", const std::string& binary = CMERL_BINARY) {
    const fs::path out = dir_ / "out";
    fs::remove_all(out);
    const Output o = Run(args + " --out " + out.string(), env, binary);
    EXPECT_NE(o.exit_code, 0) << args;
    EXPECT_NE(o.err.find(message), std::string::npos) << "stderr: " << o.err;
    EXPECT_EQ(o.err.rfind("cmerl: error: ", 0), 0u) << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << "one line: " << o.err;
    EXPECT_FALSE(fs::exists(out / "results.csv"));
    EXPECT_FALSE(fs::exists(out / "manifest.json"));
  }

  // An experiments folder holding one small mountain-car experiment `tiny` with KS runs.
  fs::path TinyExperiments(const std::string& runs, const std::string& profiles,
                           const std::string& loop = "") {
    const fs::path exps = dir_ / "experiments";
    fs::create_directories(exps);
    std::ofstream(exps / "tiny.yaml")
        << "id: tiny\ntitle: t\nthesis_figure: '3.1'\nreference_return: 40\n"
           "reference_grid_points: 0\n"
           "base: {mdp: {name: mountain_car}, kernel: {state_scaling: [1, 100], "
           "state_action_scaling: [1, 100, 0.04], state_bandwidth: 0.5}" + loop + "}\n"
           "runs: " + runs + "\nprofiles: " + profiles + "\n";
    return exps;
  }

  fs::path dir_;
};

TEST_F(Cli, HelpAndVersionAndList) {
  const Output help = Run("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("simulate"), std::string::npos);
  EXPECT_NE(help.out.find("reproduce"), std::string::npos);
  const Output v = Run("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_EQ(v.out.rfind("cmerl ", 0), 0u);
  const Output mdps = Run("list mdps");
  EXPECT_EQ(mdps.out, "mountain_car\ncart_pole\nquad_navigation\nquad_holding\n");
  const Output algs = Run("list algorithms");
  EXPECT_EQ(algs.out.rfind("ks\t", 0), 0u);
  EXPECT_NE(algs.out.find("\nkbrl\t"), std::string::npos);
  EXPECT_NE(algs.out.find("\ncme_schur_l1proj\t"), std::string::npos);
  EXPECT_EQ(Run("list backends").out,
            "eigen\tkernel system (cme*)\nlapack\tkernel system (cme*)\nschur\tkernel system "
            "(cme*)\ncholmod\tkernel system (cme*), approximate\nincomplete_cholesky\tkernel "
            "system (cme*), approximate\neigen\tleast squares (flam_admm)\nceres\tleast squares "
            "(flam_admm)\ncoordinate_descent\tlasso (ccme*: the compression set and LassoSparse)\n"
            "homotopy\tlasso (ccme*: the compression set and LassoSparse)\n"
            "admm\tlasso (ccme*: the compression set and LassoSparse)\nadmm_ceres\tlasso (ccme*: the "
            "compression set and LassoSparse)\n");
  const Output exps = Run("list experiments");
  EXPECT_NE(exps.out.find("fig3_1"), std::string::npos);
  EXPECT_NE(Run("list nonsense").exit_code, 0);
  const Output opt = Run("optimum --mdp cart_pole --points 61 --noise-samples 0 --episodes 3");
  EXPECT_EQ(opt.exit_code, 0) << opt.err;
  EXPECT_NE(opt.out.find("noise-off grid-DP optimum"), std::string::npos);
}

// The quadrocopter tasks simulate; the grid-DP optimum refuses their 13-d state in one line, and
// an experiment with `reference_grid_points: 0` reproduces without one.
TEST_F(Cli, QuadrocopterSimulatesAndHasNoGridOptimum) {
  for (const std::string mdp : {"quad_navigation", "quad_holding"}) {
    const Output a = Run("simulate --mdp " + mdp + " --steps 3 --noise off --policy 1");
    ASSERT_EQ(a.exit_code, 0) << a.err;
    EXPECT_EQ(a.out, Run("simulate --mdp " + mdp + " --steps 3 --noise off --policy 1 --seed 9").out);
    EXPECT_EQ(std::count(a.out.begin(), a.out.end(), '\n'), 4);
    const Output opt = Run("optimum --mdp " + mdp);
    EXPECT_NE(opt.exit_code, 0);
    EXPECT_NE(opt.err.find("grid DP: " + mdp + " has 13 state dimensions"), std::string::npos)
        << opt.err;
    EXPECT_EQ(std::count(opt.err.begin(), opt.err.end(), '\n'), 1) << opt.err;
  }
  const fs::path exps = dir_ / "experiments";
  fs::create_directories(exps);
  std::ofstream(exps / "quad_tiny.yaml")
      << "id: quad_tiny\ntitle: t\nthesis_figure: '7.3'\nreference_return: 45\n"
         "reference_grid_points: 0\n"
         "base:\n  mdp: {name: quad_navigation, noise: true}\n"
         "  kernel: {state_scaling: [0.2, 0.2, 0.2, 0.01, 0.01, 0.01, 1, 1, 1, 0.01, 0.01, 0.01, 0],"
         " state_action_scaling: [0.2, 0.2, 0.2, 0.01, 0.01, 0.01, 1, 1, 1, 0.01, 0.01, 0.01, 0,"
         " 0.01, 0.01, 0.01], state_bandwidth: 1.0}\n"
         "  model: {bandwidth: 0.3}\n"
         "  loop: {horizon: 20, gamma: 0.99, epsilon: 0.3, eval_episodes: 2}\n"
         "  planner: {evaluation: direct}\n"
         "runs:\n  - {name: ks, config: {algorithm: ks}}\n"
         "profiles:\n  quick: {seeds: 1, iterations: 1}\n";
  const Output r = Run("reproduce --only quad_tiny --results " + (dir_ / "res").string() +
                           " --reports " + (dir_ / "rep").string(),
                       "CMERL_EXPERIMENTS=" + exps.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  bool found = false;
  for (const auto& f : fs::recursive_directory_iterator(dir_ / "res")) {
    if (f.path().filename() != "experiment.json") continue;
    found = true;
    const std::string json = cmerl::ReadFileText(f.path());
    EXPECT_EQ(json.find("optimal_return"), std::string::npos) << json;
    EXPECT_NE(json.find("\"reference_return\": 45"), std::string::npos) << json;
  }
  EXPECT_TRUE(found);
}

TEST_F(Cli, SimulateWritesTheContractCsvAndIsDeterministicWithNoiseOff) {
  const Output a = Run("simulate --mdp mountain_car --steps 4 --seed 1 --noise off --policy 2");
  const Output b = Run("simulate --mdp mountain_car --steps 4 --seed 99 --noise off --policy 2");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  std::istringstream lines(a.out);
  std::string header, first;
  std::getline(lines, header);
  std::getline(lines, first);
  EXPECT_EQ(header, "t,s0,s1,a,r,s'0,s'1");
  EXPECT_EQ(first.rfind("0,-0.5,0,2,", 0), 0u) << first;
  EXPECT_EQ(std::count(a.out.begin(), a.out.end(), '\n'), 5);
  const Output noisy1 = Run("simulate --mdp cart_pole --steps 4 --seed 1");
  const Output noisy2 = Run("simulate --mdp cart_pole --steps 4 --seed 2");
  EXPECT_NE(noisy1.out, noisy2.out);
  EXPECT_EQ(noisy1.out, Run("simulate --mdp cart_pole --steps 4 --seed 1").out);
}

TEST_F(Cli, SimulateBadInput) {
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"simulate --mdp nope", "unknown MDP 'nope'"},
           {"simulate --mdp cart_pole --policy 7", "--policy must be"},
           {"simulate --mdp cart_pole --noise maybe", "--noise must be on or off"},
           {"simulate --mdp mountain_car --set action_repeat=0", "action_repeat must be >= 1"},
           {"simulate", "--mdp is required"}}) {
    const Output o = Run(args);
    EXPECT_NE(o.exit_code, 0) << args;
    EXPECT_NE(o.err.find(message), std::string::npos) << args << ": " << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  }
}

TEST_F(Cli, RunIsByteIdenticalForAFixedSeed) {
  const std::string config = WriteConfig("ok.yaml", SmallConfig());
  const fs::path a = dir_ / "a", b = dir_ / "b", c = dir_ / "c";
  ASSERT_EQ(Run("run --quiet --config " + config + " --out " + a.string()).exit_code, 0);
  ASSERT_EQ(Run("run --quiet --config " + config + " --out " + b.string()).exit_code, 0);
  ASSERT_EQ(Run("run --quiet --config " + config + " --set seed=4 --out " + c.string()).exit_code, 0);
  const std::string ra = cmerl::ReadFileText(a / "results.csv");
  EXPECT_EQ(ra, cmerl::ReadFileText(b / "results.csv"));
  EXPECT_EQ(cmerl::ReadFileText(a / "dataset.csv"), cmerl::ReadFileText(b / "dataset.csv"));
  EXPECT_NE(ra, cmerl::ReadFileText(c / "results.csv"));
  // The contract's columns, a row per iteration.
  EXPECT_EQ(ra.rfind("experiment,algorithm,mdp,seed,iteration,samples,return,", 0), 0u);
  EXPECT_EQ(std::count(ra.begin(), ra.end(), '\n'), 4);
  const std::string timings = cmerl::ReadFileText(a / "timings.csv");
  EXPECT_NE(timings.find("model_seconds,planning_seconds,iteration_seconds"), std::string::npos);
  const std::string manifest = cmerl::ReadFileText(a / "manifest.json");
  for (const char* key : {"\"config_hash\"", "\"config_yaml\"", "\"code_version\"", "\"backend\"",
                          "\"machine\""})
    EXPECT_NE(manifest.find(key), std::string::npos) << key;
  for (const auto& e : fs::directory_iterator(a))
    EXPECT_NE(e.path().extension(), ".tmp") << "a temporary file survived: " << e.path();
}

// A run killed with SIGKILL inside an iteration, then called again with the same
// config and --out, resumes after its last finished iteration and writes the bytes of a run
// never stopped. FLAM-ADMM, whose resume restores σ_SA and the fit count instead of re-solving.
TEST_F(Cli, ARunKilledInsideAnIterationResumesWithTheSameBytes) {
  const std::string config = WriteConfig(
      "flam.yaml",
      "algorithm: flam_admm\nseed: 3\niterations: 3\n"
      "mdp: {name: mountain_car, noise: true, action_repeat: 5}\n"
      "kernel: {state_scaling: [1, 100], state_action_scaling: [1, 100, 0.04], "
      "state_bandwidth: 0.5}\n"
      "model: {bandwidth: 0.2}\n"
      "loop: {horizon: 50, gamma: 0.99, epsilon: 0.3, eval_episodes: 5}\n"
      "planner: {evaluation: direct}\n");
  const fs::path straight = dir_ / "straight", killed = dir_ / "killed";
  ASSERT_EQ(Run("run --quiet --config " + config + " --out " + straight.string()).exit_code, 0);

  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    execl(CMERL_BINARY, CMERL_BINARY, "run", "--quiet", "--config", config.c_str(), "--out",
          killed.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // The checkpoint appears when iteration 1 ends; the kill lands in iteration 2 (its fit takes
  // about a second), before any results file.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(2);
  while (!fs::exists(killed / "checkpoint.bin") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_TRUE(fs::exists(killed / "checkpoint.bin"));
  ASSERT_FALSE(fs::exists(killed / "results.csv")) << "the run ended before the kill";
  // A kill inside a checkpoint's write leaves its temporary (seen in CI): the finished run
  // removes such orphans.
  const fs::path orphan = killed / "checkpoint.bin.host.1.0.tmp";
  std::ofstream(orphan) << "partial";

  const Output resumed = Run("run --config " + config + " --out " + killed.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("resuming after iteration 1 of 3"), std::string::npos) << resumed.err;
  EXPECT_EQ(resumed.err.find("iter  1/3"), std::string::npos) << "iteration 1 ran again";
  for (const char* file : {"results.csv", "dataset.csv"})
    EXPECT_EQ(cmerl::ReadFileText((killed / file).string()),
              cmerl::ReadFileText((straight / file).string()))
        << file;
  EXPECT_NE(cmerl::ReadFileText((killed / "manifest.json").string())
                .find("\"resumed_after_iteration\": 1"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(killed / "checkpoint.bin"));  // complete: nothing left to resume
  EXPECT_FALSE(fs::exists(orphan));
  // run.log: both attempts, each iteration's line once, in order: 1 (killed run), the resume,
  // 2, 3, and the end. The uninterrupted run's log has the same lines but the resume.
  const std::string log = cmerl::ReadFileText((killed / "run.log").string());
  const size_t first = log.find("iter  1/3"), resume = log.find("resuming after iteration 1 of 3"),
               second = log.find("iter  2/3"), third = log.find("iter  3/3"),
               done = log.find("\nfinished\n");
  ASSERT_NE(first, std::string::npos) << log;
  EXPECT_LT(first, resume) << log;
  EXPECT_LT(resume, second) << log;
  EXPECT_LT(second, third) << log;
  EXPECT_LT(third, done) << log;
  EXPECT_EQ(log.find("iter  1/3", first + 1), std::string::npos) << log;
  const std::string straight_log = cmerl::ReadFileText((straight / "run.log").string());
  EXPECT_EQ(straight_log.find("resuming"), std::string::npos) << straight_log;
  EXPECT_NE(straight_log.find("iter  3/3"), std::string::npos) << straight_log;
}

TEST_F(Cli, RunBadInputIsOneLineAndNoResults) {
  const std::string ok = SmallConfig();
  ExpectBadInput("run --config " + WriteConfig("mdp.yaml", SmallConfig() + "") +
                     " --set mdp.name=moon_car",
                 "unknown MDP 'moon_car'");
  ExpectBadInput("run --config " + WriteConfig("alg.yaml", ok) + " --set algorithm=cme9",
                 "unknown algorithm 'cme9'");
  ExpectBadInput("run --config " + WriteConfig("bad.yaml", "algorithm: ks\nmdp: {name: [\n"),
                 "malformed YAML");
  ExpectBadInput("run --config " +
                     WriteConfig("missing.yaml", "seed: 1\nmdp: {name: mountain_car}\n"),
                 "missing key 'algorithm'");
  ExpectBadInput("run --config " + WriteConfig("bw0.yaml", ok) + " --set model.bandwidth=0",
                 "model.bandwidth must be > 0, got 0");
  ExpectBadInput("run --config " + WriteConfig("bwneg.yaml", ok) + " --set model.bandwidth=-0.5",
                 "model.bandwidth must be > 0, got -0.5");
  // Sections stay apart: a bandwidth under kernel: is not σ_SA.
  ExpectBadInput("run --config " + WriteConfig("kbw.yaml", ok) + " --set kernel.bandwidth=0.2",
                 "unknown key 'kernel.bandwidth' for ks");
  ExpectBadInput("run --config " + WriteConfig("gamma.yaml", ok) + " --set loop.gamma=1",
                 "loop.gamma must be in [0, 1)");
  ExpectBadInput("run --config " + WriteConfig("gamma2.yaml", ok) + " --set loop.gamma=-0.1",
                 "loop.gamma must be in [0, 1)");
  ExpectBadInput("run --config " + WriteConfig("h0.yaml", ok) + " --set loop.horizon=0",
                 "loop.horizon must be >= 1");
  ExpectBadInput("run --config " + WriteConfig("key.yaml", ok + "colour: blue\n"),
                 "unknown key 'colour'");
  ExpectBadInput("run --config " + WriteConfig("nan.yaml", ok) + " --set model.bandwidth=.nan",
                 "expected a number");
  ExpectBadInput("run --config /nonexistent.yaml", "cannot read config");
  // Found by fuzzing: a seed beyond uint64's range was converted (undefined behaviour).
  ExpectBadInput("run --config " + WriteConfig("seedbig.yaml", ok) + " --set seed=3.5e116",
                 "seed must be a non-negative integer up to 2^53, got 3.5e+116");
  // Within its bound but meaningless on the data: every kernel value between two points is 0,
  // so the CME's weights vanish between them; caught where the data meet the setting. (For KS
  // such a σ is the nearest-neighbour limit: value_error_test uses it.)
  ExpectBadInput("run --config " + WriteConfig("cmetiny.yaml", ok) +
                     " --set algorithm=cme_schur --set model.bandwidth=1e-300"
                     " --set model.regulariser=0.01",
                 "model.bandwidth=1e-300: every off-diagonal kernel value of the data underflows");
  // A regulariser that swamps the kernel: n*lambda far above the Gram matrix's largest
  // eigenvalue (at most n), so every weight is shrunk to nothing.
  ExpectBadInput("run --config " + WriteConfig("cmeridge.yaml", ok) +
                     " --set algorithm=cme_schur --set model.bandwidth=0.3"
                     " --set model.regulariser=1e9",
                 "model.regulariser=1e+09: the ridge n*lambda = ");
  // A planner tolerance below the rounding floor of the values: no evaluation could meet it.
  ExpectBadInput("run --config " + WriteConfig("tol.yaml", ok) +
                     " --set algorithm=cme_schur --set planner.evaluation=tolerance"
                     " --set planner.tolerance=1e-300",
                 "planner.tolerance=1e-300 is below the rounding floor");
  // Within its bound (>= 0) but meaningless: a kernel that sees no state coordinate.
  ExpectBadInput("run --config " + WriteConfig("scale0.yaml", ok) +
                     " --set kernel.state_scaling=[0,0]",
                 "kernel.state_scaling: every state entry is 0, so the kernel is 1 between any "
                 "two states");
  // Backends and their options by name (a CME config: KS solves no system).
  const std::string cme = "algorithm: cme_schur_l1proj\nseed: 1\niterations: 1\n"
                          "mdp: {name: cart_pole}\nkernel: {state_scaling: [1, 0.25], "
                          "state_action_scaling: [1, 0.25, 0.0001]}\n";
  ExpectBadInput("run --config " + WriteConfig("be.yaml", cme + "backend: cholmod9\n"),
                 "unknown backend 'cholmod9' for cme_schur_l1proj");
  ExpectBadInput("run --config " +
                     WriteConfig("be2.yaml", cme + "backend: {name: cholmod, rank_cap: 5}\n"),
                 "unknown key 'backend.rank_cap' for backend cholmod (known: taper_radius)");
  ExpectBadInput("run --config " +
                     WriteConfig("be3.yaml", cme + "backend: {name: cholmod, taper_radius: 0}\n"),
                 "backend.taper_radius must be > 0, got 0");
  ExpectBadInput("run --config " + WriteConfig("be4.yaml", cme +
                                                   "backend: {name: incomplete_cholesky, "
                                                   "rank_cap: 0}\n"),
                 "backend.rank_cap must be >= 1, got 0");
  ExpectBadInput("run --config " + WriteConfig("be5.yaml", cme + "backend: {taper_radius: 2}\n"),
                 "missing key 'backend.name'");
  ExpectBadInput("run --config " + WriteConfig("flag.yaml", ok) + " --frobnicate", "frobnicate");
  // A NaN in a loaded dataset.
  const fs::path data = dir_ / "nan.csv";
  std::ofstream(data) << "s0,s1,a,r,s'0,s'1\n-0.5,0,1,0.1,-0.49,0.001\n-0.49,nan,1,0.1,-0.48,0\n";
  ExpectBadInput("run --config " + WriteConfig("data.yaml", ok + "data: {initial: " +
                                                                data.string() + "}\n"),
                 "nan.csv:3: non-finite value");
}

// Output locations are checked before the first iteration: an existing regular file and a
// path under /proc (refused at write time, even to root) fail in one line, with no progress
// line (none of the 50 iterations ran) and exit 2. The same for reproduce and report.
TEST_F(Cli, UnwritableOutputFailsBeforeComputing) {
  const std::string config = WriteConfig("long.yaml", SmallConfig());
  const fs::path file = dir_ / "a_file";
  std::ofstream(file) << "x";
  const fs::path exps = dir_ / "experiments";
  fs::create_directories(exps);
  std::ofstream(exps / "tiny.yaml")
      << "id: tiny\ntitle: t\nthesis_figure: '3.1'\nreference_return: 40\n"
         "base: {mdp: {name: mountain_car}}\nruns: [{name: ks, config: {algorithm: ks}}]\n"
         "profiles: {quick: {seeds: 1, iterations: 50}}\n";
  const std::string env = "CMERL_EXPERIMENTS=" + exps.string();
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"run --config " + config + " --set iterations=50 --out " + file.string(),
            "--out: cannot create " + file.string() + ": it exists and is not a directory"},
           {"run --config " + config + " --set iterations=50 --out /proc/cmerl_out",
            "--out: cannot create /proc/cmerl_out"},
           {"run --config " + config + " --set iterations=50 --out " + (file / "sub").string(),
            "--out: cannot create"},
           {"reproduce --only tiny --results " + file.string() + " --reports " +
                (dir_ / "rep").string(),
            "--results: cannot create " + file.string()},
           {"reproduce --only tiny --results " + (dir_ / "res").string() +
                " --reports /proc/cmerl_rep",
            "--reports: cannot create /proc/cmerl_rep"},
           {"report --results " + (dir_ / "res").string() + " --out " + file.string(),
            "--out: cannot create " + file.string()}}) {
    const Output o = Run(args, env);
    EXPECT_EQ(o.exit_code, 2) << args << ": " << o.err;
    EXPECT_EQ(o.err.rfind("cmerl: error: " + message, 0), 0u) << args << ": " << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << args << ": " << o.err;
    EXPECT_EQ(o.out.find("runs,"), std::string::npos) << args << ": " << o.out;
  }
  EXPECT_FALSE(fs::exists(dir_ / "res" / "quick"));
}

// The executors' bad input: an unknown executor, and Slurm asked for where it is not installed
// (PATH without sbatch). One line each, nothing run.
TEST_F(Cli, ExecutorBadInputIsOneLine) {
  const fs::path exps = dir_ / "experiments";
  fs::create_directories(exps);
  std::ofstream(exps / "tiny.yaml")
      << "id: tiny\ntitle: t\nthesis_figure: '3.1'\nreference_return: 40\n"
         "base: {mdp: {name: mountain_car}, kernel: {state_scaling: [1, 100], "
         "state_action_scaling: [1, 100, 0.04], state_bandwidth: 0.5}}\n"
         "runs: [{name: ks, config: {algorithm: ks}}]\n"
         "profiles: {quick: {seeds: 1, iterations: 50}}\n";
  const std::string args = "reproduce --only tiny --results " + (dir_ / "res").string() +
                           " --reports " + (dir_ / "rep").string();
  for (const auto& [extra, env, message] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {" --executor pbs", "", "--executor must be local or slurm, got 'pbs'"},
           {" --executor slurm", "PATH=/nonexistent", "--executor slurm: sbatch is not on PATH"},
           {" --run 'tiny ks seed 9'", "",
            "--run 'tiny ks seed 9': no such run in this profile (--list-runs)"}}) {
    const Output o = Run(args + extra, "CMERL_EXPERIMENTS=" + exps.string() + " " + env);
    EXPECT_EQ(o.exit_code, 2) << extra << ": " << o.err;
    EXPECT_EQ(o.err.rfind("cmerl: error: " + message, 0), 0u) << extra << ": " << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << extra << ": " << o.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "res" / "quick" / "tiny" / "ks" / "seed_1" / "manifest.json"));
}

// `cmerl claims` on the committed evidence store prints every claim of the registry with its
// verdict; a missing results directory, a malformed or unknown-keyed registry and an unknown
// format are one line and exit 2, with nothing on stdout.
TEST_F(Cli, ClaimsFromTheStoreAndTheirBadInput) {
  const std::string store = std::string(CMERL_SOURCE_DIR) + "/data/results";
  const std::string registry = std::string(CMERL_SOURCE_DIR) + "/data/reference/claims.yaml";
  const Output o = Run("claims --results " + store + " --claims " + registry);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const size_t lines = std::count(o.out.begin(), o.out.end(), '\n');
  EXPECT_GE(lines, 41u) << o.out;  // at least 40 claims and the summary
  EXPECT_NE(o.out.find("ch3_cp_cme_schur_l1proj_line"), std::string::npos);
  EXPECT_NE(o.out.find(" claims: "), std::string::npos);
  const Output csv = Run("claims --format csv --results " + store + " --claims " + registry);
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_EQ(csv.out.rfind("id,section,figure,statistic,budget,test,alpha,verdict,", 0), 0u);
  EXPECT_EQ(std::count(csv.out.begin(), csv.out.end(), '\n'), lines);  // a header, no summary

  const std::string bad_registry = WriteConfig("bad.yaml", "claims:\n  - {id: x, sction: '3'}\n");
  const std::string broken = WriteConfig("broken.yaml", "claims: [\n");
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"claims --results " + (dir_ / "none").string(), "--results: no directory"},
           {"claims --results " + dir_.string(), "--results: no experiment results under"},
           {"claims --results " + store + " --claims " + bad_registry, "claim x: unknown key 'sction'"},
           {"claims --results " + store + " --claims " + broken, "cannot read"},
           {"claims --results " + store + " --format html", "--format"}}) {
    const Output b = Run(args);
    EXPECT_EQ(b.exit_code, 2) << args << ": " << b.err;
    EXPECT_NE(b.err.find(message), std::string::npos) << args << ": " << b.err;
    EXPECT_EQ(std::count(b.err.begin(), b.err.end(), '\n'), 1) << args << ": " << b.err;
    EXPECT_TRUE(b.out.empty()) << args << ": " << b.out;
  }
}

// The paper profile runs what the claims name, to their budget, in batches of 5 seeds: none
// in the store yet gives the first batch; 5 stored seeds of an undecided claim, the second.
// The experiment's description follows the batch: its stamp from the first batch is stale.
TEST_F(Cli, PaperProfileSeedsFollowTheClaims) {
  const fs::path store = dir_ / "store";
  const fs::path exps = TinyExperiments(
      "[{name: ks, config: {algorithm: ks}}, {name: unclaimed, config: {algorithm: ks}}]",
      "{quick: {seeds: 1, iterations: 3}}");
  const std::string registry = WriteConfig(
      "claims.yaml",
      "claims:\n  - {id: c, section: '3.1', figure: '3.1', words: w, statistic: final_return,\n"
      "     budget: 400, test: at_least, run: tiny/ks, threshold: 40}\n");
  const std::string args = "reproduce --profile paper --list-runs --results " +
                           (dir_ / "res").string() + " --reports " + (dir_ / "rep").string() +
                           " --claims " + registry + " --store " + store.string();
  const std::string env = "CMERL_EXPERIMENTS=" + exps.string();
  auto seed_dirs = [](const std::string& listing) {
    return std::count(listing.begin(), listing.end(), '\n') - 1;  // the plan's first line
  };
  const std::string describe = "reproduce --profile paper --only tiny --describe --results " +
                               (dir_ / "described").string() + " --reports " +
                               (dir_ / "rep").string() + " --claims " + registry + " --store " +
                               store.string();
  const fs::path description = dir_ / "described" / "paper" / "tiny" / "experiment.json";
  auto described_seeds = [&] {
    const Output d = Run(describe, env);
    EXPECT_EQ(d.exit_code, 0) << d.err;
    nlohmann::json j = nlohmann::json::parse(cmerl::ReadFileText(description.string()));
    return j.at("runs").at(0).at("seeds").get<int>();
  };
  EXPECT_EQ(described_seeds(), 5);
  Output o = Run(args, env);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(seed_dirs(o.out), 5) << o.out;  // tiny/ks seeds 1–5; the unclaimed run is not in it
  EXPECT_NE(o.out.find("tiny/ks/seed_5"), std::string::npos) << o.out;
  EXPECT_EQ(o.out.find("unclaimed"), std::string::npos) << o.out;
  // Five stored seeds around the line: undecided, so the next batch (seeds 6–10) is asked for.
  for (int s = 1; s <= 5; ++s) {
    const fs::path d = store / "paper" / "tiny" / "ks" / ("seed_" + std::to_string(s));
    fs::create_directories(d);
    std::ofstream(d / "results.csv") << "iteration,samples,return\n1,200,30\n2,400,"
                                     << (s % 2 ? 38 : 42) << "\n";
    std::ofstream(d / "manifest.json") << "{}";
  }
  o = Run(args, env);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(seed_dirs(o.out), 10) << o.out;
  EXPECT_NE(o.out.find("tiny/ks/seed_10"), std::string::npos) << o.out;
  EXPECT_EQ(described_seeds(), 10);
}

// --reuse-store: a run the store already has (same config, seed and parameters) is taken from
// it, marked, and not compared with the store; without the flag it runs again and is compared
// byte for byte; with other parameters in its manifest the stored seed is not taken.
TEST_F(Cli, ReuseStoreTakesAStoredSeedInsteadOfRunningIt) {
  const fs::path exps = TinyExperiments("[{name: ks, config: {algorithm: ks}}]",
                                        "{quick: {seeds: 1, iterations: 2}}",
                                        ", loop: {eval_episodes: 2}");
  const std::string env = "OMP_NUM_THREADS=1 CMERL_EXPERIMENTS=" + exps.string();
  auto args = [&](const std::string& results, const std::string& store) {
    return "reproduce --only tiny --results " + (dir_ / results).string() + " --reports " +
           (dir_ / (results + "_rep")).string() + " --store " + (dir_ / store).string();
  };
  Output o = Run(args("store", "none"), env);  // the store's own run
  ASSERT_EQ(o.exit_code, 0) << o.err;
  o = Run(args("again", "store") + " --list-runs --reuse-store", env);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find("1 seeds reused from the store"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("cached  tiny ks seed 1"), std::string::npos) << o.out;
  const fs::path seed = dir_ / "again" / "quick" / "tiny" / "ks" / "seed_1";
  EXPECT_TRUE(fs::exists(seed / "reused_from"));
  EXPECT_EQ(cmerl::ReadFileText((seed / "results.csv").string()),
            cmerl::ReadFileText((dir_ / "store" / "quick" / "tiny" / "ks" / "seed_1" /
                                 "results.csv").string()));
  o = Run(args("again", "store"), env);  // draws the report: the reused seed is not compared
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const std::string index = cmerl::ReadFileText((dir_ / "again_rep" / "index.html").string());
  EXPECT_NE(index.find("0 seeds identical, 0 differ"), std::string::npos);
  // Run again for real (a fresh results tree, no reuse): the same bytes, compared and identical.
  o = Run(args("fresh", "store"), env);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(cmerl::ReadFileText((dir_ / "fresh_rep" / "index.html").string())
                .find("1 seeds identical, 0 differ"), std::string::npos);
  // A stored seed whose parameters differ from what this build's defaults give (as after a
  // default changed, which the config hash does not cover) is another run: not reused.
  const fs::path manifest = dir_ / "store" / "quick" / "tiny" / "ks" / "seed_1" / "manifest.json";
  std::string text = cmerl::ReadFileText(manifest.string());
  const std::string block = "\"parameters\": {";
  ASSERT_NE(text.find(block), std::string::npos) << text;
  text.replace(text.find(block), block.size(), block + "\n    \"a_default_since_changed\": 1,");
  std::ofstream(manifest) << text;
  o = Run(args("later", "store") + " --list-runs --reuse-store", env);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find("0 seeds reused from the store"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("pending tiny ks seed 1"), std::string::npos) << o.out;
}

// libtorch lives in its own module (backends/neural_network.cc), loaded by the first network: a
// run without one never maps it (glibc's loader lists every object it loads under
// LD_DEBUG=files), a DQN run does, and a module that is not there is one line and no results.
TEST_F(Cli, OnlyRunsWithANetworkLoadLibtorch) {
  const std::string ks = WriteConfig("ks.yaml", SmallConfig());
  Output o = Run("run --config " + ks + " --set iterations=1 --out " + (dir_ / "ks").string(),
                 "LD_DEBUG=files");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.err.find("libopenblas"), std::string::npos) << "LD_DEBUG lists nothing";
  EXPECT_EQ(o.err.find("libtorch"), std::string::npos) << "KS loaded libtorch";
  const std::string dqn = WriteConfig(
      "dqn.yaml", "algorithm: dqn\nseed: 1\niterations: 1\n"
                  "mdp: {name: mountain_car, noise: true, action_repeat: 5}\n"
                  "kernel: {state_scaling: [1, 100], state_action_scaling: [1, 100, 0.04], "
                  "state_bandwidth: 0.5}\n"
                  "model: {updates_per_transition: 1, hidden: [8]}\n"
                  "loop: {horizon: 20, gamma: 0.99, epsilon: 0.3, eval_episodes: 1}\n");
  o = Run("run --config " + dqn + " --out " + (dir_ / "dqn").string(), "LD_DEBUG=files");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.err.find("libcmerl_torch.so"), std::string::npos);
  EXPECT_NE(o.err.find("libtorch_cpu"), std::string::npos);
  ExpectBadInput("run --config " + dqn, "no file at $CMERL_TORCH_MODULE",
                 "CMERL_TORCH_MODULE=" + (dir_ / "nowhere.so").string());
  // A file that is no module, and a program with no module beside or above it.
  std::ofstream(dir_ / "garbage.so") << "not an ELF object\n";
  ExpectBadInput("run --config " + dqn, "cannot load " + (dir_ / "garbage.so").string(),
                 "CMERL_TORCH_MODULE=" + (dir_ / "garbage.so").string());
  const fs::path alone = dir_ / "alone" / "cmerl";
  fs::create_directories(alone.parent_path());
  fs::copy_file(CMERL_BINARY, alone);
  ExpectBadInput("run --config " + dqn, "no libcmerl_torch.so beside or above this program",
                 "CMERL_DATA_DIR=" + std::string(CMERL_SOURCE_DIR), alone.string());
}

}  // namespace
