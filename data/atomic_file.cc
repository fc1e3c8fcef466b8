#include "data/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace cmerl {

std::string TemporaryPathFor(const std::string& path) {
  static std::atomic<unsigned long> counter{0};
  char host[256] = "host";
  gethostname(host, sizeof host - 1);
  host[sizeof host - 1] = '\0';
  return path + "." + host + "." + std::to_string(getpid()) + "." +
         std::to_string(counter.fetch_add(1)) + ".tmp";
}

namespace {

bool SyncFile(const std::string& path, int flags) {
  const int fd = open(path.c_str(), flags);
  if (fd < 0) return false;
  const bool ok = fsync(fd) == 0;
  return close(fd) == 0 && ok;
}

}  // namespace

bool CommitTemporary(const std::string& tmp, const std::string& path, std::string* error) {
  std::error_code ec;
  if (!SyncFile(tmp, O_RDONLY)) {
    *error = "cannot sync " + tmp;
    std::filesystem::remove(tmp, ec);
    return false;
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    *error = "cannot rename " + tmp + ": " + ec.message();
    std::filesystem::remove(tmp, ec);
    return false;
  }
  // The rename itself is durable once the directory is synced (where the filesystem allows).
  const std::string dir = std::filesystem::path(path).parent_path().string();
  SyncFile(dir.empty() ? "." : dir, O_RDONLY | O_DIRECTORY);
  return true;
}

bool WriteFileAtomically(const std::string& path, const std::string& text, std::string* error) {
  const std::string tmp = TemporaryPathFor(path);
  const int fd = open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
  if (fd < 0) {
    *error = "cannot write " + path + ": " + std::strerror(errno);
    return false;
  }
  size_t done = 0;
  int failure = 0;  // the errno of the write or sync that failed (a full disk: ENOSPC)
  while (done < text.size()) {
    const ssize_t n = write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      failure = n < 0 ? errno : ENOSPC;
      break;
    }
    done += static_cast<size_t>(n);
  }
  if (failure == 0 && fsync(fd) != 0) failure = errno;
  if (close(fd) != 0 && failure == 0) failure = errno;
  if (failure != 0) {
    *error = "cannot write " + path + ": " + std::strerror(failure);
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    return false;
  }
  return CommitTemporary(tmp, path, error);
}

bool EnsureWritableDirectory(const std::string& dir, std::string* error) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (dir.empty()) {
    *error = "empty output directory";
    return false;
  }
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    *error = "cannot create " + dir + ": it exists and is not a directory";
    return false;
  }
  fs::create_directories(dir, ec);
  if (ec) {
    *error = "cannot create " + dir + ": " + ec.message();
    return false;
  }
  // Root passes every permission check, and /proc refuses only at write time: try a write.
  const fs::path probe = TemporaryPathFor((fs::path(dir) / ".cmerl_write_probe").string());
  {
    std::ofstream out(probe, std::ios::binary);
    out << "probe";
    out.flush();
    if (!out) {
      *error = "cannot write into " + dir;
      fs::remove(probe, ec);
      return false;
    }
  }
  fs::remove(probe, ec);
  return true;
}

std::string ReadFileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  if (in) text << in.rdbuf();
  return text.str();
}

}  // namespace cmerl
