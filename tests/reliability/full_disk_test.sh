#!/usr/bin/env bash
# A results folder on a full disk: a tmpfs of 96 KiB fills during a short KS run. The run must
# fail with one line and exit non-zero, leave no results.csv or manifest.json (only complete
# files, written atomically), and, once the space is freed (the tmpfs grown), the same command
# must resume from the last checkpoint that fitted and finish with the bytes of a run on a
# roomy disk. Needs root to mount; elsewhere it exits 77 (ctest: skipped) and says why.
set -uo pipefail
cmerl=${1:?cmerl binary}; source_dir=${2:?source folder}
if [ "$(id -u)" -ne 0 ]; then echo "skipped: mounting a tmpfs needs root"; exit 77; fi
work=$(mktemp -d); disk=$work/disk
cleanup() { umount "$disk" 2>/dev/null; rm -rf "$work"; }
trap cleanup EXIT
mkdir -p "$disk"
if ! mount -t tmpfs -o size=96k tmpfs "$disk" 2>"$work/mount.err"; then
  echo "skipped: cannot mount a tmpfs here ($(cat "$work/mount.err"))"; exit 77
fi
config=$source_dir/pipelines/experiments/examples/ks_mountain_car.yaml
run() { OMP_NUM_THREADS=1 "$cmerl" run --config "$config" --set iterations=6 --set seed=4 \
          --set loop.eval_episodes=2 --out "$1" 2>"$work/err"; }
fail() { echo "FAIL: $*"; exit 1; }

run "$disk/run"; status=$?
[ $status -ne 0 ] || fail "the run on a full disk succeeded"
# stderr holds the progress lines, then the error: one line, the last, naming the cause.
errors=$(grep -c '^cmerl: error: ' "$work/err")
[ "$errors" -eq 1 ] || { cat "$work/err"; fail "$errors error lines, not one"; }
tail -n 1 "$work/err" | grep -q '^cmerl: error: .*No space left on device' ||
  fail "the last line is not the error with its cause: $(tail -n 1 "$work/err")"
echo "on the full disk: exit $status, $(tail -n 1 "$work/err")"
[ ! -e "$disk/run/results.csv" ] || fail "a results.csv was left"
[ ! -e "$disk/run/manifest.json" ] || fail "a manifest.json was left"
ls -A "$disk/run" | grep -q '\.tmp' && fail "a temporary file was left: $(ls -A "$disk/run")"

mount -o remount,size=16m "$disk" || fail "cannot grow the tmpfs"
run "$disk/run" || fail "the rerun after freeing space failed: $(cat "$work/err")"
grep -q . "$disk/run/results.csv" || fail "no results.csv after the rerun"
run "$work/roomy" || fail "the run on a roomy disk failed: $(cat "$work/err")"
cmp "$disk/run/results.csv" "$work/roomy/results.csv" || fail "the resumed run's results differ"
echo "resumed once space was freed, with the bytes of an uninterrupted run"
