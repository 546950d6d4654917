#!/usr/bin/env bash
# Installs the Debian 12 packages dbugsim builds against, only those that are missing,
# with apt-get (as root, or through sudo). Sourced by tools/paper.sh and tools/test.sh.
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  libbox2d-dev libeigen3-dev libyaml-cpp-dev libmuparser-dev libcli11-dev nlohmann-json3-dev
  zlib1g-dev libsdl2-dev libsdl2-ttf-dev libimgui-dev libstb-dev libgif-dev fonts-dejavu-core
  libgtest-dev libbenchmark-dev clang libclang-rt-14-dev parallel
)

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
