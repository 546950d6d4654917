#!/usr/bin/env bash
# The whole test suite, as CI runs it: set up, then
#   1. build (Release) and run every test with CTest (the Python module's and the MCAP
#      conformance test among them);
#   2. run tools/cluster/benchmark.sbatch on a real one-node Slurm started for it
#      (tools/cluster/slurm_test.sh: its shards, a cancelled task, reruns), once;
#   3. build with AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/) and run every
#      test again; any sanitizer report fails its test;
#   4. run the libFuzzer targets for FUZZ_SECONDS each (default 60) on a fixed seed.
set -euo pipefail
cd "$(dirname "$0")/.."
# Nothing here needs a display; anything that opens SDL video gets the dummy driver.
export SDL_VIDEODRIVER="${SDL_VIDEODRIVER:-dummy}"

logs=$(mktemp -d)
trap 'rm -rf "$logs"' EXIT
# Runs CTest in a build folder, keeping its output to count the tests at the end.
suite() {
  local folder=$1
  shift
  env "$@" ctest --test-dir "$folder" --output-on-failure -j2 | tee "$logs/$folder.log"
}
count() { grep -Eo 'tests failed out of [0-9]+' "$logs/$1.log" | grep -Eo '[0-9]+$'; }

bash tools/build.sh
suite build

echo "== Slurm: the cluster script on a real one-node cluster" >&2
bash tools/cluster/slurm_test.sh build/dbugsim

echo "== sanitizers: address, undefined" >&2
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDBUGSIM_SANITIZE=address,undefined \
  -DDBUGSIM_BUILD_BENCHMARKS=OFF >&2
cmake --build build-asan -j2 >&2
suite build-asan ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1

echo "== fuzzing" >&2
bash tools/fuzz.sh "${FUZZ_SECONDS:-60}" >"$logs/fuzz.log" 2>&1 || {
  tail -n 60 "$logs/fuzz.log"
  exit 1
}
grep -E '^Done [0-9]+ runs' "$logs/fuzz.log"
echo "tests: $(($(count build) + $(count build-asan))) passed, 0 failed (release and sanitizer builds; the fuzzers clean)"
