// Turret-period rankings as text, JSON and CSV.
#pragma once

#include <cstddef>
#include <string>

#include "beams/json.hpp"
#include "beams/turret.hpp"

namespace beams::output {

/// Text: the codes, periods, metric and threshold, the table of gcd groups, then the `top`
/// ranked periods. Excess values as signed percentages (floats, for reading).
std::string turret_text(const turret_options& options, const turret_ranking& ranking,
                        std::size_t top);
/// JSON: `codes`, `metric`, `threshold`, `classes`, `groups`, `top` (the first `top` ranked
/// periods), `passing_periods`, `partial`. Exact values are "p/q" strings.
json turret_json(const turret_options& options, const turret_ranking& ranking, std::size_t top);
/// CSV: one row per ranked period, exact excess with a float beside it.
std::string turret_csv(const turret_options& options, const turret_ranking& ranking);

}  // namespace beams::output
