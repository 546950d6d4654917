#!/usr/bin/env bash
# Set up, build everything and run the whole test suite with CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
# Nothing here needs a display; anything that opens SDL video gets the dummy driver.
export SDL_VIDEODRIVER="${SDL_VIDEODRIVER:-dummy}"
ctest --test-dir build --output-on-failure -j2
