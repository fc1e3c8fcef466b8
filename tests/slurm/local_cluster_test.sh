#!/usr/bin/env bash
# `cmerl reproduce --executor slurm` on a real Slurm: a single-node cluster on
# localhost, started from a generated slurm.conf and munge key in a temporary state directory.
#   1. A small experiment (KS and FLAM-ADMM, 2 seeds each) is submitted with --no-wait; one
#      FLAM-ADMM task is killed (SIGKILL through scancel) once its run has checkpointed.
#   2. The same command again submits only that run, which resumes from its checkpoint, waits,
#      and draws the report.
#   3. The local executor builds the same experiment elsewhere; every results.csv and
#      dataset.csv must be byte-identical between the two, and so must the aggregate CSVs
#      but for their seconds columns.
# The daemons it started are stopped by their process ids on exit.
#
# Usage: tests/slurm/local_cluster_test.sh path/to/cmerl   (KEEP=1 keeps the state directory)
# Needs root (slurmd runs jobs as their users; slurmctld and slurmd run as root here) and the
# Debian packages slurmctld, slurmd, slurm-client and munge; exits 77 (ctest: skipped) without.
set -euo pipefail
CMERL=$(readlink -f "$1")

if [ "$(id -u)" -ne 0 ]; then echo "skipped: needs root to start slurmctld and slurmd"; exit 77; fi
for b in munged slurmctld slurmd sbatch squeue scontrol scancel sinfo; do
  command -v "$b" >/dev/null || { echo "skipped: $b is not installed"; exit 77; }
done

