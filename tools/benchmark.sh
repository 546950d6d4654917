#!/usr/bin/env bash
# Set up, build and run D-Bug0's benchmarks (tools/benchmarks): one optimisation at the paper
# scenario's busiest tick, and whole paper runs of D-Bug0 and Bug0+ measured side by side.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh --target dbug0_benchmark
build/dbug0_benchmark --benchmark_repetitions=3 --benchmark_report_aggregates_only=true "$@"
