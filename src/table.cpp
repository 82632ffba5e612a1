// Sampled tables of sigma^2(W): the grid and the exact samples (written by output/table_output).
//
// Each code's exact curve is computed once over the grid's range (or, for ranges longer than
// one period above the longest gap, over one period: sigma^2(W + P) = sigma^2(W) there) and
// every sample is the exact rational value of the piece holding W, evaluated exactly as
// curve_value() does. Floats appear only beside the exact values, and for sigma, whose square
// root is irrational in general.
#include "beams/table.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "beams/analysis.hpp"
#include "beams/error.hpp"

namespace beams {

std::optional<rational> table_units::degrees_per_tick() const {
  if (!tick_us || !turret_period_us) return std::nullopt;
  return 360 * *tick_us / *turret_period_us;
}

std::vector<rational> table_windows(const rational& from, const rational& to,
                                    const rational& step) {
  if (step <= 0)
    throw input_error(fmt::format("invalid {} '{}': must be > 0", param("step"), to_string(step)));
  if (from <= 0)
    throw input_error(
        fmt::format("invalid {} '{}': W = 0 detects nothing, the grid must start above 0",
                    param("from"), to_string(from)));
  if (from > to)
    throw input_error(fmt::format("invalid range: {} {} is above {} {}", param("from"),
                                  to_string(from), param("to"), to_string(to)));
  big_int count = floor((to - from) / step) + 1;
  if (count > big_int(max_table_samples))
    throw input_error(fmt::format("invalid grid: {} {} {} {} {} {} gives {} windows, more than {}",
                                  param("from"), to_string(from), param("to"), to_string(to),
                                  param("step"), to_string(step), count.str(), max_table_samples));
  std::vector<rational> windows;
  windows.reserve(static_cast<std::size_t>(count));
  for (std::size_t k = 0; k < static_cast<std::size_t>(count); ++k)
    windows.push_back(from + step * k);
  return windows;
}

namespace {

/// The piece curve_value() evaluates at W: the first with W < to, else the last.
const curve_piece& piece_at(const variance_curve& curve, const rational& window) {
  auto it = std::upper_bound(curve.pieces.begin(), curve.pieces.end(), window,
                             [](const rational& w, const curve_piece& p) { return w < p.to; });
  return it == curve.pieces.end() ? curve.pieces.back() : *it;
}

rational evaluate(const curve_piece& p, const rational& window) {
  rational num = 0;
  for (int j = 3; j >= 0; --j) num = num * window + p.numerator[j];
  return num / (p.denominator[0] + p.denominator[1] * window);
}

rational detection_probability(const code& c, const rational& window) {
  rational missed = 0;
  for (const gap& g : c.gaps())
    if (window < g.length) missed += rational(g.length) - window;
  return (rational(c.period()) - missed) / c.period();
}

table_column sample_code(const table_code& source, const rational& from, const rational& to,
                         const std::vector<rational>& windows) {
  const code& c = source.value;
  const rational period(c.period());
  const rational base = std::max(from, rational(c.longest_gap()));
  const bool periodic = to > base + period;
  variance_curve curve = compute_curve(c, from, periodic ? base + period : to);
  table_column column{source, variance_bound(c), {}, {}};
  column.variance.reserve(windows.size());
  column.p_detect.reserve(windows.size());
  for (const rational& w : windows) {
    rational reduced = w;
    if (periodic && w > curve.to) reduced = w - rational(floor((w - base) / period)) * period;
    column.variance.push_back(evaluate(piece_at(curve, reduced), reduced));
    column.p_detect.push_back(detection_probability(c, w));
  }
  return column;
}

}  // namespace

variance_table sample_table(const std::vector<table_code>& codes, const rational& from,
                            const rational& to, const rational& step, const table_units& units) {
  if (codes.empty())
    throw input_error(fmt::format("no {} given: a table needs at least one code", param("code")));
  variance_table table{from, to, step, table_windows(from, to, step), {}, units};
  for (const table_code& source : codes)
    table.columns.push_back(sample_code(source, from, to, table.windows));
  return table;
}

std::vector<code_summary> summarize_codes(const std::vector<table_code>& codes,
                                          const std::optional<rational>& from,
                                          const std::optional<rational>& to) {
  if (codes.empty())
    throw input_error(fmt::format("no {} given: a summary needs at least one code", param("code")));
  std::vector<code_summary> out;
  for (const table_code& source : codes) {
    window_range range = default_window_range(source.value);
    rational lo = from.value_or(range.from), hi = to.value_or(range.to);
    variance_curve curve = compute_curve(source.value, lo, hi);
    out.push_back({source, lo, hi, variance_bound(source.value), curve.worst, curve.mean});
  }
  return out;
}

}  // namespace beams
