#include "data/mdps/registry.h"

#include "data/mdps/cart_pole.h"
#include "data/mdps/mountain_car.h"

namespace cmerl {

namespace {

std::unique_ptr<Mdp> MakeMountainCar(bool noise, const Params& p, std::string* error) {
  MountainCarOptions o;
  o.noise = noise;
  if (!p.Get("action_repeat", &o.action_repeat, error) || !p.Get("noise_std", &o.noise_std, error) ||
      !p.Get("start_mean", &o.start_mean, error) || !p.Get("start_sigma", &o.start_sigma, error) ||
      !CheckAllUsed(p, "mountain_car", error) || !o.IsValid(error))
    return nullptr;
  return std::make_unique<MountainCar>(o);
}

std::unique_ptr<Mdp> MakeCartPole(bool noise, const Params& p, std::string* error) {
  CartPoleOptions o;
  o.noise = noise;
  if (!p.Get("action_repeat", &o.action_repeat, error) ||
      !p.Get("force_noise", &o.force_noise, error) || !p.Get("dt", &o.dt, error) ||
      !p.Get("start_mean", &o.start_mean, error) || !p.Get("start_sigma", &o.start_sigma, error) ||
      !CheckAllUsed(p, "cart_pole", error) || !o.IsValid(error))
    return nullptr;
  return std::make_unique<CartPole>(o);
}

struct Entry {
  const char* name;
  std::unique_ptr<Mdp> (*make)(bool, const Params&, std::string*);
};
// One line per MDP.
const Entry kRegistry[] = {
    {"mountain_car", MakeMountainCar},
    {"cart_pole", MakeCartPole},
};

}  // namespace

std::vector<std::string> MdpNames() {
  std::vector<std::string> names;
  for (const auto& e : kRegistry) names.push_back(e.name);
  return names;
}

std::unique_ptr<Mdp> MakeMdp(const std::string& name, bool noise, const Params& params,
                             std::string* error) {
  for (const auto& e : kRegistry)
    if (name == e.name) return e.make(noise, params, error);
  std::string known;
  for (const auto& n : MdpNames()) known += (known.empty() ? "" : ", ") + n;
  *error = "unknown MDP '" + name + "' (known: " + known + ")";
  return nullptr;
}

}  // namespace cmerl
