#!/usr/bin/env bash
# Configure, build and run the whole test suite (the README's second command).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build
# One ctest test per doctest suite plus the find_package consumer test; they are independent.
ctest --test-dir build --output-on-failure --parallel "$(nproc)"
