#pragma once
// What every benchmark of bench/ reports and how the long ones run. The work per iteration goes
// into counters `flops` and `bytes`; bench/report/bench_report.cc divides them by the GEMM peak
// (BM_Gemm) and stream bandwidth (BM_Stream) measured in the same run to give each its floor.
#include <benchmark/benchmark.h>

namespace cmerl {

// Zero counters are left out: their aggregates would be 0/0.
inline void Work(benchmark::State& state, double flops, double bytes) {
  if (flops > 0) state.counters["flops"] = flops;
  if (bytes > 0) state.counters["bytes"] = bytes;
}

// One iteration for the large sizes: at n = 8000 a factorisation is seconds, and `make bench`
// must stay under ~10 minutes on two shared cores.
template <typename B>
B* Sized(B* b) {
  return b->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime()->Iterations(1);
}

}  // namespace cmerl
