#include "data/mdps/quad_tasks.h"

#include <cmath>

namespace cmerl {

bool QuadrotorMdpOptions::IsValid(std::string* error) const {
  if (action_repeat < 1) {
    *error = "quadrotor: action_repeat must be >= 1";
    return false;
  }
  if (!body.IsValid(error) || !pid.IsValid(error) || !wind.IsValid(error)) return false;
  if (!(launch_height > 0.0) || !(area_lower.array() < area_upper.array()).all() ||
      area_upper[2] >= launch_height) {
    *error = "quadrotor: need launch_height > 0 and area_lower < area_upper, above the ground";
    return false;
  }
  if (!(start_sigma >= 0.0) || !(start_velocity_sigma >= 0.0)) {
    *error = "quadrotor: start_sigma and start_velocity_sigma must be >= 0";
    return false;
  }
  if (!(start_position.array() > area_lower.array()).all() ||
      !(start_position.array() < area_upper.array()).all()) {
    *error = "quadrotor: start_position must lie inside the flight area";
    return false;
  }
  return true;
}

QuadX ToSimulatorState(const State& s) {
  QuadX x;
  x.segment<3>(0) = s.segment<3>(0);
  x.segment<3>(3) = s.segment<3>(6);
  x.segment<3>(6) = NedToBody(s[6], s[7], s[8]) * s.segment<3>(3);
  x.segment<3>(9) = s.segment<3>(9);
  x[12] = s[12];
  return x;
}

State FromSimulatorState(const QuadX& x) {
  State s(13);
  s.segment<3>(0) = x.segment<3>(0);
  s.segment<3>(3) = NedToBody(x[3], x[4], x[5]).transpose() * x.segment<3>(6);
  s.segment<3>(6) = x.segment<3>(3);
  s.segment<3>(9) = x.segment<3>(9);
  s[12] = x[12];
  return s;
}

bool IsCrashed(const State& s) { return s[12] == 0.0 && s.segment<9>(3).isZero(0.0); }

State QuadrotorMdp::Reset(Rng& rng) const {
  State s = State::Zero(13);
  s.segment<3>(0) = options_.start_position;
  s.segment<3>(3) = options_.start_velocity;
  if (options_.noise) {
    for (int i = 0; i < 3; ++i) s[i] += options_.start_sigma * StandardNormal(rng);
    for (int i = 0; i < 3; ++i) s[3 + i] += options_.start_velocity_sigma * StandardNormal(rng);
    s.segment<3>(0) = s.segment<3>(0).cwiseMax(options_.area_lower).cwiseMin(options_.area_upper);
  }
  s[12] = HoverThrust(options_.body);
  return s;
}

QuadX QuadrotorMdp::Fly(const QuadX& x0, const Eigen::Vector3d& v_des, int steps, Rng& rng,
                        bool* failed) const {
  const QuadrotorParams& p = options_.body;
  const bool turbulent = options_.noise && options_.wind.turbulence_w20 > 0.0;
  VelocityPid pid(options_.pid, p.dt);
  Turbulence turbulence(options_.wind);
  QuadX x = x0;
  if (turbulent) turbulence.ResetStationary(Height(x), x.segment<3>(6).norm(), p.dt, rng);
  *failed = false;
  Vector6d noise = Vector6d::Zero();
  for (int k = 0; k < steps; ++k) {
    const Eigen::Matrix3d r = NedToBody(x[3], x[4], x[5]);
    Eigen::Vector3d wind_ned = MeanWindNed(options_.wind, Height(x));
    if (turbulent) wind_ned += turbulence.Ned();
    const QuadControls u = pid.Compute(x, v_des, 0.0);
    if (options_.noise)
      for (int i = 0; i < 6; ++i) noise[i] = p.process_noise_std * StandardNormal(rng);
    const QuadX next = HeunStep(p, x, u, r * wind_ned, noise);
    if (turbulent) turbulence.Step(Height(x), x.segment<3>(6).norm(), p.dt, rng);
    x = next;
    if (ExceedsLimits(p, x) || (x.head<3>().array() < options_.area_lower.array()).any() ||
        (x.head<3>().array() > options_.area_upper.array()).any()) {
      *failed = true;
      return x;
    }
  }
  return x;
}

State QuadrotorMdp::Step(const State& s, int a, Rng& rng) const {
  if (IsCrashed(s)) return s;  // absorbing
  bool failed = false;
  const QuadX x =
      Fly(ToSimulatorState(s), DesiredVelocity(a), options_.action_repeat, rng, &failed);
  return failed ? CrashedState() : FromSimulatorState(x);
}

State QuadrotorMdp::CrashedState() const {
  State crashed = State::Zero(13);
  crashed.head<3>() = options_.area_upper.array() + 100.0;
  return crashed;
}

Eigen::VectorXd QuadrotorMdp::StateLower() const {
  Eigen::VectorXd lo(13);
  const double v = options_.body.max_speed, w = options_.body.max_rate;
  lo << options_.area_lower, -v, -v, -v, -M_PI, -M_PI / 2, -M_PI, -w, -w, -w, 0.0;
  return lo;
}

Eigen::VectorXd QuadrotorMdp::StateUpper() const {
  Eigen::VectorXd hi(13);
  const QuadrotorParams& p = options_.body;
  const double v = p.max_speed, w = p.max_rate;
  hi << options_.area_upper, v, v, v, M_PI, M_PI / 2, M_PI, w, w, w,
      p.cvb0 + p.cvb1 * options_.pid.battery;
  return hi;
}

// ---- navigation ----

bool QuadNavigationOptions::IsValid(std::string* error) const {
  if (!quad.IsValid(error)) return false;
  if (!(reward_bandwidth > 0.0) || !(speed > 0.0) || directions < 1) {
    *error = "quad_navigation: reward_bandwidth and speed must be > 0, directions >= 1";
    return false;
  }
  if (!(target.array() > quad.area_lower.array()).all() ||
      !(target.array() < quad.area_upper.array()).all()) {
    *error = "quad_navigation: target must lie inside the flight area";
    return false;
  }
  return true;
}

QuadNavigation::QuadNavigation(const QuadNavigationOptions& options)
    : QuadrotorMdp(options.quad), options_nav_(options) {
  velocities_.push_back(Eigen::Vector3d::Zero());
  const int n = options.directions;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / n;
    const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
    velocities_.push_back(
        options.speed * Eigen::Vector3d(rho * std::cos(golden * i), rho * std::sin(golden * i), z));
  }
}

