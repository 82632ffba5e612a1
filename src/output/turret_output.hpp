// Turret-period rankings as text, JSON and CSV.
#pragma once

#include <cstddef>
#include <string>

#include "beams/json.hpp"
#include "beams/turret.hpp"
#include "beams/units.hpp"

namespace beams::output {

/// Text: the units, the codes (periods in ticks and us), periods, metric and threshold, the
/// table of gcd groups, then the `top` ranked periods (T in ticks and us). Excess values as
/// signed percentages (floats, for reading).
std::string turret_text(const turret_options& options, const turret_ranking& ranking,
                        std::size_t top, const unit_system& units);
/// JSON: `units` (output/units_output.hpp), `codes` (each with `period_units`), `metric`,
/// `threshold`, `classes`, `groups`, `top` (the first `top` ranked periods, each with
/// `turret_period_units`), `passing_periods`, `partial`. Exact values are "p/q" strings.
json turret_json(const turret_options& options, const turret_ranking& ranking, std::size_t top,
                 const unit_system& units);
/// CSV: one row per ranked period, exact excess with a float beside it.
std::string turret_csv(const turret_options& options, const turret_ranking& ranking);

}  // namespace beams::output
