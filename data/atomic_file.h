#pragma once
// Files that are either absent or complete: written to `path.tmp` and renamed over `path`
// (rename is atomic on POSIX), so a process killed mid-write leaves no partial results file.
#include <string>

namespace cmerl {

bool WriteFileAtomically(const std::string& path, const std::string& text, std::string* error);

}  // namespace cmerl
