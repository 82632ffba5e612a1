// Ranges written "A:B" (lengths, durations, windows) and the one window-range type.
#pragma once

#include <string_view>

#include "beams/rational.hpp"

namespace beams {

/// The two ends of "A:B", as written (either may be empty).
struct range_ends {
  std::string_view from, to;
};

/// Splits "A:B" at its one colon: the one A:B parser that every range option goes
/// through. `name` names the input (a param() key, or a name), `expected` says what the
/// ends are ("A:B in bits"). Throws input_error "invalid <name> '<text>': expected
/// <expected>" unless the text holds exactly one colon.
range_ends split_range(std::string_view text, std::string_view name, std::string_view expected);

/// An inclusive range of window widths W, in ticks. The one window-range type: the
/// default range of a code (curve.hpp), a search's common range, a sweep's ends.
struct window_range {
  rational from, to;
};

/// Parses "A:B" (each end an integer, p/q or decimal, in ticks; both required). Throws
/// input_error naming `name` on bad text and on A > B ("contradictory").
window_range parse_window_range(std::string_view text, std::string_view name);

}  // namespace beams