T=$(mktemp -d /tmp/cmerl_slurm.XXXXXX)
chmod 755 "$T"
started=()
cleanup() {
  for pidfile in "${started[@]}"; do
    [ -s "$pidfile" ] && kill "$(cat "$pidfile")" 2>/dev/null || true
  done
  sleep 1
  for pidfile in "${started[@]}"; do
    [ -s "$pidfile" ] && kill -9 "$(cat "$pidfile")" 2>/dev/null || true
  done
  [ -n "${KEEP:-}" ] && echo "kept $T" || rm -rf "$T"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; tail -n 20 "$T"/log/*.log 2>/dev/null || true; exit 1; }
t0=$(date +%s)

# munge: its key, socket and state in $T, the daemon as the munge user.
mkdir -p "$T/munge" "$T/state" "$T/spool" "$T/log"
dd if=/dev/urandom of="$T/munge/munge.key" bs=1024 count=1 status=none
chown -R munge:munge "$T/munge"
chmod 700 "$T/munge" && chmod 400 "$T/munge/munge.key" && chmod 755 "$T/munge"
runuser -u munge -- munged --key-file="$T/munge/munge.key" --socket="$T/munge/socket" \
  --pid-file="$T/munge/munged.pid" --log-file="$T/munge/munged.log" --seed-file="$T/munge/seed"
started+=("$T/munge/munged.pid")

# Slurm: one node with this machine's CPUs, ports unlikely to be taken.
host=$(hostname -s)
port=$((20000 + RANDOM % 20000))
cat >"$T/slurm.conf" <<EOF
ClusterName=cmerltest
SlurmctldHost=$host
SlurmUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$T/munge/socket
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MinJobAge=600
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$T/slurm.conf"
slurmctld
started+=("$T/slurmctld.pid")
slurmd
started+=("$T/slurmd.pid")
for _ in $(seq 60); do
  sinfo -h -o %T 2>/dev/null | grep -q idle && break
  sleep 0.5
done
sinfo -h -o %T | grep -q idle || fail "the node did not come up"
echo "cluster up in $(( $(date +%s) - t0 )) s"

# The experiment. One thread per run everywhere, so the bits agree between the executors.
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
export CMERL_EXPERIMENTS="$T/experiments"
mkdir -p "$CMERL_EXPERIMENTS"
cat >"$CMERL_EXPERIMENTS/slurm_tiny.yaml" <<'EOF'
id: slurm_tiny
title: "Slurm test"
thesis_figure: "0"
caption: "tests/slurm/local_cluster_test.sh"
reference_return: 40
reference_grid_points: 0
base:
  mdp: {name: mountain_car, noise: true, action_repeat: 5}
  kernel: {state_scaling: [1, 100], state_action_scaling: [1, 100, 0.04], state_bandwidth: 0.5}
  loop: {horizon: 50, gamma: 0.99, epsilon: 0.3, eval_episodes: 5}
  planner: {evaluation: direct}
runs:
  - {name: ks, label: "KS", config: {algorithm: ks}}
  - {name: flam_admm, label: "FLAM-ADMM", config: {algorithm: flam_admm, model: {bandwidth: 0.2}}}
profiles:
  quick: {seeds: 2, iterations: 4}
EOF
S="$T/slurm_results"
slurm=("$CMERL" reproduce --results "$S" --reports "$T/slurm_reports" --executor slurm)

# 1. Submit, and kill FLAM-ADMM seed 1's task once it has checkpointed.
"${slurm[@]}" --no-wait | tee "$T/submit1.txt"
grep -q "4 to submit" "$T/submit1.txt" || fail "expected 4 runs submitted"
job=$(sed -n 's/^slurm: job \([0-9]*\),.*/\1/p' "$T/submit1.txt")
task=$(( $(grep -nx "slurm_tiny flam_admm seed 1" "$S/quick/.slurm/array_0.tasks" | cut -d: -f1) - 1 ))
checkpoint="$S/quick/slurm_tiny/flam_admm/seed_1/checkpoint.bin"
for _ in $(seq 600); do [ -e "$checkpoint" ] && break; sleep 0.1; done
[ -e "$checkpoint" ] || fail "task ${job}_$task never checkpointed"
scancel --signal=KILL "${job}_$task"
echo "killed task ${job}_$task (flam_admm seed 1) after its first checkpoint"
while [ -n "$(squeue -h -j "$job" 2>/dev/null)" ]; do sleep 0.5; done
[ -e "$S/quick/slurm_tiny/flam_admm/seed_1/manifest.json" ] &&
  fail "the killed run finished before the kill; make it longer"

# 2. The same command again: only the killed run is submitted, and it resumes.
"${slurm[@]}" | tee "$T/submit2.txt"
grep -q "1 to submit" "$T/submit2.txt" || fail "expected only the killed run resubmitted"
grep -q '"resumed_after_iteration": [1-9]' "$S/quick/slurm_tiny/flam_admm/seed_1/manifest.json" ||
  fail "the resubmitted run did not resume from its checkpoint"
# Its time limit came from the cost model, now fitted on the three finished runs (the first
# submission had no timings, so its tasks kept the partition's default, unlimited here).
job2=$(sed -n 's/^slurm: job \([0-9]*\),.*/\1/p' "$T/submit2.txt")
limit=$(scontrol show job "$job2" | grep -o 'TimeLimit=[^ ]*')
echo "resubmitted task: $limit"
case "$limit" in TimeLimit=00:[0-9][0-9]:00) ;; *) fail "no time limit from the cost model: $limit" ;; esac
[ -e "$T/slurm_reports/index.html" ] || fail "no report drawn after the array"

# 3. The local executor, and every deterministic file compared byte for byte.
"$CMERL" reproduce --results "$T/local_results" --reports "$T/local_reports" --jobs 1 >/dev/null
compared=0
while IFS= read -r f; do
  cmp -s "$T/local_results/$f" "$S/$f" || fail "$f differs between the local and Slurm executors"
  compared=$((compared + 1))
done < <(cd "$T/local_results" && find . -name results.csv -o -name dataset.csv | sort)
# The aggregates and all_runs.csv without their seconds columns (measured, so machine- and
# moment-dependent).
deterministic() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) keep[i] = $i !~ /seconds/ }
           { out = ""; for (i = 1; i <= NF; ++i) if (keep[i]) out = out $i ","; print out }' "$1"
}
while IFS= read -r f; do
  cmp -s <(deterministic "$T/local_reports/$f") <(deterministic "$T/slurm_reports/$f") ||
    fail "$f differs between the executors"
  compared=$((compared + 1))
done < <(cd "$T/local_reports" && { find data -name '*.csv' | sort; echo all_runs.csv; })
[ "$compared" -ge 8 ] || fail "only $compared files compared"
echo "PASS: $compared files byte-identical between the local and Slurm executors; $(( $(date +%s) - t0 )) s"
