// A learner that is neither a transition model nor a pseudo-MDP runs through the unchanged
// loop (pipelines/run/run_loop.h): LSPI (Lagoudakis & Parr 2003), model-free and feature-based,
// planned by LSTD-Q on fixed Gaussian features. It stands in for the shapes of DQN (no model)
// and PCME (features planned by LSTD) that the Learner interface must take without a special
// case in the loop.
#include "algorithms/learners/learner.h"

#include <gtest/gtest.h>

#include <cmath>

#include "data/mdps/mountain_car.h"
#include "pipelines/run/run_loop.h"

namespace cmerl {
namespace {

// ψ(s, a): a 7 × 7 grid of Gaussians over the state box, one block per action.
class Lspi final : public Learner {
 public:
  explicit Lspi(const Mdp& mdp) : mdp_(mdp), policy_(*this) {}
  std::string Name() const override { return "lspi"; }

  bool Update(const Dataset& data, Rng&, LearnerRecord* record, std::string* error) override {
    ++updates_;
    const int d = Features(), n = data.size();
    Eigen::VectorXd w = Eigen::VectorXd::Zero(d);
    int improvements = 0;
    for (; improvements < 10; ++improvements) {  // policy iteration by LSTD-Q
      Eigen::MatrixXd A = 1e-3 * Eigen::MatrixXd::Identity(d, d);
      Eigen::VectorXd b = Eigen::VectorXd::Zero(d);
      for (int i = 0; i < n; ++i) {
        const Eigen::VectorXd phi = Psi(data.state(i), data.actions()[i]);
        const Eigen::VectorXd next = Psi(data.next_state(i), Greedy(w, data.next_state(i)));
        A += phi * (phi - gamma_ * next).transpose();
        b += phi * data.rewards()[i];
      }
      const Eigen::VectorXd updated = A.partialPivLu().solve(b);
      if (!updated.allFinite()) {
        *error = "lspi: LSTD-Q solve failed";
        return false;
      }
      const bool stable = (updated - w).norm() <= 1e-6 * updated.norm();
      w = updated;
      if (stable) break;
    }
    weights_.push_back(w);
    record->basis_size = d;
    record->plan.improvements = improvements;
    return true;
  }
  const Policy& GreedyPolicy() const override { return policy_; }
  Eigen::MatrixXd ActionValues(const RowMatrix& states) const override {
    Eigen::MatrixXd q(states.rows(), mdp_.NumActions());
    for (Eigen::Index i = 0; i < states.rows(); ++i)
      for (int a = 0; a < mdp_.NumActions(); ++a)
        q(i, a) = weights_.back().dot(Psi(states.row(i).transpose(), a));
    return q;
  }

  int updates() const { return updates_; }
  // The greedy action under the weights of update `k` (1-based).
  int ActAfterUpdate(int k, const State& s) const { return Greedy(weights_[k - 1], s); }

 private:
  struct GreedyOfLast final : Policy {
    explicit GreedyOfLast(const Lspi& l) : lspi(l) {}
    int Act(const State& s) const override { return lspi.Greedy(lspi.weights_.back(), s); }
    const Lspi& lspi;
  };
  static constexpr int kGrid = 7;
  int Features() const { return kGrid * kGrid * mdp_.NumActions(); }
  Eigen::VectorXd Psi(const State& s, int a) const {
    const Eigen::VectorXd lo = mdp_.StateLower(), hi = mdp_.StateUpper();
    Eigen::VectorXd phi = Eigen::VectorXd::Zero(Features());
    for (int i = 0; i < kGrid; ++i)
      for (int j = 0; j < kGrid; ++j) {
        const double u = (s[0] - lo[0]) / (hi[0] - lo[0]) - i / (kGrid - 1.0);
        const double v = (s[1] - lo[1]) / (hi[1] - lo[1]) - j / (kGrid - 1.0);
        phi[(a * kGrid + i) * kGrid + j] = std::exp(-(u * u + v * v) * kGrid * kGrid / 2.0);
      }
    return phi;
  }
  int Greedy(const Eigen::VectorXd& w, const State& s) const {
    int best = 0;
    double best_q = -INFINITY;
    for (int a = 0; a < mdp_.NumActions(); ++a)
      if (const double q = w.dot(Psi(s, a)); q > best_q) best_q = q, best = a;
    return best;
  }

  const Mdp& mdp_;
  const double gamma_ = 0.99;
  GreedyOfLast policy_;
  std::vector<Eigen::VectorXd> weights_;
  int updates_ = 0;
};

TEST(LearnerInterface, AModelFreeFeatureLearnerRunsThroughTheLoop) {
  MountainCar mdp{MountainCarOptions{}};
  LoopOptions loop;
  loop.iterations = 3;
  loop.eval_episodes = 3;
  Lspi lspi(mdp);
  RunResult r;
  std::string error;
  ASSERT_TRUE(RunLearnerLoop(mdp, lspi, loop, Dataset(2), 7, nullptr, &r, &error)) << error;
  EXPECT_EQ(lspi.updates(), 3);
  ASSERT_EQ(r.iterations.size(), 3u);
  for (const auto& it : r.iterations) {
    EXPECT_EQ(it.basis_size, 7 * 7 * 3);  // the learner's record reaches the results
    EXPECT_GE(it.plan.improvements, 1);
  }
  // Iteration k + 1 collected its greedy trajectory (the first 100 of its 200 transitions) with
  // the policy of update k: the loop acts through the learner and nothing else.
  for (int k = 1; k < 3; ++k)
    for (int t = 0; t < loop.horizon; ++t) {
      const int i = k * 2 * loop.horizon + t;
      ASSERT_EQ(r.data.actions()[i], lspi.ActAfterUpdate(k, r.data.state(i))) << k << " " << t;
    }
  // The same seed gives the same run.
  Lspi again(mdp);
  RunResult r2;
  ASSERT_TRUE(RunLearnerLoop(mdp, again, loop, Dataset(2), 7, nullptr, &r2, &error)) << error;
  for (int k = 0; k < 3; ++k) EXPECT_EQ(r.iterations[k].mean_return, r2.iterations[k].mean_return);
}

}  // namespace
}  // namespace cmerl
