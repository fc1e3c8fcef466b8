#!/usr/bin/env python3
"""Cart-pole data coverage per run: the share of the last 800 transitions near upright and slow
(|theta| < 0.5, |theta_dot| < 2) and spinning (|theta_dot| > 6), from each run's dataset.csv.

usage: python3 scripts/cart_pole_coverage.py EXPERIMENT ...   (reads results/quick/EXPERIMENT)
"""
import csv, os, sys, math
def frac(path):
    rows = list(csv.reader(open(path)))[1:]
    last = rows[-800:]
    up = sum(1 for r in last if abs(math.remainder(float(r[0]), 2*math.pi)) < 0.5 and abs(float(r[1])) < 2) / len(last)
    spin = sum(1 for r in last if abs(float(r[1])) > 6) / len(last)
    return up, spin
for exp in sys.argv[1:]:
    ups=[]; spins=[]; fin=[]
    for name in sorted(os.listdir("results/quick/"+exp)):
        p = "results/quick/%s/%s/seed_1/dataset.csv" % (exp, name)
        if not os.path.exists(p) or not os.path.exists(p.replace("dataset.csv","manifest.json")): continue
        u, s = frac(p)
        res = list(csv.DictReader(open(p.replace("dataset.csv","results.csv"))))
        ups.append(u); spins.append(s); fin.append(float(res[-1]["return"]))
    n=len(ups)
    print("%s: %d runs, last 800 transitions: near upright and slow %.1f %% (max %.1f), spinning %.1f %%; final return mean %.2f" % (exp, n, 100*sum(ups)/n, 100*max(ups), 100*sum(spins)/n, sum(fin)/n))
