#!/usr/bin/env bash
# tools/cluster/benchmark.sbatch on a real Slurm: a private single-node cluster (Debian's
# slurm-wlm and munge, no systemd) started here, used, and stopped by its process ids.
#
#   tools/cluster/slurm_test.sh BINARY
#
# Checks, against a single run of the same benchmark:
#   1. the shards and the merge run as jobs and the merged episodes are the single run's;
#   2. a cancelled task ends the merge job (--kill-on-invalid-dep) instead of leaving it
#      pending for ever, and the same command run again finishes the benchmark;
#   3. that command run once more leaves the merge as it is.
# The episodes are compared without the timings: exec_time_s and every column after it.
set -euo pipefail

binary=$(realpath "${1:?usage: $0 BINARY}")
here=$(dirname "$(realpath "$0")")
source_dir=$(realpath "$here/../..")
work=$(mktemp -d /tmp/dbugsim-slurm.XXXXXX)
host=$(hostname -s)
pids=()

stop() {
  local status=$?
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  done
  if ((status != 0)); then
    for log in "$work"/*.log; do echo "== $log" >&2; tail -n 20 "$log" >&2; done
  fi
  rm -rf "$work"
}
trap stop EXIT

fail() {
  echo "slurm test: $*" >&2
  exit 1
}

# --- the cluster -------------------------------------------------------------------------------
mkdir "$work/state" "$work/spool" "$work/jobs"
head -c 1024 /dev/urandom >"$work/munge.key"
chmod 400 "$work/munge.key"
# Ports of its own, so that a Slurm already on the machine is not met.
cat >"$work/slurm.conf" <<EOF
ClusterName=dbugsimci
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=$(id -un)
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge.socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=ci Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$work/slurm.conf

munged -F --force --key-file="$work/munge.key" --socket="$work/munge.socket" \
  --pid-file="$work/munged.pid" --log-file="$work/munged.log" --seed-file="$work/munged.seed" \
  >>"$work/munged.log" 2>&1 &
pids+=($!)
for _ in $(seq 100); do [[ -S $work/munge.socket ]] && break; sleep 0.1; done
[[ -S $work/munge.socket ]] || fail "munged did not start"
slurmctld -D -f "$SLURM_CONF" >>"$work/slurmctld.log" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" >>"$work/slurmd.log" 2>&1 &
pids+=($!)
for _ in $(seq 300); do
  sinfo -h -o %t 2>/dev/null | grep -qx idle && break
  sleep 0.1
done
sinfo -h -o %t | grep -qx idle || fail "the node did not come up: $(sinfo 2>&1)"
echo "slurm test: a one-node cluster of $(sinfo -h -o %c) CPUs is up (Slurm $(sinfo -V))" >&2

# Waits until the cluster has no job left, for at most a few minutes.
drain() {
  for _ in $(seq 1200); do
    [[ -z $(squeue -h -o %i) ]] && return 0
    sleep 0.25
  done
  fail "jobs still queued after 5 minutes: $(squeue)"
}
episodes() { cut -d, -f1-$(($(head -1 "$1" | tr , '\n' | grep -n '^exec_time_s$' | cut -d: -f1) - 1)) "$1"; }

# --- the benchmark -----------------------------------------------------------------------------
suite=$work/jobs/suite.yaml
cat >"$suite" <<EOF
suite: small
scenes:
  - $source_dir/scenarios/paper.yaml
  - generate: circle_crossing
    count: 4
    seed: 3
    parameters: {humans: 3}
EOF
plan=(--planners bug0+,orca --seeds 2)
"$binary" benchmark "$suite" "${plan[@]}" --out "$work/single" >/dev/null 2>&1 ||
  fail "the single run failed"
submit() { DBUGSIM=$binary DBUGSIM_CPUS=1 bash "$here/benchmark.sbatch" 3 "$suite" "$1" "${plan[@]}"; }

# 1. Three shards, then the merge.
submit "$work/jobs/whole" >&2
drain
[[ -f $work/jobs/whole/merged/episodes.csv ]] || fail "no merged episodes: $(cat "$work"/jobs/whole/slurm-*.out)"
cmp <(episodes "$work/single/episodes.csv") <(episodes "$work/jobs/whole/merged/episodes.csv") ||
  fail "the merged episodes differ from the single run's"
echo "slurm test: 3 shards merged to the single run's episodes" >&2

# 2. A task cancelled before it runs: the merge job is ended with it, not left pending.
scontrol update NodeName="$host" State=DRAIN Reason=ci >/dev/null  # hold every job pending
submitted=$(submit "$work/jobs/cancelled")
array=$(sed -E 's/.*shards as job ([0-9]+).*/\1/' <<<"$submitted")
scancel "${array}_2"
scontrol update NodeName="$host" State=RESUME >/dev/null
drain
[[ ! -e $work/jobs/cancelled/merged ]] || fail "the merge ran though a task was cancelled"
[[ ! -e $work/jobs/cancelled/shard-2 ]] || fail "the cancelled task ran"
echo "slurm test: a cancelled task ended the merge job" >&2
# The same command again finishes it: shards 1 and 3 have nothing left to run.
submit "$work/jobs/cancelled" >&2
drain
cmp <(episodes "$work/single/episodes.csv") <(episodes "$work/jobs/cancelled/merged/episodes.csv") ||
  fail "the rerun's merged episodes differ from the single run's"
echo "slurm test: the rerun finished the benchmark" >&2

# 3. Once more: the merge done stays as it is.
cp "$work/jobs/cancelled/merged/episodes.csv" "$work/before.csv"
submit "$work/jobs/cancelled" >&2
drain
grep -q "holds the merged benchmark already" "$work"/jobs/cancelled/slurm-merge-*.out ||
  fail "the second rerun's merge did not find the merge done"
cmp "$work/before.csv" "$work/jobs/cancelled/merged/episodes.csv" ||
  fail "the second rerun changed the merged episodes"
echo "slurm test: passed" >&2
