#include "pipelines/run/data_root.h"

#include <cstdlib>
#include <filesystem>

#include "backends/base/image_path.h"

namespace cmerl {

namespace fs = std::filesystem;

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
