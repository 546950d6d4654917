#!/usr/bin/env bash
# The main job: set up, build, and run the paper's experiment headless (method §5): 30 seeded
# runs each of D-Bug0, Bug0+ and Bug0- on the paper's scenario. Tables go to stdout;
# runs.csv and summary.json to out/paper/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh --target dbugsim
build/dbugsim experiment scenarios/paper.yaml --runs 30 --out out/paper
