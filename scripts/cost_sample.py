#!/usr/bin/env python3
"""Writes a cheap timing sample so `cmerl reproduce --plan` can price a whole profile.

The plan's cost model (pipelines/reproduce/cost_model.h) fits each (algorithm, MDP)'s stages as power laws
in n from finished runs; a pair that never ran is left out of the estimate. This script picks,
for every pair in the profile, the run that carries most of its core-hours (the experiment with
the most seeds x iterations of it; runs that start from fixed data are skipped when another
run of the pair learns from scratch) and writes, under OUT, a copy of that experiment holding
only the chosen runs, at one seed and at most --iterations iterations. Then:

  python3 scripts/cost_sample.py --out /tmp/sample --iterations 10
  CMERL_EXPERIMENTS=/tmp/sample/experiments build/cmerl reproduce --profile quick \\
      --jobs 2 --results /tmp/sample/results --reports /tmp/sample/reports
  build/cmerl reproduce --profile full --plan --results /tmp/sample/results

The sample's runs keep their experiment's id and configuration, so their timings are those of
the profile's own runs up to n = 200 x iterations; the plan extrapolates from there.
"""
import argparse
import os

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
EXPERIMENTS = os.path.join(HERE, "..", "pipelines", "experiments")


def profile_of(experiment, run, name):
    p = dict(experiment.get("profiles", {}).get(name, {}))
    p.update(run.get("profiles", {}).get(name, {}))
    return p


def merged(base, config):
    out = dict(base)
    for k, v in config.items():
        out[k] = merged(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", required=True)
    parser.add_argument("--profile", default="full")
    parser.add_argument("--iterations", type=int, default=12)
    parser.add_argument("--mdp", default="", help="only MDPs whose name starts so, e.g. quad_")
    args = parser.parse_args()

    best = {}  # (algorithm, mdp) -> (from scratch, weight, file, run name)
    documents = {}
    files = {}  # file name -> path: thesis/ and studies/ (examples/ holds run configs)
    for folder in ("thesis", "studies"):
        for f in os.listdir(os.path.join(EXPERIMENTS, folder)):
            if f.endswith(".yaml"):
                files[f] = os.path.join(EXPERIMENTS, folder, f)
    for f in sorted(files):
        with open(files[f]) as stream:
            e = yaml.safe_load(stream)
        documents[f] = e
        for run in e.get("runs", []):
            if "same_as" in run:  # priced through the run it repeats
                continue
            config = merged(e.get("base", {}), run.get("config", {}))
            p = profile_of(e, run, args.profile)
            key = (config["algorithm"], config["mdp"]["name"])
            if not key[1].startswith(args.mdp):
                continue
            rank = ("initial" not in config.get("data", {}), p["seeds"] * p["iterations"])
            if key not in best or rank > best[key][:2]:
                best[key] = rank + (f, run["name"])

    chosen = {}
    for (algorithm, mdp), (_, _, f, name) in sorted(best.items()):
        chosen.setdefault(f, []).append(name)
    os.makedirs(os.path.join(args.out, "experiments"), exist_ok=True)
    for f, names in chosen.items():
        e = documents[f]
        runs = []
        for run in e["runs"]:
            if run["name"] in names:
                full = profile_of(e, run, args.profile)["iterations"]
                run = {k: v for k, v in run.items() if k != "profiles"}
                run["profiles"] = {"quick": {"seeds": 1, "iterations": min(args.iterations, full)}}
                runs.append(run)
        e = dict(e, runs=runs)
        with open(os.path.join(args.out, "experiments", f), "w") as stream:
            yaml.safe_dump(e, stream, allow_unicode=True, sort_keys=False)
    for (algorithm, mdp), (_, _, f, name) in sorted(best.items()):
        print(f"{algorithm:18s} {mdp:16s} {f[:-5]}/{name}")


if __name__ == "__main__":
    main()
