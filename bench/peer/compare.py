#!/usr/bin/env python3
"""Prints cmerl's run beside the NumPy/SciPy peer's (`make bench-peer`): seconds per iteration
and stage, their ratios, and both runs' returns with 95 % t-intervals over the evaluation
episodes, so the comparison is seen to be of the same work.

    python3 bench/peer/compare.py CMERL_RUN_DIR PEER_CSV
"""
import csv
import math
import sys

T975 = 2.093  # Student's t, 19 degrees of freedom (20 evaluation episodes)


def read(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def interval(mean, std, episodes=20):
    half = T975 * std / math.sqrt(episodes)
    return f"{mean:6.2f} [{mean - half:6.2f}, {mean + half:6.2f}]"


def main():
    run_dir, peer_csv = sys.argv[1], sys.argv[2]
    timings = {int(r["iteration"]): r for r in read(f"{run_dir}/timings.csv")}
    results = {int(r["iteration"]): r for r in read(f"{run_dir}/results.csv")}
    peer = {int(r["iteration"]): r for r in read(peer_csv)}
    stages = ("model_seconds", "planning_seconds", "iteration_seconds")
    print(f"{'iter':>4} {'n':>5} | {'cmerl return [95%]':>25} {'peer return [95%]':>25} | "
          + " | ".join(f"{s.split('_')[0]:>8} s cmerl/peer ratio" for s in stages))
    totals = {s: [0.0, 0.0] for s in stages}
    for k in sorted(set(timings) & set(peer)):
        t, r, p = timings[k], results[k], peer[k]
        cells = []
        for s in stages:
            a, b = float(t[s]), float(p[s])
            totals[s][0] += a
            totals[s][1] += b
            cells.append(f"{a:7.2f} {b:7.2f} {b / a if a > 0 else math.inf:6.1f}×")
        print(f"{k:4d} {t['samples']:>5} | "
              f"{interval(float(r['return']), float(r['return_std'])):>25} "
              f"{interval(float(p['return']), float(p['return_std'])):>25} | " + " | ".join(cells))
    print("whole run: " + ", ".join(
        f"{s.split('_')[0]} {a:.1f} s against {b:.1f} s ({b / a:.1f}×)"
        for s, (a, b) in totals.items()))
    last = max(set(timings) & set(peer))
    print(f"final return: cmerl {interval(float(results[last]['return']), float(results[last]['return_std']))}, "
          f"peer {interval(float(peer[last]['return']), float(peer[last]['return_std']))}")


if __name__ == "__main__":
    main()
