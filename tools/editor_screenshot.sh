#!/usr/bin/env bash
# docs/editor.md's screenshot: plays tools/editor_demo.script into the editor headless
# (SDL's dummy video driver) and writes what the window shows to assets/editor.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh --target dbugsim --target dbugsim-editor
SDL_VIDEODRIVER=dummy build/dbugsim edit scenarios/paper.yaml --script tools/editor_demo.script \
  --screenshot assets/editor.png
