#!/usr/bin/env bash
# Prints README.md with its headline table (between the `headline:begin` and `headline:end`
# markers) replaced by what `cmerl claims --format headline` generates from the evidence store.
#   scripts/readme_headline.sh CMERL SOURCE_DIR > README.md.new
set -euo pipefail
cmerl=$1 source=$2
table=$("$cmerl" claims --results "$source/data/results" \
  --claims "$source/data/reference/claims.yaml" --format headline)
awk -v table="$table" '
  /<!-- headline:begin/ { print; print table; skipping = 1; next }
  /<!-- headline:end/ { skipping = 0 }
  !skipping { print }
' "$source/README.md"
