#pragma once
// Where cmerl finds the files runs read: the experiments (pipelines/experiments/) and the
// reference data (data/reference/: goldens, offline datasets), laid out as in the repository.
// No path is compiled in, so a build tree and an install are both relocatable:
//   1. $CMERL_DATA_DIR, when set;
//   2. else the nearest `share/cmerl` in the directories above the binary that holds this code
//      (the cmerl executable or the Python module): an install's <prefix>/share/cmerl, or the
//      build tree's share/cmerl, a link to the source tree that CMake makes.
// Empty when neither exists.
#include <string>

namespace cmerl {

std::string DataRoot();
// `path` as written in a config or on the command line: kept when it exists relative to the
// working directory (or is absolute), else taken relative to DataRoot().
std::string ResolveDataPath(const std::string& path);

}  // namespace cmerl
