#pragma once
// The MDP interface: a continuous-state, finite-action simulator with a known reward. One
// decision may span several simulator steps (the action repeat, as in mountain_car.h); the
// reward of a decision is r(s, a) at the state where it is taken, and γ discounts decisions.
#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "backends/base/random.h"

namespace cmerl {

using State = Eigen::VectorXd;

class Mdp {
 public:
  virtual ~Mdp() = default;
  virtual std::string Name() const = 0;
  virtual int StateDim() const = 0;
  virtual int NumActions() const = 0;
  // The physical value of action `a` (its coordinates in the state-action kernel).
  virtual Eigen::VectorXd ActionValue(int a) const = 0;
  // A start state s ~ P₁ (deterministic when noise is off).
  virtual State Reset(Rng& rng) const = 0;
  // The state one decision after taking action `a` in `s`.
  virtual State Step(const State& s, int a, Rng& rng) const = 0;
  virtual double Reward(const State& s, int a) const = 0;
  // Box bounds of the state space, used by grid DP and figures.
  virtual Eigen::VectorXd StateLower() const = 0;
  virtual Eigen::VectorXd StateUpper() const = 0;
  virtual bool Noisy() const = 0;
  // Coordinates that wrap around (angles): period > 0, otherwise 0.
  virtual Eigen::VectorXd Periods() const { return Eigen::VectorXd::Zero(StateDim()); }
  // True for an absorbing state that earns 0 for every action (the quadrocopter's crash):
  // rollouts record one transition out of it and end the episode there.
  virtual bool IsAbsorbing(const State& s) const { return false; }
};

}  // namespace cmerl
