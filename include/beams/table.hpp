// Lookup tables of sigma^2(W) sampled on a grid of windows (output/table_output writes them).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "beams/code.hpp"
#include "beams/curve.hpp"
#include "beams/rational.hpp"

namespace beams {

/// Most samples (windows) in one table.
inline constexpr std::size_t max_table_samples = 1'000'000;

/// One code of a table, with the name the user gave it (such as "paper:1") and, when the
/// code came from a bit string, its symbol durations (0 when unknown).
struct table_code {
  std::string name;
  code value;
  ticks t1 = 0, t0 = 0;
};

/// The windows from, from + step, ..., up to to (included when on the grid). Exact.
/// Throws input_error naming the parameter from/to/step when step <= 0, from <= 0 (W = 0 detects
/// nothing), from > to, or more than max_table_samples windows would result.
std::vector<rational> table_windows(const rational& from, const rational& to, const rational& step);

/// One code's column: sigma^2 (exact, ticks^2) and the detection probability at each window.
struct table_column {
  table_code source;
  rational bound;  ///< sum(g^3) / (6P), ticks^2
  std::vector<rational> variance;
  std::vector<rational> p_detect;
};

/// Physical units of a table. Without them everything is in ticks.
struct table_units {
  std::optional<rational> tick_us;           ///< microseconds per tick
  std::optional<rational> turret_period_us;  ///< with tick_us: angles in degrees
  /// Degrees per tick (360 tick_us / turret_period_us) when both are known. Exact.
  std::optional<rational> degrees_per_tick() const;
};

struct variance_table {
  rational from, to, step;  ///< the grid, ticks
  std::vector<rational> windows;
  std::vector<table_column> columns;
  table_units units;
};

/// Samples sigma^2(W) of every code on table_windows(from, to, step), exactly: each value
/// equals curve_value() of the code's exact curve (and analyze_window()'s var_error) at that
/// W. Above the longest gap the curve's period in W is used, so any range is accepted.
/// REQUIRES: at least one code (input_error otherwise); see table_windows() for the grid.
variance_table sample_table(const std::vector<table_code>& codes, const rational& from,
                            const rational& to, const rational& step,
                            const table_units& units = {});

/// Worst and mean sigma^2 of one code over a window range, exact (see variance_curve).
struct code_summary {
  table_code source;
  rational from, to;
  rational bound;
  curve_extreme worst;
  curve_mean mean;
};

/// For each code, the summary over [from, to], or over default_window_range() (one period
/// of W above the longest gap) when no range is given.
std::vector<code_summary> summarize_codes(const std::vector<table_code>& codes,
                                          const std::optional<rational>& from,
                                          const std::optional<rational>& to);

}  // namespace beams
