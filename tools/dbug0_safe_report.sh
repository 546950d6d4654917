#!/usr/bin/env bash
# dbug0-safe measured where issue 30 asks (docs/method.md, Extensions; docs/benchmark.md): the
# paper's scene (30 runs beside the paper's D-Bug0), the standard and circle-crossing suites
# (tools/benchmark_figures.sh, every planner), CrowdNav's 500 test cases (every planner), and
# the paired sign tests of dbug0-safe against every other planner on each suite (and on the
# standard suite's paper_perturbed scenes). About 15 minutes on 2 cores.
#   bash tools/dbug0_safe_report.sh [OUT]   (default out)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
bash tools/benchmark_figures.sh "$out/benchmark"
rm -rf "$out/dbug0_safe"
build/dbugsim experiment scenarios/paper.yaml --planners dbug0,dbug0-safe --runs 30 \
  --out "$out/dbug0_safe/paper" | grep -E '^\|(---| Planner| dbug0)' | head -4
build/dbugsim benchmark scenarios/suites/crowdnav.yaml --out "$out/dbug0_safe/crowdnav" \
  | sed -n '/^## Outcomes/,/^!\[/p'
/usr/bin/python3 - "$out" <<'PY'
import csv, sys

sys.path.insert(0, "tools")
from pairing import better, sign_test

out = sys.argv[1]

for title, folder, only in (("standard suite", "benchmark/standard", ""),
                            ("its paper_perturbed scenes", "benchmark/standard", "paper_perturbed"),
                            ("circle crossing", "benchmark/circle_crossing", ""),
                            ("CrowdNav's test cases", "dbug0_safe/crowdnav", "")):
    by = {}
    with open(f"{out}/{folder}/episodes.csv") as f:
        for r in csv.DictReader(f):
            if r["scene"].startswith(only):
                by.setdefault(r["planner"], {})[(r["scene"], r["seed"])] = r
    mine = by["dbug0-safe"]
    print(f"\ndbug0-safe paired, {title} ({len(mine)} scenes):\n")
    print("| Planner | Success (%) | dbug0-safe wins | Planner wins | Ties | Sign test p |")
    print("|---|---|---|---|---|---|")
    rate = lambda rows: 100 * sum(r["outcome"] == "success" for r in rows.values()) / len(rows)
    print(f"| dbug0-safe | {rate(mine):.1f} | | | | |")
    for planner, theirs in by.items():
        if planner == "dbug0-safe":
            continue
        duel = [better(mine[k], theirs[k]) for k in mine]
        w, l = duel.count(1), duel.count(-1)
        print(f"| {planner} | {rate(theirs):.1f} | {w} | {l} | {len(duel) - w - l} | {sign_test(w, l):.3g} |")
PY
