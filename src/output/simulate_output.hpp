// Simulation reports (turret lattice, Monte Carlo) as text, JSON, CSV and an SVG picture.
#pragma once

#include <string>

#include "beams/curve.hpp"
#include "beams/json.hpp"
#include "beams/simulation.hpp"

namespace beams::output {

/// Text: the code, bound, lattice and sampling settings, then one W (exact values with
/// floats beside them) or a sweep table (floats for reading) and its worst row.
std::string simulate_text(const simulation_report& report);
/// JSON: `code`, `bits`, `period`, `mode`, lattice settings; for one W the row's members
/// (`window`, `stationary`, `bound`, lattice statistics, `random`), for a sweep `windows`
/// (a list of rows), `bound` and `worst`. Exact values are "p/q" strings.
json simulate_json(const simulation_report& report);
/// CSV: one row per window, exact values with floats beside them.
std::string simulate_csv(const simulation_report& report);
/// SVG: `curve` (the exact sigma^2(W) over the sweep) as a line, the lattice and sampled
/// variances as markers.
std::string simulate_svg(const simulation_report& report, const variance_curve& curve,
                         const std::string& title);

}  // namespace beams::output
