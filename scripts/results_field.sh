#!/usr/bin/env bash
# Regenerates results/field/ (docs/field.md): a 3000 x 2000 mm table with BeAMS timing (30.8 us
# bits of 308 ticks of 0.1 us, turret period 99840 us), the report's family C_1..C_5 on three
# beacons with a Gaussian-gain window law, and a five-beacon design (search over the field's
# window range) with a calibration table; their maps, Monte Carlo checks and assignments.
#
# usage: scripts/results_field.sh path/to/beams-design
#
#   results/field/report.family.json     the report's family, BeAMS timing
#   results/field/report3.field.json     3 beacons, Gaussian gain (4 deg at 1 m, gone at 5 m)
#   results/field/report3.txt            its map at 10 mm: the summary
#   results/field/report3.json|csv       the grid at 50 mm (10 mm would be 60,000 rows; floats stated)
#   results/field/report3.svg            plot field
#   results/field/report3_mc.txt         Monte Carlo (2000 draws per point, 200 mm grid)
#   results/field/report3_assign.txt     assign
#   results/field/design5.family.json    search --field: 5 codes over the window range of the field
#   results/field/design5.field.json     5 beacons, calibration table
#   results/field/design5.txt|json|csv|svg, design5_mc.txt, design5_assign.txt
set -euo pipefail

source "$(dirname "${BASH_SOURCE[0]}")/results_common.sh"
out=results/field
mkdir -p "$out"

cat >"$out/report.family.json" <<'JSON'
{"format": "beams-family", "version": 1,
 "provenance": {"tool": "beams-design", "source": "the report's family C_1..C_5 (Nc = 5)"},
 "timing": {"tick_us": "1/10", "t1_ticks": 308, "t0_ticks": 308},
 "beacons": [{"id": 1, "bits": "101111111110"}, {"id": 2, "bits": "110111111110"},
             {"id": 3, "bits": "111011111110"}, {"id": 4, "bits": "111101111110"},
             {"id": 5, "bits": "111110111110"}]}
JSON

cat >"$out/report3.field.json" <<'JSON'
{"format": "beams-field", "version": 1,
 "description": "3000 x 2000 mm table, the report's C_1..C_3 on three beacons, Gaussian gain",
 "field": {"width_mm": 3000, "height_mm": 2000},
 "family": "report.family.json",
 "turret": {"period_us": "99840"},
 "window": {"w_ref_deg": 4, "d_ref_mm": 1000, "d_max_mm": 5000},
 "beacons": [{"name": "A", "x_mm": -62, "y_mm": -62, "id": 1},
             {"name": "B", "x_mm": -62, "y_mm": 2062, "id": 2},
             {"name": "C", "x_mm": 3062, "y_mm": 1000, "id": 3}],
 "sigma_extra_deg": 0.05,
 "grid_mm": 10}
JSON

"$bin" field --field "$out/report3.field.json" >"$out/report3.txt"
"$bin" field --field "$out/report3.field.json" --grid-mm 50 --format json >"$out/report3.json"
"$bin" field --field "$out/report3.field.json" --grid-mm 50 --format csv >"$out/report3.csv"
"$bin" plot field --field "$out/report3.field.json" --grid-mm 20 --output "$out/report3.svg"
"$bin" field --field "$out/report3.field.json" --grid-mm 200 --monte-carlo 2000 --seed 1 \
  >"$out/report3_mc.txt"
"$bin" assign --field "$out/report3.field.json" --grid-mm 50 >"$out/report3_assign.txt"

# The five-beacon design: the window range the field needs (narrowest and widest W_b over the
# field with a calibration table), then the best 5 codes identified from its narrowest end.
cat >"$out/design5.field.json" <<'JSON'
{"format": "beams-field", "version": 1,
 "description": "3000 x 2000 mm table, a 5-beacon design, calibration table",
 "field": {"width_mm": 3000, "height_mm": 2000},
 "family": "design5.family.json",
 "turret": {"period_us": "99840"},
 "window": {"table": [[250, 8], [500, 6], [1000, 4.2], [2000, 2.8], [3000, 2.0], [4000, 1.4]]},
 "beacons": [{"name": "A", "x_mm": -62, "y_mm": -62, "id": 1},
             {"name": "B", "x_mm": -62, "y_mm": 2062, "id": 2},
             {"name": "C", "x_mm": 3062, "y_mm": 2062, "id": 3},
             {"name": "D", "x_mm": 3062, "y_mm": -62, "id": 4},
             {"name": "E", "x_mm": 1500, "y_mm": 2062, "id": 5}],
 "sigma_extra_deg": 0.05,
 "grid_mm": 10}
JSON
# search --field: the window range from the layout (windows do not depend on the codes, so the
# report's family stands in for the family not yet found: it gives the symbol timing), every
# code identified from its narrow end, the best family's codes assigned to the beacons, the map.
sed 's/"design5.family.json"/"report.family.json"/' "$out/design5.field.json" >"$out/design5_report.field.json"
"$bin" search --field "$out/design5_report.field.json" --grid-mm 50 --top 1 \
  --save "$out/design5.family.json" >"$out/design5_search.txt"
rm -f "$out/design5_report.field.json"

"$bin" field --field "$out/design5.field.json" >"$out/design5.txt"
"$bin" field --field "$out/design5.field.json" --grid-mm 50 --format json >"$out/design5.json"
"$bin" field --field "$out/design5.field.json" --grid-mm 50 --format csv >"$out/design5.csv"
"$bin" plot field --field "$out/design5.field.json" --grid-mm 20 --output "$out/design5.svg"
"$bin" field --field "$out/design5.field.json" --grid-mm 200 --monte-carlo 2000 --seed 1 \
  >"$out/design5_mc.txt"
"$bin" assign --field "$out/design5.field.json" --grid-mm 50 >"$out/design5_assign.txt"
