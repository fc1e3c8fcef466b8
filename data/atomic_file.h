#pragma once
// Whole files. Written so that they are either absent or complete: to a temporary name unique to
// the process (`path.<host>.<pid>.<n>.tmp`, so two processes writing the same file, on one
// machine or on a shared filesystem, never write into each other's), synced to disk, then
// renamed over `path` (atomic on POSIX) and the directory synced: a process killed mid-write,
// or a node that loses power, leaves no partial results file. The last rename wins.
#include <string>

namespace cmerl {

bool WriteFileAtomically(const std::string& path, const std::string& text, std::string* error);

// The temporary name for `path` that the next write of this process uses.
std::string TemporaryPathFor(const std::string& path);
// fsync `tmp`, rename it over `path`, fsync the directory; removes `tmp` on failure.
bool CommitTemporary(const std::string& tmp, const std::string& path, std::string* error);

// Makes `dir` (and its parents) if needed and proves it writable by creating and removing a
// probe file, so a command can fail in one line before computing, not after. Parents it had to
// create stay (empty) when the command fails later.
bool EnsureWritableDirectory(const std::string& dir, std::string* error);

// The file's bytes; empty when it cannot be read.
std::string ReadFileText(const std::string& path);

}  // namespace cmerl
