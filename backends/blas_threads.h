#pragma once
// One BLAS thread for a scope. Models that parallelise many small solves with OpenMP (CCME's
// lassos, one per state-action) make many small BLAS calls in between; OpenBLAS's own threads
// then busy-wait (sched_yield) after each call, and on two cores they took about 40% of the CPU
// from the OpenMP threads (perf, CCME on mountain car). Looked up at run time, so a build
// against another BLAS links and this does nothing.
#include <dlfcn.h>

namespace cmerl {

class ScopedSingleBlasThread {
 public:
  ScopedSingleBlasThread() {
    set_ = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
    auto get = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
    if (!set_ || !get) return;
    saved_ = get();
    set_(1);
  }
  ~ScopedSingleBlasThread() {
    if (set_ && saved_ > 0) set_(saved_);
  }
  ScopedSingleBlasThread(const ScopedSingleBlasThread&) = delete;
  ScopedSingleBlasThread& operator=(const ScopedSingleBlasThread&) = delete;

 private:
  void (*set_)(int) = nullptr;
  int saved_ = 0;
};

}  // namespace cmerl
