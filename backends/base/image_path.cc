#include "backends/base/image_path.h"

#include <dlfcn.h>

namespace cmerl {

std::filesystem::path ImagePath() {
  namespace fs = std::filesystem;
  Dl_info info{};
  std::error_code ec;
  fs::path p;
  if (dladdr(reinterpret_cast<void*>(&ImagePath), &info) != 0 && info.dli_fname != nullptr)
    p = fs::canonical(info.dli_fname, ec);
  if (p.empty() || ec) p = fs::canonical("/proc/self/exe", ec);
  return ec ? fs::path() : p;
}

}  // namespace cmerl
