#!/usr/bin/env bash
# A dbugsim benchmark on a Slurm cluster: a job array with one shard per task, then a merge job
# that starts once every task has ended well (afterok).
#
#   tools/cluster/benchmark.sbatch SHARDS SUITE OUT [benchmark options: --planners, --seeds, --set]
#
# Run it with bash on a login node: it submits itself. Task K runs
#   dbugsim benchmark SUITE --shard K/SHARDS --resume --out OUT/shard-K ...
# (--resume: a task that is requeued or run again continues where it stopped), and the merge job
#   dbugsim merge OUT/shard-* --out OUT/merged
# DBUGSIM names the binary (default: build/dbugsim of this checkout), DBUGSIM_CPUS the cores of
# each task (default 2); OUT, SUITE and the binary must be on a filesystem every node sees.
# Slurm's own options (partition, account, time) go in SBATCH_* variables or the #SBATCH lines
# below.
#
# A task that is cancelled or fails ends the merge job too (--kill-on-invalid-dep), and a task
# that reaches its time limit is not requeued by Slurm: run the same command again. Every shard
# resumes where it stopped (a finished one has nothing left to run), the merge follows, and a
# merge already done is left as it is. A requeued task appends to its log.
#SBATCH --job-name=dbugsim-benchmark
#SBATCH --time=04:00:00
#SBATCH --requeue
set -euo pipefail

if (($# < 3)); then
  echo "usage: $0 SHARDS SUITE OUT [dbugsim benchmark options]" >&2
  exit 2
fi
shards=$1 suite=$2 out=$3
shift 3

case "${DBUGSIM_STAGE:-submit}" in
  submit)
    if ! [[ $shards =~ ^[1-9][0-9]*$ ]]; then
      echo "$0: SHARDS must be a whole number of at least 1, got '$shards'" >&2
      exit 2
    fi
    binary=$(realpath "${DBUGSIM:-$(dirname "$(realpath "$0")")/../../build/dbugsim}")
    cpus=${DBUGSIM_CPUS:-2}
    if ! [[ $cpus =~ ^[1-9][0-9]*$ ]]; then
      echo "$0: DBUGSIM_CPUS must be a whole number of at least 1, got '$cpus'" >&2
      exit 2
    fi
    suite=$(realpath "$suite")
    mkdir -p "$out"
    out=$(realpath "$out")
    # The binary goes in the environment, which --export=ALL passes on: in --export itself a
    # comma in its path would split it.
    export DBUGSIM=$binary
    array=$(DBUGSIM_STAGE=shard sbatch --parsable --array=1-"$shards" --cpus-per-task="$cpus" \
      --open-mode=append --output="$out/slurm-%A_%a.out" --export=ALL \
      "$0" "$shards" "$suite" "$out" "$@")
    merge=$(DBUGSIM_STAGE=merge sbatch --parsable --dependency=afterok:"${array%%;*}" \
      --kill-on-invalid-dep=yes --cpus-per-task="$cpus" --open-mode=append \
      --output="$out/slurm-merge-%j.out" --export=ALL "$0" "$shards" "$suite" "$out")
    echo "submitted shards as job ${array%%;*} and the merge as job ${merge%%;*}; results in $out/merged"
    ;;
  shard)
    k=${SLURM_ARRAY_TASK_ID:?not run as a task of a job array}
    exec "$DBUGSIM" benchmark "$suite" "$@" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
      --shard "$k/$shards" --resume --out "$out/shard-$k"
    ;;
  merge)
    # Run again after a merge (a rerun of the same benchmark): what it merged stays.
    if [[ -f $out/merged/summary.json ]] && grep -q '"complete": true' "$out/merged/summary.json"; then
      echo "$out/merged holds the merged benchmark already"
      exit 0
    fi
    exec "$DBUGSIM" merge "$out"/shard-* --jobs "${SLURM_CPUS_PER_TASK:-1}" --out "$out/merged"
    ;;
  *)
    echo "$0: unknown DBUGSIM_STAGE '$DBUGSIM_STAGE'" >&2
    exit 2
    ;;
esac
