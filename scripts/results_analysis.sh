#!/usr/bin/env bash
# Regenerates results/curves, results/supports and results/tables for the report's five codes.
#
# usage: scripts/results_analysis.sh path/to/beams-design
#
#   results/curves/paper_I.svg       sigma^2(W) of C_I, W from 0 to 26 bits (report Figures 14-18)
#   results/curves/paper_codes.csv   worst and mean sigma^2 over one period of W above the gap, exact
#   results/supports/case_X.svg      joint (er, ef) supports of the six cases, lambda = 1/2 (Tables 2, 4)
#   results/tables/paper_codes.csv   sigma^2 and sigma against W with BeAMS timing, in degrees
#   results/tables/paper_codes.h     the same as a C header for a Kalman filter
set -euo pipefail

source "$(dirname "${BASH_SOURCE[0]}")/results_common.sh"
mkdir -p results/curves results/supports results/tables

codes=()
for i in 1 2 3 4 5; do codes+=(--code "paper:$i"); done

# Report units: t1 = t0 = 1 tick, so W is in bits (phi0). Given explicitly: the default is BeAMS.
unit_bits=(--t1 1 --t0 1)
for i in 1 2 3 4 5; do
  "$bin" plot curve --code "paper:$i" "${unit_bits[@]}" --from 0 --to 26 --output "results/curves/paper_$i.svg"
done
"$bin" table --summary "${codes[@]}" "${unit_bits[@]}" >results/curves/paper_codes.csv

# The report's Table 4 with code 2: lambda = 1/2 puts W in the middle of each case's interval.
for entry in 0:0.5 A:1.5 B:2.5 C:3.5 D:11.5 E:12.5; do
  label=${entry%%:*} window=${entry#*:}
  out=results/supports/case_$label.svg
  "$bin" plot support --code paper:2 "${unit_bits[@]}" --window "$window" --output "$out"
  if ! grep -q "case $label;" "$out"; then
    echo "$0: paper:2 at W = $window is not case $label (see $out)" >&2
    exit 1
  fi
done

# BeAMS timing: 30.8 us bits of 308 ticks of 0.1 us, turret period 99840 us; W from one bit to
# 13 bits in quarter bits.
beams=(--t1 308 --t0 308 --from 308 --to 4004 --step 77 --tick-us 0.1 --turret-period-us 99840)
"$bin" table "${codes[@]}" "${beams[@]}" >results/tables/paper_codes.csv
"$bin" table "${codes[@]}" "${beams[@]}" --format header --prefix beams_paper >results/tables/paper_codes.h

echo "wrote results/curves (5 SVG, 1 CSV), results/supports (6 SVG), results/tables (CSV, header)"
