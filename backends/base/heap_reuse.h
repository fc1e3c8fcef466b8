#pragma once
#include <cstddef>

namespace cmerl {

// Keeps freed memory in the process's heap for the next allocation, instead of returning it to
// the kernel. The loop frees each iteration's pseudo-MDP (1.9 GB of CSR arrays for KS at n = 4000
// on the quadrocopter) and then builds one of the same size: with glibc's defaults every page of
// it is faulted in again, about 2.3 s/GiB on these machines. Blocks up to 32 MiB (glibc's
// largest mmap threshold) then come from the heap, and the heap is never trimmed, so the resident
// size stays at the run's peak. Addresses change, not arithmetic: Eigen aligns its own buffers.
void KeepFreedMemoryForReuse();

// Asks the kernel to back the whole 2 MiB pages inside [data, data + bytes) with transparent huge
// pages before their first touch. These machines run THP in `madvise` mode, so a large matrix
// otherwise faults in 4 KiB at a time (215 k minor faults in one seed of `make bench-peer`) and
// its TLB reach is 512× smaller. A hint only: nothing changes where THP is off or `always`.
void AdviseHugePages(void* data, std::size_t bytes);

}  // namespace cmerl
