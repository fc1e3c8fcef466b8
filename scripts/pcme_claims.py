#!/usr/bin/env python3
"""The thesis's §4.4 claims, checked on PCME's grid results (fig4_3 ... fig4_7).

usage: python3 scripts/pcme_claims.py [RESULTS_DIR=results/quick] [EXPERIMENT ...]

Per experiment it compares matched pairs of runs (same other settings) by their seed-mean
return averaged over iterations (the area under the curve, which counts speed and stability)
and prints how many pairs favour each side, the best setting's return at the sample count the
thesis names, and each gamma_fit row's mean.
"""
import csv
import os
import sys
from collections import defaultdict

results = sys.argv[1] if len(sys.argv) > 1 else "results/quick"
experiments = sys.argv[2:] or ["fig4_3", "fig4_4", "fig4_5", "fig4_6", "fig4_7"]
LINES = {"fig4_3": 40, "fig4_4": 50, "fig4_5": 40, "fig4_6": 50, "fig4_7": 45}
LINE_SAMPLES = {"fig4_3": 1000, "fig4_4": 2000, "fig4_5": 1000, "fig4_6": 2000, "fig4_7": 1600}


def runs_of(exp_dir):
    out = {}
    for name in sorted(os.listdir(exp_dir)):
        seeds = [os.path.join(exp_dir, name, s) for s in sorted(os.listdir(os.path.join(exp_dir, name)))
                 if s.startswith("seed_")] if os.path.isdir(os.path.join(exp_dir, name)) else []
        curves = []
        for s in seeds:
            path = os.path.join(s, "results.csv")
            if os.path.exists(os.path.join(s, "manifest.json")):
                with open(path) as f:
                    curves.append([(int(r["samples"]), float(r["return"])) for r in csv.DictReader(f)])
        if curves:
            n = min(len(c) for c in curves)
            out[name] = [(curves[0][i][0], sum(c[i][1] for c in curves) / len(curves)) for i in range(n)]
    return out


def seed_rows(exp_dir):
    """{run name: {seed directory: results.csv rows}} for the finished seeds."""
    out = defaultdict(dict)
    for name in sorted(os.listdir(exp_dir)):
        run = os.path.join(exp_dir, name)
        if not os.path.isdir(run):
            continue
        for s in sorted(os.listdir(run)):
            if s.startswith("seed_") and os.path.exists(os.path.join(run, s, "manifest.json")):
                with open(os.path.join(run, s, "results.csv")) as f:
                    out[name][s] = list(csv.DictReader(f))
    return out


