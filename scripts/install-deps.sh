#!/usr/bin/env bash
# Installs the Debian 12 packages the build and the tests need; does nothing when present.
set -euo pipefail
packages=(cmake ninja-build g++ libboost-dev libboost-program-options-dev libboost-graph-dev
          libtbb-dev libfmt-dev doctest-dev clang libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq "${missing[@]}"
fi
