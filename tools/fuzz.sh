#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (AddressSanitizer + UBSan) into build-fuzz/ and
# runs each for SECONDS (default 60) on a fixed seed, starting from the seed corpora: the
# scenarios and scenario fixtures for the scenario loader, the recording fixtures for the
# recording reader, the episode fixtures for the reader of episodes.csv. A crash leaves its input in build-fuzz/ and fails the run.
#   bash tools/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
bash tools/setup.sh
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DDBUGSIM_FUZZ=ON -DDBUGSIM_BUILD_TESTS=OFF -DDBUGSIM_BUILD_BENCHMARKS=OFF >&2
cmake --build build-fuzz -j2 --target fuzz_scenario fuzz_recording fuzz_episodes >&2

run() {
  local target=$1
  shift
  local corpus=build-fuzz/corpus/$target
  rm -rf "$corpus"
  mkdir -p "$corpus"
  local i=0
  for seed in "$@"; do
    cp "$seed" "$corpus/seed_$((i++))"
  done
  (cd build-fuzz && "./$target" -seed=1 -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -max_len=16384 -print_final_stats=1 "corpus/$target")
}

run fuzz_scenario scenarios/*.yaml tests/fixtures/scenarios/*/scenario.yaml
run fuzz_recording tests/fixtures/recordings/*/recording.rec
run fuzz_episodes tests/fixtures/episodes/*.csv
