#!/usr/bin/env python3
"""Prints cmerl's runs beside the NumPy/SciPy peer's (`make bench-peer`): seconds per iteration
and stage, summed over seeds, their ratios, and the returns of both sides as means over seeds
with 95 % t-intervals over seeds. The two sides draw from different random streams (and break
the greedy argmax's ties differently), so one seed's trajectories are different draws; the
seed means are what should agree if the work is the same.

    python3 bench/peer/compare.py DIR    (DIR/cmerl_seedS/ and DIR/peer_seedS.csv, S = 1, 2, ...)

With DIR/floor.json (floor.py's single-thread peaks, measured in the same `make bench-peer`), it
also prints the floor of each seed's run and cmerl's time against it.
"""
import csv
import glob
import json
import math
import os
import re
import statistics
import sys

import yaml

T975 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306,
        9: 2.262}  # Student's t quantiles by degrees of freedom


ACTIONS = 3  # cart-pole's
TARGET = 1.25  # cmerl's whole run against its floor


def floor_work(samples, horizon, eval_episodes):
    """The flop and bytes no implementation of the factored CME-Schur-L1ProjSparse loop can do
    without, summed over iterations at support sizes n = `samples` (m = the rows each adds):
    - evaluation: horizon steps × eval_episodes states × 2n² (one product with the factor);
    - the support weights' block update: 2n²m(|A| + 2);
    - the inverse's append (A⁻¹B and its rank-m update): 4n²m;
    - collection: two episodes, whose horizon steps each read A⁻¹ of the previous iteration
      once (8n² bytes), bound by memory rather than flop."""
    flop = bytes_read = 0.0
    previous = 0
    for n in samples:
        m = n - previous
        flop += horizon * eval_episodes * 2.0 * n * n + 2.0 * n * n * m * (ACTIONS + 2) \
            + 4.0 * n * n * m
        bytes_read += horizon * 8.0 * previous * previous
        previous = n
    return flop, bytes_read


def print_floor(root, runs, iterations):
    path = os.path.join(root, "floor.json")
    if not os.path.exists(path):
        return
    with open(path) as f:
        peaks = json.load(f)
    seed = next(iter(runs))
    with open(os.path.join(root, f"cmerl_seed{seed}", "manifest.json")) as f:
        config = json.load(f)["config_yaml"]
    loop = yaml.safe_load(config)["loop"]
    gemm, reads = peaks["gemm_flop_per_second"], peaks["gemv_bytes_per_second"]
    # The same work at the GEMM peak of the kernels cmerl's BLAS is pinned to (Haswell's AVX2
    # ones): no floor, since cmerl's own thin product runs above it, but what its GEMMs can reach.
    pinned = peaks.get("gemm_pinned_flop_per_second", gemm)
    ratios, pinned_ratios = [], []
    for s, (t, _, _) in runs.items():
        flop, bytes_read = floor_work([int(t[k]["samples"]) for k in iterations],
                                      loop["horizon"], loop["eval_episodes"])
        floor = flop / gemm + bytes_read / reads
        ours = sum(float(t[k]["iteration_seconds"]) for k in iterations)
        ratios.append(ours / floor)
        pinned_ratios.append(ours / (flop / pinned + bytes_read / reads))
        print(f"  seed {s}: floor {flop:.3g} flop + {bytes_read:.3g} bytes = {floor:.2f} s; "
              f"cmerl {ours:.2f} s, {ours / floor:.2f}× its floor")
    cores = ", ".join(f"{core} {v / 1e9:.1f}" for core, v in peaks.get("gemm_by_core", {}).items())
    print(f"floor: one thread, measured in this run: GEMM {gemm / 1e9:.1f} GFLOP/s "
          f"(by OpenBLAS core: {cores or 'one measured'}), matrix-vector reads "
          f"{reads / 1e9:.1f} GB/s; cmerl's whole run is {statistics.fmean(ratios):.2f}× its floor "
          f"(target ≤ {TARGET}×: {'met' if max(ratios) <= TARGET else 'not met'})")
    if pinned != gemm:
        print(f"  against the same work at the pinned kernels' GEMM peak ({pinned / 1e9:.1f} "
              f"GFLOP/s; no floor, as the thin product runs above it): "
              f"{statistics.fmean(pinned_ratios):.2f}×")


