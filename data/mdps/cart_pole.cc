#include "data/mdps/cart_pole.h"

#include <cmath>

namespace cmerl {

bool CartPoleOptions::IsValid(std::string* error) const {
  if (action_repeat < 1) {
    *error = "cart_pole: action_repeat must be >= 1";
    return false;
  }
  if (!(dt > 0.0)) {
    *error = "cart_pole: dt must be > 0";
    return false;
  }
  if (!(force_noise >= 0.0) || !(start_sigma.array() >= 0.0).all()) {
    *error = "cart_pole: force_noise and start_sigma must be >= 0";
    return false;
  }
  return true;
}

double WrapAngle(double theta) {
  double t = std::fmod(theta + M_PI, 2.0 * M_PI);  // in (−2π, 2π)
  if (t <= 0.0) t += 2.0 * M_PI;                    // in (0, 2π]
  return t - M_PI;                                  // in (−π, π]
}

Eigen::VectorXd CartPole::ActionValue(int a) const {
  return Eigen::VectorXd::Constant(1, options_.force * (a - 1));
}

State CartPole::Reset(Rng& rng) const {
  State s = options_.start_mean;
  if (options_.noise) {
    for (int i = 0; i < 2; ++i) s[i] += options_.start_sigma[i] * StandardNormal(rng);
  }
  s[0] = WrapAngle(s[0]);
  return s;
}

double CartPole::AngularAcceleration(double theta, double theta_dot, double u) {
  const double alpha = 1.0 / (kPoleMass + kCartMass);
  const double c = std::cos(theta);
  const double num = kGravity * std::sin(theta) -
                     alpha * kPoleMass * kLength * theta_dot * theta_dot * std::sin(2.0 * theta) / 2.0 -
                     alpha * c * u;
  const double den = 4.0 * kLength / 3.0 - alpha * kPoleMass * kLength * c * c;
  return num / den;
}

State CartPole::Step(const State& s, int a, Rng& rng) const {
  double theta = s[0], theta_dot = s[1];
  const double u0 = options_.force * (a - 1);
  for (int i = 0; i < options_.action_repeat; ++i) {
    const double u = options_.noise ? u0 + Uniform(rng, -options_.force_noise, options_.force_noise)
                                    : u0;
    const double acc = AngularAcceleration(theta, theta_dot, u);
    theta = WrapAngle(theta + options_.dt * theta_dot);
    theta_dot = theta_dot + options_.dt * acc;
  }
  return Eigen::Vector2d(theta, theta_dot);
}

double CartPole::Reward(const State& s, int /*a*/) const { return (1.0 + std::cos(s[0])) / 2.0; }

}  // namespace cmerl
