#pragma once
// Wall-clock seconds for stage timings (timings.csv). Never used for randomness or results.
#include <chrono>

namespace cmerl {

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double Seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace cmerl
