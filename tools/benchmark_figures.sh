#!/usr/bin/env bash
# docs/benchmark.md's benchmark: the standard suite (the paper's scenario, the shipped scenes and 20
# scenes of each generated family) with every planner, and the throughput run of 500
# circle-crossing scenes; copies the report's pictures to assets/benchmark/. About 4 minutes on
# 2 cores.
#   bash tools/benchmark_figures.sh [OUT]   (default out/benchmark)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/benchmark}
bash tools/build.sh >&2
rm -rf "$out/standard" "$out/circle_crossing"
build/dbugsim benchmark scenarios/suites/standard.yaml --seeds 1 --out "$out/standard" >/dev/null
build/dbugsim benchmark scenarios/suites/circle_crossing.yaml --seeds 1 \
  --out "$out/circle_crossing" >/dev/null
mkdir -p assets/benchmark
cp "$out"/standard/figures/*.png assets/benchmark/
echo "reports: $out/standard/report.md, $out/circle_crossing/report.md" >&2
