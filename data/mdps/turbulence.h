#pragma once
// Wind for the quadrotor (after QRSim's WindConstMean and AerodynamicTurbulenceMILF8785):
// a constant mean wind with logarithmic shear, W(h) = W20 ln(h/z0)/ln(20 ft/z0) blowing from
// `direction` (rad clockwise from north), plus the linear part of the MIL-F-8785C turbulence as
// three independent first-order Gauss–Markov processes in wind axes,
//   x⁺ = (1 − V dt/L) x + √(2 V dt/L) σ η,  η ~ N(0, 1),
//   σ_uv = 0.1 W20 / (0.177 + 0.000823 h)^0.4,  σ_w = 0.1 W20,
//   L_uv = h / (0.177 + 0.000823 h)^1.2,         L_w = h,
// with h the height above ground in feet (L converted back to metres) and V = V_offset + |uvw|
// the airspeed in m/s, so V dt/L is unit-free. Its
// standard deviation is σ (to first order in V dt/L) and its correlation time L/V.
#include <Eigen/Dense>
#include <string>

#include "backends/base/random.h"

namespace cmerl {

constexpr double kFeetPerMetre = 1.0 / 0.3048;

struct WindOptions {
  // Mean wind speed at 20 ft (≈ 6 m), m/s; 0 switches the mean wind off. "Light": 0.5 m/s.
  double mean_w20 = 0.5;
  double direction = 0.0;  // where the mean wind comes from, rad clockwise from north
  // W20 of the turbulence's intensity, m/s; 0 switches the turbulence off (it is also off
  // whenever the MDP's noise is off).
  double turbulence_w20 = 0.5;
  double velocity_offset = 0.5;  // V = offset + |uvw|, m/s (QRSim's Vof)
  double z0_ft = 0.15;           // surface roughness length of the log profile, ft
  double min_height_ft = 1.0;    // the turbulence's h is floored here (L_w = h → 0 at the ground)
  bool IsValid(std::string* error) const;
};

// The mean wind in NED at height `height_m` above ground (zero below z0).
Eigen::Vector3d MeanWindNed(const WindOptions& o, double height_m);

// MIL-F-8785C standard deviations (m/s) and length scales (m) per wind axis at `height_m`.
struct TurbulenceScales {
  Eigen::Vector3d sigma, length;
};
TurbulenceScales MilF8785Scales(const WindOptions& o, double height_m);

// The Gauss–Markov turbulence state, in wind axes (m/s).
class Turbulence {
 public:
  explicit Turbulence(const WindOptions& options) : options_(options) {}
  // Draws the state from its stationary law N(0, σ²/(1 − c/2)), c = V dt/L, at (height, airspeed).
  void ResetStationary(double height_m, double airspeed_ms, double dt, Rng& rng);
  // One step of length dt at the current height and body airspeed |uvw|.
  void Step(double height_m, double airspeed_ms, double dt, Rng& rng);
  const Eigen::Vector3d& WindAxes() const { return x_; }
  // The gust in NED: wind axes rotated so that u lies along the mean wind.
  Eigen::Vector3d Ned() const;

 private:
  Eigen::Vector3d Coefficient(double height_m, double airspeed_ms, double dt,
                              TurbulenceScales* scales) const;
  WindOptions options_;
  Eigen::Vector3d x_ = Eigen::Vector3d::Zero();
};

}  // namespace cmerl
