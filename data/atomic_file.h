#pragma once
// Whole files. Written so that they are either absent or complete: to `path.tmp`, then renamed
// over `path` (rename is atomic on POSIX), so a process killed mid-write leaves no partial
// results file.
#include <string>

namespace cmerl {

bool WriteFileAtomically(const std::string& path, const std::string& text, std::string* error);

// Makes `dir` (and its parents) if needed and proves it writable by creating and removing a
// probe file, so a command can fail in one line before computing, not after. Parents it had to
// create stay (empty) when the command fails later.
bool EnsureWritableDirectory(const std::string& dir, std::string* error);

// The file's bytes; empty when it cannot be read.
std::string ReadFileText(const std::string& path);

}  // namespace cmerl
