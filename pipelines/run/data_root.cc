#include "pipelines/run/data_root.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

namespace cmerl {

namespace fs = std::filesystem;

namespace {

// The file this function was loaded from: the executable, or the shared module linking it.
fs::path ImagePath() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&ImagePath), &info) == 0 || info.dli_fname == nullptr)
    return {};
  std::error_code ec;
  fs::path p = fs::canonical(info.dli_fname, ec);
  if (ec) p = fs::canonical("/proc/self/exe", ec);
  return ec ? fs::path() : p;
}

}  // namespace

std::string DataRoot() {
  if (const char* env = std::getenv("CMERL_DATA_DIR"); env && *env) return env;
  std::error_code ec;
  for (fs::path dir = ImagePath().parent_path(); !dir.empty(); dir = dir.parent_path()) {
    const fs::path candidate = dir / "share" / "cmerl";
    if (fs::is_directory(candidate / "pipelines" / "experiments", ec)) return candidate.string();
    if (dir == dir.root_path()) break;
  }
  return "";
}

std::string ResolveDataPath(const std::string& path) {
  if (fs::path(path).is_absolute() || fs::exists(path)) return path;
  const std::string root = DataRoot();
  return root.empty() ? path : (fs::path(root) / path).string();
}

}  // namespace cmerl
