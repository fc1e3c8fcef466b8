#include "data/atomic_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace cmerl {

bool WriteFileAtomically(const std::string& path, const std::string& text, std::string* error) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.flush();
    if (!out) {
      *error = "cannot write " + tmp;
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    *error = "cannot rename " + tmp + ": " + ec.message();
    return false;
  }
  return true;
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
  const fs::path probe = fs::path(dir) / ".cmerl_write_probe.tmp";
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
