#!/usr/bin/env bash
# Installs the Debian 12 packages dbugsim builds against, only those that are missing,
# with apt-get (as root, or through sudo). Sourced by tools/paper.sh and tools/test.sh.
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  libbox2d-dev libeigen3-dev libyaml-cpp-dev libmuparser-dev libcli11-dev nlohmann-json3-dev
  zlib1g-dev libsdl2-dev libsdl2-ttf-dev libimgui-dev libstb-dev libgif-dev libsleef-dev fonts-dejavu-core
  libgtest-dev libbenchmark-dev clang libclang-rt-14-dev parallel
  python3-dev pybind11-dev python3-numpy python3-pytest python3-pandas python3-matplotlib python3-yaml
  python3-cloudpickle python3-typing-extensions python3-torch
  slurm-wlm munge
  # OMPL, for tools/benchmarks/ompl_benchmark; its CMake file links the three Boost libraries,
  # which Debian's libompl-dev does not depend on.
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
)

# Node.js and npm run the MCAP conformance test (tools/mcap); any installed Node.js 18 or later
# will do, else Debian's.
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then packages+=(nodejs npm); fi

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  sudo=()
  if [[ $(id -u) -ne 0 ]]; then sudo=(sudo); fi
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends \
    "${missing[@]}"
fi

# The MCAP project's own reader, at the version package-lock.json pins, for the conformance test.
mcap_check="$(dirname "${BASH_SOURCE[0]}")/mcap"
if [[ ! -d $mcap_check/node_modules/@mcap/core ]]; then
  echo "setup: installing @mcap/core into tools/mcap (npm ci)" >&2
  (cd "$mcap_check" && npm ci --no-audit --no-fund --loglevel=error >&2)
fi
