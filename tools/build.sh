#!/usr/bin/env bash
# Installs what is missing and builds dbugsim (Release) into build/; extra arguments are
# passed to `cmake --build` (e.g. --target dbugsim).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
# Build chatter goes to stderr so that stdout holds only what the tools print.
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >&2
cmake --build build -j2 "$@" >&2
