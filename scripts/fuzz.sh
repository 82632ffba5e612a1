#!/usr/bin/env bash
# Builds the libFuzzer harnesses (clang++, -DBEAMS_FUZZ=ON, in build-fuzz/) and runs each for
# SECONDS seconds (default 10) from its committed seed corpus. Exits non-zero on any finding;
# the crashing input is left in build-fuzz/findings/. New inputs go to build-fuzz/corpus/, so
# the committed corpora change only when someone copies a useful input there on purpose.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-10}"
[[ "$seconds" =~ ^[1-9][0-9]*$ ]] || { echo "usage: scripts/fuzz.sh [SECONDS per harness]" >&2; exit 2; }
command -v clang++ >/dev/null || { echo "scripts/fuzz.sh: clang++ is needed" >&2; exit 1; }

cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DBEAMS_FUZZ=ON -DBEAMS_TESTS=OFF ${CMAKE_CXX_COMPILER_LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER=$CMAKE_CXX_COMPILER_LAUNCHER} >/dev/null
harnesses=(rational code limits json engine candidates family observed identification)
cmake --build build-fuzz --target "${harnesses[@]/#/fuzz_}"

mkdir -p build-fuzz/findings
status=0
for h in "${harnesses[@]}"; do
  mkdir -p "build-fuzz/corpus/$h"
  echo "fuzz_$h: ${seconds} s"
  if ! ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      "build-fuzz/tests/fuzz/fuzz_$h" -max_total_time="$seconds" -max_len=4096 -timeout=10 \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="build-fuzz/findings/$h-" \
      "build-fuzz/corpus/$h" "tests/fuzz/corpus/$h" 2>"build-fuzz/fuzz_$h.log"; then
    echo "fuzz_$h: FINDING (log: build-fuzz/fuzz_$h.log, input: build-fuzz/findings/$h-*)" >&2
    tail -30 "build-fuzz/fuzz_$h.log" >&2
    status=1
  else
    grep -E "stat::number_of_executed_units|stat::average_exec_per_sec" "build-fuzz/fuzz_$h.log" || true
  fi
done
exit "$status"
