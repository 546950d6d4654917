#!/usr/bin/env bash
# The main job: set up, build, and run the paper's scenario headless with each planner.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh --target dbugsim
for planner in bug0+ bug0-; do
  build/dbugsim run scenarios/paper.yaml --planner "$planner"
  echo
done
