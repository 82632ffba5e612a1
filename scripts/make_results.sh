#!/usr/bin/env bash
# Regenerates everything in results/ from the built tools (run scripts/test.sh or the
# README's first command first). Usage: scripts/make_results.sh [build-dir]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
tool="$build/beams-design"
[ -x "$tool" ] || { echo "make_results: $tool not built (run the README's first command)" >&2; exit 1; }
mkdir -p results
scripts/results_analysis.sh "$tool"
scripts/results_turret.sh "$tool"
scripts/results_search.sh "$tool"
scripts/results_identification.sh "$tool"
scripts/results_field.sh "$tool"
# The Fresh machine section: the table scripts/time_readme.sh results/fresh_machine.md wrote
# (run by hand on the machine described; it clones and builds from scratch).
"$build/beams-bench" --fresh-machine results/fresh_machine.md results/bench.md
echo "make_results: results/ regenerated" >&2
