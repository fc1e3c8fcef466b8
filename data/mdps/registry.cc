#include "data/mdps/registry.h"

#include "backends/base/backend_names.h"
#include "backends/base/param_spec.h"
#include "data/mdps/cart_pole.h"
#include "data/mdps/mountain_car.h"
#include "data/mdps/quad_tasks.h"

namespace cmerl {

namespace {

std::vector<double> Values(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

// The mdp: keys of each MDP, declared once (backends/base/param_spec.h) with the options'
// defaults: `cmerl list mdps --verbose` prints them, and a config's mdp: section is checked
// against them (unknown key, type, range: one line) before the options' own IsValid.
ParamSpecs MountainCarParamSpecs() {
  const MountainCarOptions d;
  return {{.name = "action_repeat", .kind = ParamKind::kInteger,
           .fallback = {double(d.action_repeat)}, .lower = 1,
           .doc = "simulator steps per decision"},
          {.name = "noise_std", .fallback = {d.noise_std}, .lower = 0,
           .doc = "std of the position and velocity noise per step"},
          {.name = "start_mean", .kind = ParamKind::kList, .fallback = Values(d.start_mean),
           .doc = "the start distribution's mean (position, velocity)"},
          {.name = "start_sigma", .kind = ParamKind::kList, .fallback = Values(d.start_sigma),
           .lower = 0, .doc = "its standard deviations (position, velocity)"}};
}

ParamSpecs CartPoleParamSpecs() {
  const CartPoleOptions d;
  return {{.name = "action_repeat", .kind = ParamKind::kInteger,
           .fallback = {double(d.action_repeat)}, .lower = 1,
           .doc = "simulator steps per decision"},
          {.name = "force_noise", .fallback = {d.force_noise}, .lower = 0,
           .doc = "N; the force gets U[-force_noise, force_noise] added (§3.1.4)"},
          {.name = "dt", .fallback = {d.dt}, .lower = 0, .lower_open = true,
           .doc = "s per simulator step (§3.1.4: 0.1)"},
          {.name = "start_mean", .kind = ParamKind::kList, .fallback = Values(d.start_mean),
           .doc = "the start distribution's mean (θ, θ̇); θ = π hangs down"},
          {.name = "start_sigma", .kind = ParamKind::kList, .fallback = Values(d.start_sigma),
           .lower = 0, .doc = "its standard deviations (θ, θ̇)"}};
}

// The quadrotor keys both tasks share (data/mdps/quad_tasks.h; every other constant keeps its
// QuadrotorParams / VelocityPidParams default).
ParamSpecs QuadrotorParamSpecs() {
  const QuadrotorMdpOptions d;
  return {{.name = "action_repeat", .kind = ParamKind::kInteger,
           .fallback = {double(d.action_repeat)}, .lower = 1,
           .doc = "simulator steps per decision"},
          {.name = "start_position", .kind = ParamKind::kList,
           .fallback = Values(d.start_position), .doc = "m, NED, the start's mean"},
          {.name = "start_velocity", .kind = ParamKind::kList,
           .fallback = Values(d.start_velocity), .doc = "m/s, NED, the start's mean"},
          {.name = "start_sigma", .fallback = {d.start_sigma}, .lower = 0,
           .doc = "m, std of the start position per axis"},
          {.name = "start_velocity_sigma", .fallback = {d.start_velocity_sigma}, .lower = 0,
           .doc = "m/s, std of the start velocity per axis"},
          {.name = "launch_height", .fallback = {d.launch_height}, .lower = 0,
           .lower_open = true, .doc = "m above ground of the NED origin"},
          {.name = "area_lower", .kind = ParamKind::kList, .fallback = Values(d.area_lower),
           .doc = "m, NED, the flight area's lower corner (leaving it is a crash)"},
          {.name = "area_upper", .kind = ParamKind::kList, .fallback = Values(d.area_upper),
           .doc = "m, NED, its upper corner"},
          {.name = "mean_wind_w20", .fallback = {d.wind.mean_w20}, .lower = 0,
           .doc = "m/s, mean wind at 20 ft; 0: none"},
          {.name = "wind_direction", .fallback = {d.wind.direction},
           .doc = "rad clockwise from north, where the mean wind comes from"},
          {.name = "turbulence_w20", .fallback = {d.wind.turbulence_w20}, .lower = 0,
           .doc = "m/s, the turbulence's intensity at 20 ft; 0: none"},
          {.name = "process_noise_std", .fallback = {d.body.process_noise_std}, .lower = 0,
           .doc = "std of the simulator's process noise"},
          {.name = "dt", .fallback = {d.body.dt}, .lower = 0, .lower_open = true,
           .doc = "s per simulator step"},
          {.name = "max_velocity", .fallback = {d.pid.max_velocity}, .lower = 0,
           .lower_open = true, .doc = "m/s, the velocity controller's set-point clamp"}};
}

ParamSpecs QuadNavigationParamSpecs() {
  const QuadNavigationOptions d;
  ParamSpecs s = QuadrotorParamSpecs();
  s.push_back({.name = "target", .kind = ParamKind::kList, .fallback = Values(d.target),
               .doc = "m, NED, the point to reach (§3.1.4)"});
  s.push_back({.name = "reward_bandwidth", .fallback = {d.reward_bandwidth}, .lower = 0,
               .lower_open = true, .doc = "σ_r in r = exp(-‖p - p_targ‖² / σ_r)"});
  s.push_back({.name = "speed", .fallback = {d.speed}, .lower = 0, .lower_open = true,
               .doc = "m/s of every direction action"});
  s.push_back({.name = "directions", .kind = ParamKind::kInteger,
               .fallback = {double(d.directions)}, .lower = 1,
               .doc = "directions on the sphere; with hover, |A| = directions + 1"});
  return s;
}

ParamSpecs QuadHoldingParamSpecs() {
  const QuadHoldingOptions d;
  ParamSpecs s = QuadrotorParamSpecs();
  // The start is on the orbit, flying along it: start_position and start_velocity follow
  // radius and target_speed.
  std::erase_if(s, [](const ParamSpec& p) {
    return p.name == "start_position" || p.name == "start_velocity";
  });
  s.push_back({.name = "radius", .fallback = {d.radius}, .lower = 0, .lower_open = true,
               .doc = "m, ρ_targ, the orbit about the launch point's vertical (§5.2.1)"});
  s.push_back({.name = "target_speed", .fallback = {d.target_speed}, .lower = 0,
               .doc = "m/s, c_targ, the speed along the orbit"});
  s.push_back({.name = "sigma_radius", .fallback = {d.sigma_radius}, .lower = 0,
               .lower_open = true, .doc = "m, σ_ρ of the reward"});
  s.push_back({.name = "sigma_speed", .fallback = {d.sigma_speed}, .lower = 0,
               .lower_open = true, .doc = "m/s, σ_c of the reward"});
  s.push_back({.name = "grid_max", .fallback = {d.grid_max}, .lower = 0, .lower_open = true,
               .doc = "m/s, the planar set-points span [-grid_max, grid_max]²"});
  s.push_back({.name = "grid_points", .kind = ParamKind::kInteger,
               .fallback = {double(d.grid_points)}, .lower = 2,
               .doc = "set-points per axis: |A| = grid_points²"});
  return s;
}

std::unique_ptr<Mdp> MakeMountainCar(bool noise, const Params& p, std::string* error) {
  MountainCarOptions o;
  o.noise = noise;
  if (!p.Get("action_repeat", &o.action_repeat, error) || !p.Get("noise_std", &o.noise_std, error) ||
      !p.Get("start_mean", &o.start_mean, error) || !p.Get("start_sigma", &o.start_sigma, error) ||
      !o.IsValid(error))
    return nullptr;
  return std::make_unique<MountainCar>(o);
}

std::unique_ptr<Mdp> MakeCartPole(bool noise, const Params& p, std::string* error) {
  CartPoleOptions o;
  o.noise = noise;
  if (!p.Get("action_repeat", &o.action_repeat, error) ||
      !p.Get("force_noise", &o.force_noise, error) || !p.Get("dt", &o.dt, error) ||
      !p.Get("start_mean", &o.start_mean, error) || !p.Get("start_sigma", &o.start_sigma, error) ||
      !o.IsValid(error))
    return nullptr;
  return std::make_unique<CartPole>(o);
}

bool ReadQuadrotorOptions(const Params& p, QuadrotorMdpOptions* o, std::string* error) {
  return p.Get("action_repeat", &o->action_repeat, error) &&
         p.Get("start_sigma", &o->start_sigma, error) &&
         p.Get("start_velocity_sigma", &o->start_velocity_sigma, error) &&
         p.Get("launch_height", &o->launch_height, error) &&
         p.Get("area_lower", &o->area_lower, error) && p.Get("area_upper", &o->area_upper, error) &&
         p.Get("mean_wind_w20", &o->wind.mean_w20, error) &&
         p.Get("wind_direction", &o->wind.direction, error) &&
         p.Get("turbulence_w20", &o->wind.turbulence_w20, error) &&
         p.Get("process_noise_std", &o->body.process_noise_std, error) &&
         p.Get("dt", &o->body.dt, error) && p.Get("max_velocity", &o->pid.max_velocity, error);
}

std::unique_ptr<Mdp> MakeQuadNavigation(bool noise, const Params& p, std::string* error) {
  QuadNavigationOptions o;
  o.quad.noise = noise;
  if (!ReadQuadrotorOptions(p, &o.quad, error) ||
      !p.Get("start_position", &o.quad.start_position, error) ||
      !p.Get("start_velocity", &o.quad.start_velocity, error) || !p.Get("target", &o.target, error) ||
      !p.Get("reward_bandwidth", &o.reward_bandwidth, error) || !p.Get("speed", &o.speed, error) ||
      !p.Get("directions", &o.directions, error) || !o.IsValid(error))
    return nullptr;
  return std::make_unique<QuadNavigation>(o);
}

std::unique_ptr<Mdp> MakeQuadHolding(bool noise, const Params& p, std::string* error) {
  QuadHoldingOptions o;
  o.quad.noise = noise;
  if (!p.Get("radius", &o.radius, error) || !p.Get("target_speed", &o.target_speed, error))
    return nullptr;
  o.quad.start_position = Eigen::Vector3d(o.radius, 0.0, 0.0);  // on the orbit, flying east
  o.quad.start_velocity = Eigen::Vector3d(0.0, o.target_speed, 0.0);
  if (!ReadQuadrotorOptions(p, &o.quad, error) ||
      !p.Get("sigma_radius", &o.sigma_radius, error) ||
      !p.Get("sigma_speed", &o.sigma_speed, error) || !p.Get("grid_max", &o.grid_max, error) ||
      !p.Get("grid_points", &o.grid_points, error) || !o.IsValid(error))
    return nullptr;
  return std::make_unique<QuadHolding>(o);
}

struct Entry {
  const char* name;
  ParamSpecs (*params)();
  std::unique_ptr<Mdp> (*make)(bool, const Params&, std::string*);
};
// One line per MDP.
const Entry kRegistry[] = {
    {.name = "mountain_car", .params = MountainCarParamSpecs, .make = MakeMountainCar},
    {.name = "cart_pole", .params = CartPoleParamSpecs, .make = MakeCartPole},
    {.name = "quad_navigation", .params = QuadNavigationParamSpecs, .make = MakeQuadNavigation},
    {.name = "quad_holding", .params = QuadHoldingParamSpecs, .make = MakeQuadHolding},
};

}  // namespace

std::vector<std::string> MdpNames() {
  std::vector<std::string> names;
  for (const auto& e : kRegistry) names.push_back(e.name);
  return names;
}

ParamSpecs MdpParamSpecs(const std::string& name) {
  for (const auto& e : kRegistry)
    if (name == e.name) return e.params();
  return {};
}

std::unique_ptr<Mdp> MakeMdp(const std::string& name, bool noise, const Params& params,
                             std::string* error) {
  for (const auto& e : kRegistry) {
    if (name != e.name) continue;
    Params effective;  // every key, defaults filled in
    if (!ValidateParams(e.params(), params, "mdp", name, &effective, error)) return nullptr;
    return e.make(noise, effective, error);
  }
  *error = "unknown MDP '" + name + "' (known: " + JoinNames(MdpNames()) + ")";
  return nullptr;
}

}  // namespace cmerl
