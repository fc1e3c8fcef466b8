#pragma once
// Cart-pole swing-up (thesis §3.1.4; Lagoudakis & Parr 2003 with a continuous reward):
//   θ̈ = (g sinθ − αmℓθ̇² sin(2θ)/2 − α cosθ u) / (4ℓ/3 − αmℓ cos²θ),  α = 1/(m + M),
//   Euler with Δt = 0.1: θ' = θ + Δt θ̇, θ̇' = θ̇ + Δt θ̈;  u ∈ {−50, 0, 50} N + U[−10, 10];
//   r(s, a) = (1 + cos θ)/2;  θ = 0 is upright, the start is hanging at rest (π, 0).
// Choices where the thesis is silent: θ is wrapped to (−π, π]; the start is
// N((π, 0), diag(start_sigma²)); one simulator step per decision unless action_repeat says more.
#include "data/mdps/mdp.h"

namespace cmerl {

struct CartPoleOptions {
  bool noise = true;               // off: deterministic start and no force noise
  int action_repeat = 1;           // simulator steps per decision
  double force_noise = 10.0;       // u += U[−force_noise, force_noise]
  double force = 50.0;             // the three actions are {−force, 0, force}
  double dt = 0.1;
  Eigen::Vector2d start_mean{M_PI, 0.0};
  Eigen::Vector2d start_sigma{0.01, 0.01};
  bool IsValid(std::string* error) const;
};

class CartPole final : public Mdp {
 public:
  static constexpr double kGravity = 9.8, kPoleMass = 2.0, kCartMass = 8.0, kLength = 0.5;
  // The box's |θ̇| for grid DP, figures and the networks' input scaling. The dynamics do not
  // clamp θ̇, and random actions exceed it (tests/conformance: −10.86 within 48 steps).
  static constexpr double kMaxAngularVelocity = 10.0;

  explicit CartPole(const CartPoleOptions& options) : options_(options) {}
  std::string Name() const override { return "cart_pole"; }
  int StateDim() const override { return 2; }
  int NumActions() const override { return 3; }
  Eigen::VectorXd ActionValue(int a) const override;
  State Reset(Rng& rng) const override;
  State Step(const State& s, int a, Rng& rng) const override;
  double Reward(const State& s, int a) const override;
  Eigen::VectorXd StateLower() const override {
    return Eigen::Vector2d(-M_PI, -kMaxAngularVelocity);
  }
  Eigen::VectorXd StateUpper() const override {
    return Eigen::Vector2d(M_PI, kMaxAngularVelocity);
  }
  bool Noisy() const override { return options_.noise; }
  Eigen::VectorXd Periods() const override { return Eigen::Vector2d(2.0 * M_PI, 0.0); }

  // θ̈ at (θ, θ̇) under horizontal force u.
  static double AngularAcceleration(double theta, double theta_dot, double u);

 private:
  CartPoleOptions options_;
};

// Wraps an angle to (−π, π].
double WrapAngle(double theta);

}  // namespace cmerl
