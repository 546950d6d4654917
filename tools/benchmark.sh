#!/usr/bin/env bash
# Set up, build and run the benchmarks: the performance targets, each by the current path and
# the previous one in the same run with their ratio (tools/benchmarks/compare.py: D-Bug0's paper
# run and busiest tick, a headless process's start, the paper experiment), then one planning
# tick of each baseline (DWA, ORCA, MPPI) at the paper scenario's busiest tick and a whole DWA
# and MPPI run on the corridor map by both paths, the map
# benchmark, reading the shipped pedestrian recordings, the global planner's grid, plans and
# tick with the navigation layer beside without, OMPL's RRT* and PRM* beside Lazy Theta*, and
# dbugsim.gym's batch from C++ and from Python.
#   bash tools/benchmark.sh [GOOGLE BENCHMARK OPTIONS for dbug0_benchmark]
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh --target dbugsim --target dbug0_benchmark --target baselines_benchmark \
  --target map_benchmark --target tracks_benchmark --target navigation_benchmark \
  --target ompl_benchmark --target learning_benchmark --target dbugsim_python
/usr/bin/python3 tools/benchmarks/compare.py "$@"
build/baselines_benchmark --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
build/map_benchmark
build/tracks_benchmark
build/navigation_benchmark
build/ompl_benchmark
build/learning_benchmark
PYTHONPATH=build/python /usr/bin/python3 tools/benchmarks/gym_benchmark.py