Eigen::Vector3d QuadNavigation::DesiredVelocity(int a) const { return velocities_.at(a); }

double QuadNavigation::Reward(const State& s, int /*a*/) const {
  if (IsCrashed(s)) return 0.0;
  return std::exp(-(s.head<3>() - options_nav_.target).squaredNorm() /
                  options_nav_.reward_bandwidth);
}

// ---- holding pattern ----

QuadHoldingOptions::QuadHoldingOptions() {
  quad.start_position = Eigen::Vector3d(radius, 0.0, 0.0);
  quad.start_velocity = Eigen::Vector3d(0.0, target_speed, 0.0);
}

bool QuadHoldingOptions::IsValid(std::string* error) const {
  if (!quad.IsValid(error)) return false;
  if (!(radius > 0.0) || !(target_speed >= 0.0) || !(sigma_radius > 0.0) || !(sigma_speed > 0.0) ||
      !(grid_max > 0.0) || grid_points < 2) {
    *error =
        "quad_holding: need radius, sigma_radius, sigma_speed, grid_max > 0, "
        "target_speed >= 0, grid_points >= 2";
    return false;
  }
  return true;
}

Eigen::Vector3d QuadHolding::DesiredVelocity(int a) const {
  const int n = options_hold_.grid_points;
  const double step = 2.0 * options_hold_.grid_max / (n - 1);
  const int i = a / n, j = a % n;
  return Eigen::Vector3d(-options_hold_.grid_max + i * step, -options_hold_.grid_max + j * step,
                         0.0);
}

double QuadHolding::Reward(const State& s, int /*a*/) const {
  if (IsCrashed(s)) return 0.0;
  const QuadHoldingOptions& o = options_hold_;
  const double rho = s.head<2>().norm(), c = s.segment<2>(3).norm();
  return std::exp(-std::pow(rho - o.radius, 2) / (2 * o.sigma_radius * o.sigma_radius)) *
         std::exp(-std::pow(c - o.target_speed, 2) / (2 * o.sigma_speed * o.sigma_speed));
}

}  // namespace cmerl
