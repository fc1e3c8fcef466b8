#!/usr/bin/env bash
# The unit and conformance tests, and the fuzz corpus replays, under AddressSanitizer and
# UndefinedBehaviorSanitizer (`make check-sanitize` builds BUILD with CMERL_SANITIZE=ON first).
# The GoogleTest binary runs as JOBS shards of one process each rather than one process per
# test: a process that makes a network loads libtorch (its module, at the first network), which
# under ASan takes about 1.2 s of CPU (dlopen of the sanitized module, timed alone).
#
#   scripts/check_sanitize.sh BUILD [JOBS]
# Out: the bit-exact regression groups (their goldens are the Release build's bits) and the
# tests that drive other programs (Slurm, chromium, the CMake package, Python), all in ctest.
set -euo pipefail
build=${1:?build folder}; jobs=${2:-$(nproc)}
cd "$(dirname "$0")/.."
root=$PWD
export OMP_NUM_THREADS=1
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1
export LSAN_OPTIONS=suppressions=$root/tests/fuzz/lsan.supp
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Also out: the two tests that kernel smoothing's fused all-actions path gives the per-action
# path's bits. Under clang they differ in the last bit (its vectoriser orders the fused sums
# otherwise, -ffp-contract=fast notwithstanding); the identity is the GCC build's, which
# `make test` checks.
filter='-GoldenRegression*:*/GoldenRegression*:RegressionDemo*:KernelSmoothing*.AllActionsAtOnceGiveTheSameBitsAsEachAction'
logs=$build/sanitize
rm -rf "$logs" && mkdir -p "$logs"
start=$(date +%s)
pids=()
for ((i = 0; i < jobs; i++)); do
  GTEST_TOTAL_SHARDS=$jobs GTEST_SHARD_INDEX=$i "$build/cmerl_tests" --gtest_filter="$filter" \
    --gtest_brief=1 > "$logs/shard_$i.log" 2>&1 &
  pids+=($!)
done
failed=0
for ((i = 0; i < jobs; i++)); do
  if ! wait "${pids[$i]}"; then
    failed=1
    echo "check-sanitize: shard $i failed; its log ($logs/shard_$i.log) ends:"
    tail -n 40 "$logs/shard_$i.log"
  fi
done
for replay in "$build"/cmerl_*_fuzz_replay; do
  target=$(basename "$replay"); target=${target#cmerl_}; target=${target%_replay}
  if ! "$replay" "tests/fuzz/corpus/$target" > "$logs/$target.log" 2>&1; then
    failed=1
    echo "check-sanitize: the $target corpus crashed:"; tail -n 30 "$logs/$target.log"
  fi
done
tests=$(grep -ho '\[  PASSED  \] [0-9]* test' "$logs"/shard_*.log | awk '{s += $4} END {print s + 0}')
echo "check-sanitize: $tests tests in $jobs shards and $(ls "$build"/cmerl_*_fuzz_replay | wc -l) corpus replays, $(( $(date +%s) - start )) s, $([ $failed = 0 ] && echo clean || echo FAILED)"
exit $failed
