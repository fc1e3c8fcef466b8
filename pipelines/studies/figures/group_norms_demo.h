#pragma once
// Figure 6.10 (thesis §6.3.2): ACCME's sparsification of its last layer. Runs `fig6_6`'s ACCME
// (mountain car, TopNMax N = 40) for `iterations` policy iterations and records, after each
// fit k, the group norms ‖w_j‖₂ of W's rows at the end of the initial phase (minibatch M/3) and
// of the shrinkage phase (2M/3, before pruning). Writes DIR/fig6_10.csv (k, phase, rank, norm:
// the norms sorted largest first) and DIR/fig6_10.png|svg.
#include <cstdint>
#include <string>

namespace cmerl {

struct GroupNormsOptions {
  int iterations = 3;  // k = 1, 2, 3 as the thesis draws
  std::uint64_t seed = 1;
};

bool WriteGroupNormsDemo(const GroupNormsOptions& options, const std::string& dir,
                         std::string* error);

}  // namespace cmerl
