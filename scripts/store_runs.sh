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
set -euo pipefail
cd "$(dirname "$0")/.."
profile=${1:?profile}; ids=${2:?experiment ids}; pattern=${3:-.}; exclude=${4:-}
cmerl=${CMERL:-build/cmerl}; describer=${DESCRIBE_CMERL:-$cmerl}; results=${RESULTS:-results}
store=data/results
. scripts/store_lib.sh
# --reuse-store: a seed the store has (same config and seed) is taken from it, not run again.
common=(--profile "$profile" --only "$ids" --results "$results" --reports out/reports --reuse-store)
# --list-runs: "cached|pending <experiment> <run> seed <s>  <directory>", one line per run node,
# in the order --run-ordinal counts.
mapfile -t nodes < <("$cmerl" reproduce "${common[@]}" --list-runs)
for ordinal in "${!nodes[@]}"; do
  line=${nodes[$ordinal]}
  name=$(echo "$line" | awk '{print $2, $3, $4, $5}')
  dir=$(echo "$line" | awk '{print $NF}')
  [[ $line == pending* ]] || continue
  [[ $name =~ $pattern ]] || continue
  [ -n "$exclude" ] && [[ $name =~ $exclude ]] && continue
  "$cmerl" reproduce "${common[@]}" --jobs 1 --run-ordinal "$ordinal"
  store_seed "$dir" "${dir#"$results"/}" || continue
  store_commit "Evidence store: $profile, $name"
  echo "store_runs: committed $name"
done

