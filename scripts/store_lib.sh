# What scripts/store_shards.sh and scripts/store_runs.sh share (sourced, not run): putting a
# finished seed into the evidence store and committing it with the claims page it changes.
# Expects $profile, $describer and $store to be set.

# store_lock / store_unlock: one store script at a time copies seeds and commits them. Without
# it, a second script's `git add` could take a half-copied seed, or commit a claims page drawn
# before another script's seed landed.
store_lock() { exec 9>"$(git rev-parse --git-dir)/cmerl-store.lock" && flock 9; }
store_unlock() { flock -u 9 && exec 9>&-; }

# seed_identity MANIFEST: its config hash and "parameters" block (every section's parameters,
# defaults filled in), what `cmerl reproduce` identifies a seed by (SeedIdentity).
seed_identity() {
  grep -o '"config_hash": "[0-9a-f]*"' "$1"
  sed -n '/^  "parameters": {/,/^  },*$/p' "$1"
}

# store_seed SEED_DIR REL: copies SEED_DIR's results.csv, timings.csv and manifest.json to
# $store/REL; false (nothing copied) when the store has that seed with the same identity
# already. A stored seed of another identity (a profile's seed copied from another's with other
# iterations, or one run before a default changed) is replaced.
store_seed() {
  local src=$1 dst=$store/$2
  [ -f "$src/manifest.json" ] || return 1
  if [ -f "$dst/manifest.json" ] &&
     [ "$(seed_identity "$src/manifest.json")" = "$(seed_identity "$dst/manifest.json")" ]; then
    return 1
  fi
  mkdir -p "$dst"
  cp "$src/results.csv" "$src/timings.csv" "$dst/"
  cp "$src/manifest.json" "$dst/manifest.json"  # last: it marks the seed complete
}

# store_commit MESSAGE: describes the store's experiments, regenerates docs/claims.md and
# README.md's headline table (a test checks that they follow the store) and commits them alone,
# whatever else is staged. The describe step's stamps (experiment.key, git-ignored) stay, so
# that only a description whose experiment, plan or code changed is written again: each is a
# grid DP of the experiment's MDP, 4 of the 5 s of CPU that describing every experiment took.
store_commit() {
  "$describer" reproduce --profile "$profile" --results "$store" --reports out/reports \
    --describe >/dev/null
  "$describer" claims --results "$store" --format markdown > "docs/claims.md.$$.tmp"
  mv "docs/claims.md.$$.tmp" docs/claims.md
  scripts/readme_headline.sh "$describer" . > "README.md.$$.tmp"
  mv "README.md.$$.tmp" README.md
  # Another git command (a second store script) may hold the index for a moment: wait for it.
  # A second script's commit may also have taken these files with its own: then nothing is left.
  local attempt
  for attempt in 1 2 3 4 5; do
    git add "$store" docs/claims.md README.md &&
      { git diff --cached --quiet -- "$store" docs/claims.md README.md ||
        git commit -q -m "$1" -- "$store" docs/claims.md README.md; } && return
    sleep 5
  done
  return 1
}
