#pragma once
// OpenBLAS's thread count for a scope. It is one setting for the whole process, not per thread.
// - Models that parallelise many small solves with OpenMP (CCME's lassos, one per state-action)
//   make many small BLAS calls in between; OpenBLAS's own threads then busy-wait (sched_yield)
//   after each call, and on two cores they took about 40% of the CPU from the OpenMP threads
//   (perf, CCME on mountain car).
// - `reproduce --jobs J` runs J runs as threads of one process: each calling a BLAS of all the
//   cores oversubscribes them (perf of fig4_4's grid on 2 jobs: 17% of the samples in
//   exec_blas_async, 8% more in sched_yield and task switches), so the DAG gives each job its
//   share of the cores for BLAS as for OpenMP.
// Looked up at run time, so a build against another BLAS links and this does nothing.
#include <dlfcn.h>

namespace cmerl {

class ScopedBlasThreads {
 public:
  explicit ScopedBlasThreads(int threads) {
    set_ = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
    auto get = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
    if (!set_ || !get) return;
    saved_ = get();
    set_(threads);
  }
  ~ScopedBlasThreads() {
    if (set_ && saved_ > 0) set_(saved_);
  }
  ScopedBlasThreads(const ScopedBlasThreads&) = delete;
  ScopedBlasThreads& operator=(const ScopedBlasThreads&) = delete;

 private:
  void (*set_)(int) = nullptr;
  int saved_ = 0;
};

}  // namespace cmerl
