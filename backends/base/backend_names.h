#pragma once
// Names chosen in a config (a backend, an MDP, an algorithm, a key) and the one-line error
// that lists the known ones when a name is not among them.
#include <string>
#include <vector>

namespace cmerl {

// "a, b, c", or "none" for no names.
inline std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

// A backend chosen by name, read by the capability's FromString(name, &type) (kernel systems,
// lassos): true for an empty name (the default stays) or a known one; else false with
// "unknown backend 'x' for <model> (<what>: a, b)".
template <typename Type>
bool ParseBackendName(const std::string& name, const std::string& model, const std::string& what,
                      const std::vector<std::string>& names, Type* type, std::string* error) {
  if (name.empty() || FromString(name, type)) return true;
  *error = "unknown backend '" + name + "' for " + model + " (" + what + ": " + JoinNames(names) +
           ")";
  return false;
}

}  // namespace cmerl
