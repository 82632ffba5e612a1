// The exact piecewise sigma^2(W) curve, its worst case and its mean as text, JSON and CSV.
#pragma once

#include <string>

#include "beams/code.hpp"
#include "beams/curve.hpp"
#include "beams/json.hpp"
#include "beams/units.hpp"

namespace beams::output {

/// JSON: `code`, `bits`, `period`, `longest_gap`, `from`, `to`, `units` and the period and
/// range in units (output/units_output.hpp), `bound`, `formula`, `pieces` (each `from`, `to`,
/// `case`, `numerator`, `denominator` coefficients), `worst` and `mean`. Exact values are
/// "p/q" strings.
json curve_json(const code& c, const variance_curve& curve, const unit_system& units);
/// Text: the code, units, range, worst case and mean, then one line per piece with its
/// rational function of W.
std::string curve_text(const code& c, const variance_curve& curve, const unit_system& units);
/// CSV: one row per piece, `from,to,case,n0,n1,n2,n3,d0,d1`, exact.
std::string curve_csv(const variance_curve& curve);

}  // namespace beams::output
