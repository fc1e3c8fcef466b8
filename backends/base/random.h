#pragma once
// The one random engine of a run. Seeded from the run's seed; nothing reads the clock.
// std::mt19937_64 with libstdc++'s distributions is bit-reproducible on the same build.
#include <cstdint>
#include <random>

namespace cmerl {

using Rng = std::mt19937_64;

inline double StandardNormal(Rng& rng) { return std::normal_distribution<double>(0.0, 1.0)(rng); }
inline double Uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
inline int UniformInt(Rng& rng, int lo, int hi_inclusive) {
  return std::uniform_int_distribution<int>(lo, hi_inclusive)(rng);
}

}  // namespace cmerl
