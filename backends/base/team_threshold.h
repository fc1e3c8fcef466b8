#pragma once
// When a loop of light items (a lasso or an L1 projection per column) is worth an OpenMP team.
// Fork and join cost microseconds on an idle machine but milliseconds when the other core is
// busy, since the join waits for the other thread's time slice; a rollout asks for one column
// per evaluation episode (20 in the thesis's loops), each 50–500 µs of work. One CCME
// navigation iteration on two threads, beside two other jobs, took 117 s of wall time with a
// team per rollout step and 16.6 s without (12.6 s on one thread). Below this many items the
// loop runs on the calling thread; the bits are the same either way, each item being computed
// by one thread in one order.
#include <Eigen/Core>

namespace cmerl {

constexpr Eigen::Index kMinItemsForATeam = 64;

inline bool WorthATeam(Eigen::Index items) { return items >= kMinItemsForATeam; }

}  // namespace cmerl
