#include "backends/base/heap_reuse.h"

#include <malloc.h>
#include <sys/mman.h>

#include <cstdint>

namespace cmerl {

void KeepFreedMemoryForReuse() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc refuses more than HEAP_MAX_SIZE / 2 = 32 MiB
  mallopt(M_TRIM_THRESHOLD, -1);        // negative: never trim (mallopt(3): "disables trimming")
}

void AdviseHugePages(void* data, std::size_t bytes) {
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t last = (begin + bytes) & ~(kHuge - 1);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
}

}  // namespace cmerl
