#pragma once
// The file the calling code was loaded from: the executable, or the shared object linking cmerl
// (the Python module). Files that ship beside cmerl (its data, the network module) are looked up
// from there, so that a build tree and an install both stay relocatable: no path is compiled in.
#include <filesystem>

namespace cmerl {

// Canonical; /proc/self/exe where the loader cannot say; empty when neither resolves.
std::filesystem::path ImagePath();

}  // namespace cmerl