def read(path):
    with open(path) as f:
        return {int(r["iteration"]): r for r in csv.DictReader(f)}


def interval(values):
    mean = statistics.fmean(values)
    if len(values) < 2:
        return f"{mean:6.2f}"
    half = T975.get(len(values) - 1, 1.96) * statistics.stdev(values) / math.sqrt(len(values))
    return f"{mean:6.2f} [{mean - half:6.2f}, {mean + half:6.2f}]"


def main():
    root = sys.argv[1]
    seeds = sorted(int(re.search(r"(\d+)$", d).group(1))
                   for d in glob.glob(os.path.join(root, "cmerl_seed*")))
    seeds = [s for s in seeds if os.path.exists(os.path.join(root, f"peer_seed{s}.csv"))]
    if not seeds:
        raise SystemExit(f"{root}: no (cmerl_seedS, peer_seedS.csv) pair")
    runs = {s: (read(os.path.join(root, f"cmerl_seed{s}", "timings.csv")),
                read(os.path.join(root, f"cmerl_seed{s}", "results.csv")),
                read(os.path.join(root, f"peer_seed{s}.csv"))) for s in seeds}
    iterations = sorted(set.intersection(*[set(t) & set(p) for t, _, p in runs.values()]))
    stages = ("model_seconds", "planning_seconds", "iteration_seconds")
    print(f"seeds {', '.join(map(str, seeds))}; seconds summed over seeds, returns as seed means")
    print(f"{'iter':>4} {'n':>5} | {'cmerl return [95%]':>25} {'peer return [95%]':>25} | "
          + " | ".join(f"{s.split('_')[0]:>8} s peer/cmerl ratio" for s in stages))
    totals = {s: [0.0, 0.0] for s in stages}
    for k in iterations:
        cells = []
        for s in stages:
            a = sum(float(t[k][s]) for t, _, _ in runs.values())
            b = sum(float(p[k][s]) for _, _, p in runs.values())
            totals[s][0] += a
            totals[s][1] += b
            cells.append(f"{a:7.2f} {b:7.2f} {b / a if a > 0 else math.inf:6.1f}×")
        ours = [float(r[k]["return"]) for _, r, _ in runs.values()]
        peer = [float(p[k]["return"]) for _, _, p in runs.values()]
        print(f"{k:4d} {runs[seeds[0]][0][k]['samples']:>5} | {interval(ours):>25} "
              f"{interval(peer):>25} | " + " | ".join(cells))
    print("whole run: " + ", ".join(
        f"{s.split('_')[0]} {a:.1f} s against {b:.1f} s ({b / a:.1f}×)"
        for s, (a, b) in totals.items()))
    for s in seeds:
        t, _, p = runs[s]
        a = sum(float(t[k]["iteration_seconds"]) for k in iterations)
        b = sum(float(p[k]["iteration_seconds"]) for k in iterations)
        print(f"  seed {s}: {a:.1f} s against {b:.1f} s ({b / a:.1f}×)")
    print_floor(root, runs, iterations)
    last = iterations[-1]
    for label, pick in (("final return", lambda rows: float(rows[last]["return"])),
                        ("mean return over iterations",
                         lambda rows: statistics.fmean(float(rows[k]["return"]) for k in iterations))):
        ours = [pick(r) for _, r, _ in runs.values()]
        peer = [pick(p) for _, _, p in runs.values()]
        print(f"{label}: cmerl {interval(ours)}, peer {interval(peer)}  "
              f"(per seed: {' '.join(f'{x:.2f}' for x in ours)} against "
              f"{' '.join(f'{x:.2f}' for x in peer)})")


if __name__ == "__main__":
    main()
