#!/usr/bin/env bash
# Runs a profile's pending runs one at a time, in the DAG's order, and commits each finished
# seed to the evidence store (as scripts/store_shards.sh does for a shard), so that work stopped
# at any moment loses at most one run. Two of these on disjoint selections use two cores.
#
#   scripts/store_runs.sh PROFILE IDS [PATTERN [EXCLUDE]]
#     IDS      experiment ids for --only, comma separated
#     PATTERN  an extended regex the run's name ("fig3_2 ks seed 3") must match (default: all)
#     EXCLUDE  an extended regex it must not match (default: none)
#   CMERL, DESCRIBE_CMERL and RESULTS as for store_shards.sh
#   OMP_NUM_THREADS: 1 unless set. A run of `reproduce --jobs 1` otherwise takes a thread per
#   core, and two of these scripts' teams on two cores wait on each other's joins.
set -euo pipefail
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
cd "$(dirname "$0")/.."
profile=${1:?profile}; ids=${2:?experiment ids}; pattern=${3:-.}; exclude=${4:-}
cmerl=${CMERL:-build/cmerl}; describer=${DESCRIBE_CMERL:-$cmerl}; results=${RESULTS:-results}
store=data/results
. scripts/store_lib.sh
# --reuse-store: a seed the store has (same config and seed) is taken from it, not run again.
common=(--profile "$profile" --only "$ids" --results "$results" --reports out/reports --reuse-store)
# --list-runs: "cached|pending <experiment> <run> seed <s>  <directory>", one line per run node
# (the plan's own lines, on stdout too, are left out). The list is read again before each run:
# a finished seed can complete a look and grow the paper profile's plan (the next batch of an
# undecided claim), which adds run nodes and moves the later ones.
list_runs() { "$cmerl" reproduce "${common[@]}" --list-runs | grep -E '^(cached|pending) '; }
declare -A tried
# One pass over the list runs every node not yet tried; the list is read again only after a
# run or a commit (a cached seed that is in the store already costs no new listing).
while :; do
  mapfile -t nodes < <(list_runs)
  progressed=""
  for line in "${nodes[@]}"; do
    name=$(echo "$line" | awk '{print $2, $3, $4, $5}')
    [[ $name =~ $pattern ]] || continue
    [ -n "$exclude" ] && [[ $name =~ $exclude ]] && continue
    [ -n "${tried[$name]:-}" ] && continue
    tried[$name]=1
    dir=$(echo "$line" | awk '{print $NF}')
    # A cached run may have finished here without reaching the store (stopped before its commit).
    if [[ $line == pending* ]]; then
      "$cmerl" reproduce "${common[@]}" --jobs 1 --run "$name"
      progressed=1
    fi
    store_lock
    if store_seed "$dir" "${dir#"$results"/}"; then
      store_commit "Evidence store: $profile, $name"
      echo "store_runs: committed $name"
      progressed=1
    fi
    store_unlock
    [ -n "$progressed" ] && break
  done
  [ -n "$progressed" ] || break
done
