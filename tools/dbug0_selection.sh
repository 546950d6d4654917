#!/usr/bin/env bash
# The measurements that chose dbug0-safe's extensions (docs/method.md, Extensions): D-Bug0 with
# each extension and their combinations over scenarios/suites/selection.yaml (the families drawn
# with seed 2 and CrowdNav's validation cases, none of them a scene it is reported on), each
# against the paper's D-Bug0 on the same scenes, and on the paper's scene, where its claims must
# still hold (30 runs). About 12 minutes on 2 cores.
#   bash tools/dbug0_selection.sh [OUT]   (default out/dbug0_selection)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/dbug0_selection}
bash tools/build.sh >&2
p=planner.dbug0
# name and its --set arguments; the first is the paper's D-Bug0, the reference.
configs=(
  "paper|"
  "swept|--set $p.constraint=swept"
  "margin 0.02|--set $p.safety_margin=0.02"
  "margin 0.05|--set $p.safety_margin=0.05"
  "trigger|--set $p.trigger=predicted_contact"
  "trigger+capped|--set $p.trigger=predicted_contact --set $p.goal_gain=capped"
  "swept+margin 0.02|--set $p.constraint=swept --set $p.safety_margin=0.02"
  "swept+trigger+capped|--set $p.constraint=swept --set $p.trigger=predicted_contact --set $p.goal_gain=capped"
  "all, margin 0.02|--set $p.constraint=swept --set $p.safety_margin=0.02 --set $p.trigger=predicted_contact --set $p.goal_gain=capped"
  "all, margin 0.05|--set $p.constraint=swept --set $p.safety_margin=0.05 --set $p.trigger=predicted_contact --set $p.goal_gain=capped"
)
names=()
for config in "${configs[@]}"; do
  name=${config%%|*}
  read -r -a sets <<<"${config#*|}"
  dir="$out/${name//[ ,+.]/_}"
  rm -rf "$dir"
  echo "selection: $name" >&2
  build/dbugsim benchmark scenarios/suites/selection.yaml --planners dbug0 "${sets[@]}" \
    --out "$dir" >/dev/null
  # The paper's claims on its scene must still hold (method §6): its 30 runs too.
  build/dbugsim experiment scenarios/paper.yaml --planners dbug0 "${sets[@]}" --runs 30 \
    --out "$dir/paper" >/dev/null
  names+=("$name=$dir")
done
/usr/bin/python3 - "${names[@]}" <<'PY'
import csv, json, sys

sys.path.insert(0, "tools")
from pairing import better, sign_test


def rows(folder):
    with open(folder + "/episodes.csv") as f:
        return {(r["scene"], r["seed"]): r for r in csv.DictReader(f)}


configs = [arg.split("=", 1) for arg in sys.argv[1:]]
reference = rows(configs[0][1])
print("| D-Bug0 with | Success (%) | Collision (%) | Timeout (%) | Success, crowdnav val (%) "
      "| Success, families (%) | Wins / losses vs paper | Sign test p | CPU/tick (µs) "
      "| Paper's scene: no contact at ticks / none at all (of 30) |")
print("|---|---|---|---|---|---|---|---|---|---|")
for name, folder in configs:
    result = json.load(open(folder + "/summary.json"))["results"]["dbug0"]
    mine = rows(folder)
    cells = []
    for outcome in ("success", "collision", "timeout"):
        o = result[outcome]
        lo, hi = o["wilson95"]
        cells.append(f"{100 * o['rate']:.1f} [{100 * lo:.1f}, {100 * hi:.1f}]")
    for crowdnav in (True, False):
        part = [r for k, r in mine.items() if k[0].startswith("crowdnav") == crowdnav]
        cells.append(f"{100 * sum(r['outcome'] == 'success' for r in part) / len(part):.1f}")
    duel = [better(mine[k], reference[k]) for k in reference]
    wins, losses = duel.count(1), duel.count(-1)
    cells.append(f"{wins} / {losses}")
    cells.append(f"{sign_test(wins, losses):.3g}")
    cells.append(f"{1e6 * result['planner_cpu_mean_s']['mean']:.0f}")
    with open(folder + "/paper/runs.csv") as f:
        runs = list(csv.DictReader(f))
    ticks = sum(int(r["collision_ticks"]) == 0 for r in runs)
    free = sum(int(r["collision_ticks"]) == 0 and int(r["swept_contact_events"]) == 0 for r in runs)
    cells.append(f"{ticks} / {free}")
    print(f"| {name} | " + " | ".join(cells) + " |")
PY
