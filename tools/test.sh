#!/usr/bin/env bash
# Set up, build everything and run the whole test suite with CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
ctest --test-dir build --output-on-failure -j2
