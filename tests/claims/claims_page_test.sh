#!/usr/bin/env bash
# docs/claims.md and README.md's headline table must be what the claims registry and the
# committed evidence store generate: an edited results.csv row, claim or registry entry fails
# here until `make claims` is rerun.
set -euo pipefail
cmerl=$1 source=$2
page=$(mktemp) csv=$(mktemp)
trap 'rm -f "$page" "$csv"' EXIT
claims=(claims --results "$source/data/results" --claims "$source/data/reference/claims.yaml")
"$cmerl" "${claims[@]}" --format markdown > "$page"
"$cmerl" "${claims[@]}" --format csv > "$csv"
# Each format is the command's whole stdout: the page opens with its title and the CSV with its
# header (the progress line of the plan that prices the undecided claims once led the page).
if [[ $(head -n 1 "$page") != "# "* ]] || [[ $(head -n 1 "$csv") != id,* ]]; then
  echo "cmerl claims: a line precedes the page's title or the CSV's header:" >&2
  head -n 1 "$page" "$csv" >&2
  exit 1
fi
if ! diff -u "$source/docs/claims.md" "$page" > /tmp/cmerl_claims_page.diff; then
  head -n 40 /tmp/cmerl_claims_page.diff
  echo "docs/claims.md is stale: run 'make claims' and commit it" >&2
  exit 1
fi
# And README.md's headline table, between its markers.
if ! "$source/scripts/readme_headline.sh" "$cmerl" "$source" |
    diff -u "$source/README.md" - > /tmp/cmerl_readme_headline.diff; then
  head -n 40 /tmp/cmerl_readme_headline.diff
  echo "README.md's headline table is stale: run 'make claims' and commit it" >&2
  exit 1
fi
