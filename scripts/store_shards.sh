#!/usr/bin/env bash
# Runs a profile's experiments shard by shard and commits each finished shard's runs to the
# evidence store (data/results/<profile>/…: results.csv, timings.csv and manifest.json per seed;
# no datasets, checkpoints or logs), so that work stopped at any moment loses at most one shard.
#
#   scripts/store_shards.sh PROFILE IDS SHARDS [FIRST]
#     PROFILE  quick | full | paper
#     IDS      experiment ids for --only, comma separated (every run they draw, same_as included)
#     SHARDS   N of --shard I/N; FIRST: the shard to start from (default 1)
#   CMERL=path/to/cmerl (default build/cmerl), JOBS (default nproc), RESULTS (default results),
#   DESCRIBE_CMERL: the cmerl that describes the store (default CMERL)
#
# The store's experiments are described too (experiment.json: runs, labels, lines, the grid-DP
# optimum), so that `cmerl report --results data/results` draws them.
# Each shard: `cmerl reproduce --shard I/N` into RESULTS, then its finished seeds copied into
# the store and committed with `git commit -- data/results` (only the store's paths, whatever
# else is staged). A seed already in the store for the same config is left as it is.
set -euo pipefail
cd "$(dirname "$0")/.."
profile=${1:?profile}; ids=${2:?experiment ids}; shards=${3:?number of shards}; first=${4:-1}
cmerl=${CMERL:-build/cmerl}; describer=${DESCRIBE_CMERL:-$cmerl}; jobs=${JOBS:-$(nproc)}; results=${RESULTS:-results}
store=data/results
. scripts/store_lib.sh
for i in $(seq "$first" "$shards"); do
  "$cmerl" reproduce --profile "$profile" --only "$ids" --jobs "$jobs" --results "$results" \
    --reports out/reports --reuse-store --shard "$i/$shards"
  store_lock
  added=0
  while IFS= read -r manifest; do
    seed_dir=$(dirname "$manifest")
    store_seed "$seed_dir" "${seed_dir#"$results"/}" && added=$((added + 1))
  done < <(find "$results/$profile" -path '*/seed_*/manifest.json' | sort)
  if [ "$added" -gt 0 ]; then
    store_commit "Evidence store: $profile, $ids, shard $i/$shards ($added seed runs)"
    echo "store_shards: committed shard $i/$shards ($added seed runs)"
  fi
  store_unlock
done
