#!/usr/bin/env python3
"""The floor `make bench-peer` holds cmerl's run to: the least time one core can do the run's
arithmetic in, from this machine's single-thread peaks measured now (the machine is shared, so
the peak is measured in the same run as the times it is held against).

    OPENBLAS_NUM_THREADS=1 python3 bench/peer/floor.py OUT.json

Measures, through the BLAS that cmerl's Eigen calls (libblas.so.3, OpenBLAS here):
- the GEMM peak: the best of 7 products of two 2000 × 2000 matrices, 2n³ flop each, with the
  kernels this environment gives OpenBLAS (OPENBLAS_CORETYPE as set: the goldens and the
  evidence store pin Haswell's AVX2 kernels, so that bits do not depend on the CPU) and with the
  kernels OpenBLAS picks for this CPU itself (OPENBLAS_CORETYPE unset: AVX-512 on these AMD
  EPYC machines). The floor takes the faster: it is the least time the core needs, whatever
  kernel cmerl's own products are pinned to;
- the read bandwidth of a matrix-vector product with a 4000 × 4000 matrix (8n² bytes), the
  best of 15: what the collection episodes' steps are bound by.

compare.py turns them into the floor of each seed's run (the work per iteration is
written out there).
"""
import ctypes
import json
import os
import subprocess
import sys
import time

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")  # one thread, before numpy loads its BLAS

import numpy as np


def best_seconds(f, repeats):
    f()  # first touch and the BLAS's own warm-up, not timed
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - start)
    return best


GEMM_N = 2000


def gemm_peak():
    """(flop per second, the OpenBLAS core whose kernels ran) for this process's BLAS."""
    rng = np.random.default_rng(1)
    a, b = rng.standard_normal((GEMM_N, GEMM_N)), rng.standard_normal((GEMM_N, GEMM_N))
    flops = 2.0 * GEMM_N ** 3 / best_seconds(lambda: a @ b, 7)
    try:
        corename = ctypes.CDLL("libopenblas.so.0").openblas_get_corename
        corename.restype = ctypes.c_char_p
        core = corename().decode()
    except (OSError, AttributeError):
        core = "unknown"
    return flops, core


def main():
    if sys.argv[1:] == ["--gemm"]:  # the child that measures OpenBLAS's own choice of kernels
        print(json.dumps(gemm_peak()))
        return
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    gemm, core = gemm_peak()
    own_env = {k: v for k, v in os.environ.items() if k != "OPENBLAS_CORETYPE"}
    own, own_core = json.loads(subprocess.run([sys.executable, __file__, "--gemm"], env=own_env,
                                              check=True, capture_output=True,
                                              text=True).stdout)
    m = 4000
    rng = np.random.default_rng(2)
    big, x = rng.standard_normal((m, m)), rng.standard_normal(m)
    gemv = 8.0 * m * m / best_seconds(lambda: big @ x, 15)
    out = {"gemm_flop_per_second": max(gemm, own), "gemm_n": GEMM_N,
           "gemm_by_core": {core: gemm, own_core: own} if own_core != core else {core: gemm},
           "gemm_pinned_core": core, "gemm_pinned_flop_per_second": gemm,
           "gemv_bytes_per_second": gemv, "gemv_n": m,
           "threads": os.environ["OPENBLAS_NUM_THREADS"]}
    with open(sys.argv[1], "w") as f:
        json.dump(out, f, indent=2)
    print(f"floor.py: one thread's GEMM peak {gemm / 1e9:.1f} GFLOP/s with {core}'s kernels"
          f" (as set), {own / 1e9:.1f} with {own_core}'s (OpenBLAS's choice), n = {GEMM_N}; "
          f"matrix-vector reads {gemv / 1e9:.1f} GB/s (n = {m})")


if __name__ == "__main__":
    main()
