#include "data/mdps/mountain_car.h"

#include <algorithm>
#include <cmath>

namespace cmerl {

bool MountainCarOptions::IsValid(std::string* error) const {
  if (action_repeat < 1) {
    *error = "mountain_car: action_repeat must be >= 1";
    return false;
  }
  if (!(noise_std >= 0.0)) {
    *error = "mountain_car: noise_std must be >= 0";
    return false;
  }
  if (!(start_sigma.array() >= 0.0).all()) {
    *error = "mountain_car: start_sigma must be >= 0";
    return false;
  }
  return true;
}

Eigen::VectorXd MountainCar::ActionValue(int a) const {
  return Eigen::VectorXd::Constant(1, static_cast<double>(a - 1));  // {-1, 0, 1}
}

State MountainCar::Reset(Rng& rng) const {
  State s = options_.start_mean;
  if (options_.noise) {
    for (int i = 0; i < 2; ++i) s[i] += options_.start_sigma[i] * StandardNormal(rng);
  }
  return s;
}

Eigen::Vector2d MountainCar::SimulatorStep(const Eigen::Vector2d& s, double force,
                                           Rng& rng) const {
  double e1 = 0.0, e2 = 0.0;
  if (options_.noise) {
    e1 = options_.noise_std * StandardNormal(rng);
    e2 = options_.noise_std * StandardNormal(rng);
  }
  const double x = s[0], v = s[1];
  double xn = x + v + e1;
  double vn = v + 0.001 * force - 0.0025 * std::cos(3.0 * x) + e2 / 10.0;
  if (xn > 0.6) return {0.6, 0.0};
  xn = std::clamp(xn, -1.2, 0.7);
  vn = std::clamp(vn, -0.07, 0.07);
  return {xn, vn};
}

State MountainCar::Step(const State& s, int a, Rng& rng) const {
  Eigen::Vector2d x = s;
  const double force = static_cast<double>(a - 1);
  for (int i = 0; i < options_.action_repeat; ++i) x = SimulatorStep(x, force, rng);
  return x;
}

double MountainCar::Reward(const State& s, int /*a*/) const {
  const double d = s[0] - 0.6;
  return std::exp(-8.0 * d * d);
}

}  // namespace cmerl
