#!/usr/bin/env bash
# What a change that should alter no result is compared by: run it with the build before and
# after the change, then `diff -r BEFORE AFTER`. Writes into OUT (which must not exist):
#   paper_runs.csv           the paper experiment's runs.csv without exec_time_s
#   runs/SCENE.PLANNER.csv   every shipped scenario x every planner, recorded and exported by
#                            `replay --csv` (every state, contact and planner value), and the
#                            run's JSON summary without exec_time_s
#   suite_episodes.csv       one shard of the standard suite (every planner, seed 1) with the
#                            timing columns removed
# Usage: tools/snapshot.sh BINARY OUT [SHARD]   (SHARD defaults to 3/7, 184 episodes)
set -euo pipefail
binary=$(realpath "$1")
out=$2
shard=${3:-3/7}
cd "$(dirname "$0")/.."
if [[ -e $out ]]; then
  echo "snapshot: $out exists; give a new folder" >&2
  exit 2
fi
mkdir -p "$out/runs"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

# Columns whose values are wall-clock or CPU times, exec_time_s and all after it (runs.csv and
# episodes.csv put them last), dropped before comparing.
drop_timing() {
  python3 -c '
import csv, sys
rows = list(csv.reader(sys.stdin))
end = rows[0].index("exec_time_s")
w = csv.writer(sys.stdout, lineterminator="\n")
for row in rows:
    w.writerow(row[:end])
'
}

"$binary" experiment scenarios/paper.yaml --runs 30 --out "$scratch/paper" >/dev/null
drop_timing <"$scratch/paper/runs.csv" >"$out/paper_runs.csv"

planners=$("$binary" run --help | sed -n 's/.*--planner TEXT:{\([^}]*\)}.*/\1/p')
for scene in scenarios/*.yaml; do
  name=$(basename "$scene" .yaml)
  for planner in ${planners//,/ }; do
    rec="$scratch/$name.$planner.rec"
    "$binary" run "$scene" --planner "$planner" --json --record "$rec" 2>/dev/null |
      python3 -c '
import json, sys
for line in sys.stdin:
    d = json.loads(line)
    d.pop("exec_time_s", None)
    print(json.dumps(d, sort_keys=True))
' \
        >"$out/runs/$name.$planner.json" || echo "refused" >"$out/runs/$name.$planner.json"
    if [[ -f $rec ]]; then
      "$binary" replay "$rec" --csv "$out/runs/$name.$planner.csv" >/dev/null
    fi
  done
done

"$binary" benchmark scenarios/suites/standard.yaml --shard "$shard" --out "$scratch/suite" \
  >/dev/null 2>&1
drop_timing <"$scratch/suite/episodes.csv" >"$out/suite_episodes.csv"
echo "snapshot: $(find "$out" -type f | wc -l) files in $out"