def delta_by_seed(exp_dir):
    """Delta against vanilla seed by seed, and their models' held-out error at the first fit.

    At iteration 1 a pair's two runs fit the same data (π₀'s) with the same ψ and folds, and the
    delta model's error of φ(s') − φ(s) is its error of φ(s'): so the CV losses compare the two
    models on equal terms, which later iterations (on each policy's own data) do not."""
    rows = seed_rows(exp_dir)
    wins, lower, ratios = defaultdict(lambda: [0, 0]), 0, []
    for n, seeds in rows.items():
        if not n.endswith("_delta") or n[:-6] + "_vanilla" not in rows:
            continue
        other = rows[n[:-6] + "_vanilla"]
        for s, r in seeds.items():
            if s not in other:
                continue
            mean = lambda rs: sum(float(x["return"]) for x in rs) / len(rs)
            wins[s][0] += mean(r) > mean(other[s])
            wins[s][1] += 1
            d, v = float(r[0]["cv_loss"]), float(other[s][0]["cv_loss"])
            lower += d < v
            ratios.append(d / v)
    if not ratios:
        return
    print("  delta > vanilla by seed: " + ", ".join(
        "%s %d of %d" % (s, w, t) for s, (w, t) in sorted(wins.items())))
    ratios.sort()
    print("  the model's held-out error at the first fit (same data): delta lower in %d of %d "
          "(pair, seed), median ratio delta/vanilla %.3f" % (lower, len(ratios), ratios[len(ratios) // 2]))


def paired_interval(exp_dir, field, a, b):
    """The mean of (a − b) over every (pair, seed), each a return averaged over the iterations,
    with a 95 % t-interval: whether a grid resolves the claim at its seeds. The pairs share their
    seed's first data (π₀'s), so the interval is a guide, not an exact test."""
    rows = seed_rows(exp_dir)
    mean = lambda rs: sum(float(x["return"]) for x in rs) / len(rs)
    diffs = []
    for n, seeds in rows.items():
        k = key(n)
        if k[field] != a:
            continue
        other = "_".join(b if f == field else k[f] for f in ("fit", "gamma", "omega", "model"))
        for s, r in seeds.items():
            if s in rows.get(other, {}):
                diffs.append(mean(r) - mean(rows[other][s]))
    if len(diffs) < 2:
        return ""
    m = sum(diffs) / len(diffs)
    sd = (sum((x - m) ** 2 for x in diffs) / (len(diffs) - 1)) ** 0.5
    half = T95.get(len(diffs) - 1, 1.96) * sd / len(diffs) ** 0.5
    return "; over %d (pair, seed): %+.2f, 95%% interval [%+.2f, %+.2f]" % (
        len(diffs), m, m - half, m + half)


# Two-sided 95 % Student-t quantiles by degrees of freedom (the grids' 11, 17, 35 and 53).
T95 = {11: 2.201, 17: 2.110, 35: 2.030, 53: 2.006}


def key(name):  # brm_g96_w01_delta -> dict
    fit, g, w, model = name.split("_")
    return {"fit": fit, "gamma": g, "omega": w, "model": model}


for exp in experiments:
    d = os.path.join(results, exp)
    if not os.path.isdir(d):
        continue
    runs = runs_of(d)
    if not runs:
        continue
    auc = {n: sum(r for _, r in c) / len(c) for n, c in runs.items()}
    print("%s: %d runs, %d iterations" % (exp, len(runs), min(len(c) for c in runs.values())))

    def pairs(field, a, b):
        wins = ties = total = 0
        diff = 0.0
        for n in runs:
            k = key(n)
            if k[field] != a:
                continue
            other = "_".join(b if k[f] == a and f == field else k[f] for f in ("fit", "gamma", "omega", "model"))
            if other in auc:
                total += 1
                wins += auc[n] > auc[other]
                ties += auc[n] == auc[other]
                diff += auc[n] - auc[other]
        return "%s > %s in %d of %d pairs (%d ties), mean difference %+.2f" % (a, b, wins, total, ties, diff / max(total, 1))

    print("  " + pairs("fit", "lstd", "brm") + paired_interval(d, "fit", "lstd", "brm"))
    print("  " + pairs("model", "delta", "vanilla") +
          paired_interval(d, "model", "delta", "vanilla"))
    delta_by_seed(d)
    print("  " + pairs("omega", "w01", "w10") + paired_interval(d, "omega", "w01", "w10"))
    rows = defaultdict(list)
    for n, v in auc.items():
        rows[key(n)["gamma"]].append(v)
    print("  gamma_fit rows (mean over iterations, averaged over the row's 12 runs): " +
          ", ".join("0.%s: %.2f" % (g[1:], sum(v) / len(v)) for g, v in sorted(rows.items())))
    target = LINE_SAMPLES.get(exp, 0)
    # The return of the last iteration within `target` samples: the quadrocopter's crashes end
    # episodes early, so its sample counts are not multiples of 200.
    at = {n: max(((s, r) for s, r in c if s <= target), default=(0, float("-inf")))[1]
          for n, c in runs.items()}
    best = max(at, key=at.get)
    line = float(LINES.get(exp, "nan"))
    print("  by %d samples: best run %s %.2f; the thesis's best setting lstd_g96_w01_delta %.2f; "
          "%d of %d runs at or above the line of %g" % (
              target, best, at[best], at.get("lstd_g96_w01_delta", float("nan")),
              sum(v >= line for v in at.values()), len(at), line))
    final = {n: c[-1][1] for n, c in runs.items()}
    print("  final: best %s %.2f, median %.2f" % (max(final, key=final.get), max(final.values()),
                                                 sorted(final.values())[len(final) // 2]))

# Learnt φ against fixed φ, cell by cell (§4.4: "learnt φ degrades considerably").
for learnt, fixed in (("fig4_5", "fig4_3"), ("fig4_6", "fig4_4")):
    dl, df = os.path.join(results, learnt), os.path.join(results, fixed)
    if not (os.path.isdir(dl) and os.path.isdir(df)):
        continue
    rl, rf = runs_of(dl), runs_of(df)
    common = sorted(set(rl) & set(rf))
    if not common:
        continue
    mean = lambda c: sum(r for _, r in c) / len(c)
    worse = sum(mean(rl[n]) < mean(rf[n]) for n in common)
    diff = sum(mean(rl[n]) - mean(rf[n]) for n in common) / len(common)
    final = sum(rl[n][-1][1] - rf[n][-1][1] for n in common) / len(common)
    print("%s (learnt phi) against %s (fixed phi): learnt below fixed in %d of %d cells, mean over "
          "iterations %+.2f, final return %+.2f" % (learnt, fixed, worse, len(common), diff, final))
