#!/usr/bin/env bash
# The paper's Figures 2-4 in one command: runs D-Bug0 (seed 1), Bug0+ and Bug0- on the paper's
# scenario with recording, checks each recording re-simulates bit for bit, and draws one sheet
# per planner (snapshots every 1.5 s); then D-Bug0 in the office map (snapshots every 6 s of its
# 60 s, the lower 5.5 m of the office), D-Bug0 in the corridor of pedestrians (every 2.5 s) and
# two D-Bug0 robots swapping ends of the paper's course (every 1.5 s).
# Recordings go to out/figures/, sheets to assets/figures/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh --target dbugsim
mkdir -p out/figures assets/figures
for planner in dbug0 bug0+ bug0-; do
  name=${planner/+/_plus}
  name=${name/-/_minus}
  build/dbugsim run scenarios/paper.yaml --planner "$planner" --seed 1 --record "out/figures/$name.rec"
  build/dbugsim replay "out/figures/$name.rec" --verify
  build/dbugsim replay "out/figures/$name.rec" --sheet "assets/figures/$name.png" --every 1.5
done
build/dbugsim run scenarios/office.yaml --planner dbug0 --seed 1 --record out/figures/dbug0_office.rec
build/dbugsim replay out/figures/dbug0_office.rec --verify
build/dbugsim replay out/figures/dbug0_office.rec --sheet assets/figures/dbug0_office.png --every 6 \
  --view 0,0,10,5.5
build/dbugsim run scenarios/corridor_crowd.yaml --planner dbug0 --seed 1 \
  --record out/figures/dbug0_corridor_crowd.rec
build/dbugsim replay out/figures/dbug0_corridor_crowd.rec --verify
build/dbugsim replay out/figures/dbug0_corridor_crowd.rec \
  --sheet assets/figures/dbug0_corridor_crowd.png --every 2.5 --view=-0.5,-1.8,12.5,1.8
build/dbugsim run scenarios/two_robots.yaml --planner dbug0 --seed 1 --record out/figures/dbug0_two_robots.rec
build/dbugsim replay out/figures/dbug0_two_robots.rec --verify
build/dbugsim replay out/figures/dbug0_two_robots.rec --sheet assets/figures/dbug0_two_robots.png --every 1.5
build/dbugsim run scenarios/navigation/u_trap.yaml --planner orca --global-planner theta_star \
  --record out/figures/orca_u_trap.rec
build/dbugsim replay out/figures/orca_u_trap.rec --verify
build/dbugsim replay out/figures/orca_u_trap.rec --sheet assets/figures/orca_u_trap.png --every 5.4 \
  --view=-0.5,-2,6.5,2.5
