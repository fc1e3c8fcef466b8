#include "backends/base/heap_reuse.h"

#include <malloc.h>

namespace cmerl {

void KeepFreedMemoryForReuse() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc refuses more than HEAP_MAX_SIZE / 2 = 32 MiB
  mallopt(M_TRIM_THRESHOLD, -1);        // negative: never trim (mallopt(3): "disables trimming")
}

}  // namespace cmerl
