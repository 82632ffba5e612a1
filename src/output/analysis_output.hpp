// One window's exact analysis (joint distribution, moments, support) as text and JSON.
#pragma once

#include <string>

#include "beams/analysis.hpp"
#include "beams/code.hpp"
#include "beams/json.hpp"
#include "beams/units.hpp"

namespace beams::output {

/// JSON: `code`, `bits`, `period`, `window` (with `window_units`, `period_units`),
/// `p_detect`, `bound`, `old_bound`, `case`; when something is detected `bias`, `variance`,
/// `sigma_approx`, `moments` and `support` (else those null and an empty support); `units`:
/// output/units_output's units_json with the variance in us^2 (and deg^2 with the bounds'
/// sigmas) added. Exact values are "p/q" strings.
json analysis_json(const code& c, const window_analysis& analysis, const unit_system& units);
/// Text: one labelled line per result (exact values with floats beside them), then the
/// support pieces.
std::string analysis_text(const code& c, const window_analysis& analysis,
                          const unit_system& units);

}  // namespace beams::output
