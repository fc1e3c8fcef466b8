#include "data/mdps/turbulence.h"

#include <algorithm>
#include <cmath>

namespace cmerl {

bool WindOptions::IsValid(std::string* error) const {
  if (!(mean_w20 >= 0.0) || !(turbulence_w20 >= 0.0)) {
    *error = "wind: mean_w20 and turbulence_w20 must be >= 0";
    return false;
  }
  if (!(velocity_offset > 0.0) || !(z0_ft > 0.0) || !(min_height_ft > 0.0)) {
    *error = "wind: velocity_offset, z0_ft and min_height_ft must be > 0";
    return false;
  }
  return true;
}

Eigen::Vector3d MeanWindNed(const WindOptions& o, double height_m) {
  const double h_ft = height_m * kFeetPerMetre;
  if (o.mean_w20 == 0.0 || h_ft <= o.z0_ft) return Eigen::Vector3d::Zero();
  const double w = o.mean_w20 * std::log(h_ft / o.z0_ft) / std::log(20.0 / o.z0_ft);
  // Blowing *from* `direction`: the air moves towards direction + π.
  return Eigen::Vector3d(-w * std::cos(o.direction), -w * std::sin(o.direction), 0.0);
}

TurbulenceScales MilF8785Scales(const WindOptions& o, double height_m) {
  const double h_ft = std::max(height_m * kFeetPerMetre, o.min_height_ft);
  const double base = 0.177 + 0.000823 * h_ft;
  const double s_uv = 0.1 * o.turbulence_w20 / std::pow(base, 0.4);  // m/s (ratio of speeds)
  const double l_uv = h_ft / std::pow(base, 1.2) / kFeetPerMetre;
  TurbulenceScales t;
  t.sigma = Eigen::Vector3d(s_uv, s_uv, 0.1 * o.turbulence_w20);
  t.length = Eigen::Vector3d(l_uv, l_uv, h_ft / kFeetPerMetre);
  return t;
}

Eigen::Vector3d Turbulence::Coefficient(double height_m, double airspeed_ms, double dt,
                                        TurbulenceScales* scales) const {
  *scales = MilF8785Scales(options_, height_m);
  const double v = options_.velocity_offset + airspeed_ms;  // V dt/L is unit-free
  Eigen::Vector3d c;
  for (int i = 0; i < 3; ++i) c[i] = std::min(v * dt / scales->length[i], 1.0);
  return c;
}

void Turbulence::ResetStationary(double height_m, double airspeed_ms, double dt, Rng& rng) {
  TurbulenceScales s;
  const Eigen::Vector3d c = Coefficient(height_m, airspeed_ms, dt, &s);
  for (int i = 0; i < 3; ++i)
    x_[i] = s.sigma[i] / std::sqrt(1.0 - 0.5 * c[i]) * StandardNormal(rng);
}

void Turbulence::Step(double height_m, double airspeed_ms, double dt, Rng& rng) {
  TurbulenceScales s;
  const Eigen::Vector3d c = Coefficient(height_m, airspeed_ms, dt, &s);
  for (int i = 0; i < 3; ++i)
    x_[i] = (1.0 - c[i]) * x_[i] + std::sqrt(2.0 * c[i]) * s.sigma[i] * StandardNormal(rng);
}

Eigen::Vector3d Turbulence::Ned() const {
  // Wind axes: u along the mean wind (towards direction + π), v to its right, w down.
  const double a = options_.direction + M_PI;
  return Eigen::Vector3d(std::cos(a) * x_[0] - std::sin(a) * x_[1],
                         std::sin(a) * x_[0] + std::cos(a) * x_[1], x_[2]);
}

}  // namespace cmerl
