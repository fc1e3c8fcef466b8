#!/usr/bin/env python3
"""The floor `make bench-peer` holds cmerl's run to: the least time one core can do the run's
arithmetic in, from this machine's single-thread peaks measured now (the machine is shared, so
the peak is measured in the same run as the times it is held against).

    OPENBLAS_NUM_THREADS=1 python3 bench/peer/floor.py OUT.json

Measures, through the BLAS that cmerl's Eigen calls (libblas.so.3, OpenBLAS here):
- the GEMM peak: the best of 7 products of two 2000 × 2000 matrices, 2n³ flop each;
- the read bandwidth of a matrix-vector product with a 4000 × 4000 matrix (8n² bytes), the
  best of 15: what the collection episodes' steps are bound by.

compare.py turns them into the floor of each seed's run (the work per iteration is
written out there).
"""
import json
import os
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


def main():
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    rng = np.random.default_rng(1)
    n = 2000
    a, b = rng.standard_normal((n, n)), rng.standard_normal((n, n))
    gemm = 2.0 * n ** 3 / best_seconds(lambda: a @ b, 7)
    m = 4000
    big, x = rng.standard_normal((m, m)), rng.standard_normal(m)
    gemv = 8.0 * m * m / best_seconds(lambda: big @ x, 15)
    out = {"gemm_flop_per_second": gemm, "gemm_n": n,
           "gemv_bytes_per_second": gemv, "gemv_n": m,
           "threads": os.environ["OPENBLAS_NUM_THREADS"]}
    with open(sys.argv[1], "w") as f:
        json.dump(out, f, indent=2)
    print(f"floor.py: one thread's GEMM peak {gemm / 1e9:.1f} GFLOP/s (n = {n}), "
          f"matrix-vector reads {gemv / 1e9:.1f} GB/s (n = {m})")


if __name__ == "__main__":
    main()
