// Simulation reports (turret lattice, Monte Carlo) as text, JSON, CSV and an SVG picture.
#pragma once

#include <string>

#include "beams/curve.hpp"
#include "beams/json.hpp"
#include "beams/plot.hpp"
#include "beams/simulation.hpp"
#include "beams/units.hpp"
#include "output/text.hpp"

namespace beams::output {

/// Text: the code, the units, bound, lattice and sampling settings, then one W (exact values
/// with floats beside them) or a sweep table (floats for reading) and its worst row. Periods
/// and windows in ticks with us (and degrees when `units` know a turret speed) beside; the
/// variances in ticks^2 with sigma in us (and degrees) beside. The sweep table is a
/// text_table; `style.exact` adds the exact stationary and lattice variances.
std::string simulate_text(const simulation_report& report, const unit_system& units,
                          const text_style& style = {});
/// JSON: `code`, `bits`, `period`, `units` and `period_units` (output/units_output.hpp),
/// `mode`, lattice settings (with `turret_period_units`); for one W the row's members
/// (`window`, `window_units`, `stationary`, `bound`, lattice statistics, `random`), for a
/// sweep `windows` (a list of rows), `bound` and `worst`. A row's exact variances carry their
/// us^2 (and deg^2) in `stationary_units` and `variance_units`
/// (output/units_output's variance_units_json). Exact values are "p/q" strings.
json simulate_json(const simulation_report& report, const unit_system& units);
/// CSV: one row per window, exact values with floats beside them.
std::string simulate_csv(const simulation_report& report);
/// SVG: `curve` (the exact sigma^2(W) over the sweep) as a line, the lattice and sampled
/// variances as markers; W and sigma^2 drawn in `units`.
std::string simulate_svg(const simulation_report& report, const variance_curve& curve,
                         const std::string& title, const plot_units& units = {});

}  // namespace beams::output
