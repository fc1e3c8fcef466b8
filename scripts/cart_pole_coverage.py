#!/usr/bin/env python3
"""Cart-pole data coverage per run: the share of the last 800 transitions near upright and slow
(|theta| < 0.5, |theta_dot| < 2) and spinning (|theta_dot| > 6), from each run's dataset.csv.

usage: python3 scripts/cart_pole_coverage.py [--blocks] [--results DIR] EXPERIMENT ...
  (reads DIR/EXPERIMENT, DIR = results/quick by default)
  default:  per experiment, the mean over its runs' seed 1
  --blocks: per run and seed, both shares in every block of 800 transitions, and the final return
"""
import csv, os, sys, math


def shares(rows):
    up = sum(1 for r in rows if abs(math.remainder(float(r[0]), 2*math.pi)) < 0.5 and abs(float(r[1])) < 2) / len(rows)
    spin = sum(1 for r in rows if abs(float(r[1])) > 6) / len(rows)
    return up, spin


def final_return(dataset):
    return float(list(csv.DictReader(open(dataset.replace("dataset.csv", "results.csv"))))[-1]["return"])


def runs(root, exp, seeds):
    """(run, seed, dataset path) of every finished run (its manifest written)."""
    for name in sorted(os.listdir(os.path.join(root, exp))):
        for seed in seeds(os.path.join(root, exp, name)):
            p = os.path.join(root, exp, name, seed, "dataset.csv")
            if os.path.exists(p) and os.path.exists(p.replace("dataset.csv", "manifest.json")):
                yield name, seed, p


args = sys.argv[1:]
blocks = "--blocks" in args
root = "results/quick"
if "--results" in args:
    root = args[args.index("--results") + 1]
    del args[args.index("--results"):args.index("--results") + 2]
for exp in [a for a in args if a != "--blocks"]:
    if blocks:
        all_seeds = lambda d: sorted(s for s in os.listdir(d) if s.startswith("seed_")) if os.path.isdir(d) else []
        for name, seed, p in runs(root, exp, all_seeds):
            rows = list(csv.reader(open(p)))[1:]
            cells = " ".join("%.1f/%.1f" % tuple(100 * x for x in shares(rows[b:b + 800])) for b in range(0, len(rows), 800))
            print("%s %s %s: upright/spinning %% per 800: %s; final return %.2f" % (exp, name, seed, cells, final_return(p)))
        continue
    ups = []; spins = []; fin = []
    for name, seed, p in runs(root, exp, lambda d: ["seed_1"]):
        u, s = shares(list(csv.reader(open(p)))[1:][-800:])
        ups.append(u); spins.append(s); fin.append(final_return(p))
    n = len(ups)
    print("%s: %d runs, last 800 transitions: near upright and slow %.1f %% (max %.1f), spinning %.1f %%; final return mean %.2f" % (exp, n, 100*sum(ups)/n, 100*max(ups), 100*sum(spins)/n, sum(fin)/n))
