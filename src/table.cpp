// Sampled tables of sigma^2(W): the grid, the exact samples, CSV and C-header text.
//
// Each code's exact curve is computed once over the grid's range (or, for ranges longer than
// one period above the longest gap, over one period: sigma^2(W + P) = sigma^2(W) there) and
// every sample is the exact rational value of the piece holding W, evaluated exactly as
// curve_value() does. Floats appear only beside the exact values, and for sigma, whose square
// root is irrational in general.
#include "beams/table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>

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
    throw input_error(fmt::format("invalid --step '{}': must be > 0", to_string(step)));
  if (from <= 0)
    throw input_error(
        fmt::format("invalid --from '{}': W = 0 detects nothing, the grid must start above 0",
                    to_string(from)));
  if (from > to)
    throw input_error(
        fmt::format("invalid range: --from {} is above --to {}", to_string(from), to_string(to)));
  big_int count = floor((to - from) / step) + 1;
  if (count > big_int(max_table_samples))
    throw input_error(fmt::format(
        "invalid grid: --from {} --to {} --step {} gives {} windows, more than {}", to_string(from),
        to_string(to), to_string(step), count.str(), max_table_samples));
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

std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (char ch : text) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

/// Shortest text that reads back to the same double.
std::string float_text(double value) {
  return fmt::format("{}", value);
}

std::string float_text(const rational& value) {
  return float_text(to_double(value));
}

std::string sqrt_text(const rational& value) {
  return float_text(std::sqrt(to_double(value)));
}

/// The unit the table's W and sigma are given in besides ticks, and ticks per that unit.
struct physical_unit {
  std::string name;       // "deg" or "us"
  std::string long_name;  // for comments
  rational per_tick;
};

std::optional<physical_unit> unit_of(const table_units& units) {
  if (auto deg = units.degrees_per_tick()) return physical_unit{"deg", "degrees", *deg};
  if (units.tick_us) return physical_unit{"us", "microseconds", *units.tick_us};
  return std::nullopt;
}

std::string symbol_text(const table_code& source) {
  if (source.t1 <= 0 || source.t0 <= 0) return "symbol durations: built from runs";
  return fmt::format("t1 = {}, t0 = {} ticks", source.t1, source.t0);
}

/// Two comment lines about a code: what it is, and its bound.
std::pair<std::string, std::string> code_comment(const table_column& column,
                                                 const std::optional<physical_unit>& unit) {
  const code& c = column.source.value;
  std::string what = fmt::format("code {}: bits {}, {}, period {} ticks, longest gap {} ticks",
                                 column.source.name, c.bits().empty() ? c.label() : c.bits(),
                                 symbol_text(column.source), c.period(), c.longest_gap());
  std::string bound = fmt::format("bound sum(g^3)/(6P) = {} ticks^2, sigma <= {:.6g} ticks",
                                  to_string(column.bound), std::sqrt(to_double(column.bound)));
  if (unit)
    bound += fmt::format(" = {:.6g} {}",
                         std::sqrt(to_double(column.bound * unit->per_tick * unit->per_tick)),
                         unit->name);
  return {what, bound};
}

std::string units_comment(const variance_table& table, const std::optional<physical_unit>& unit) {
  if (!unit) return "units: W in ticks, sigma^2 in ticks^2, sigma in ticks";
  if (unit->name == "deg")
    return fmt::format(
        "units: 1 tick = {} us, turret period {} us, so 1 tick = {} deg (~{:.6g} deg)",
        to_string(*table.units.tick_us), to_string(*table.units.turret_period_us),
        to_string(unit->per_tick), to_double(unit->per_tick));
  return fmt::format("units: 1 tick = {} us (no turret period: times, not angles)",
                     to_string(unit->per_tick));
}

std::string grid_comment(const variance_table& table) {
  return fmt::format("grid: W from {} to {} step {} ticks, {} windows", to_string(table.from),
                     to_string(table.to), to_string(table.step), table.windows.size());
}

}  // namespace

variance_table sample_table(const std::vector<table_code>& codes, const rational& from,
                            const rational& to, const rational& step, const table_units& units) {
  if (codes.empty()) throw input_error("no --code given: a table needs at least one code");
  variance_table table{from, to, step, table_windows(from, to, step), {}, units};
  for (const table_code& source : codes)
    table.columns.push_back(sample_code(source, from, to, table.windows));
  return table;
}

std::string table_csv(const variance_table& table) {
  const std::optional<physical_unit> unit = unit_of(table.units);
  std::string out =
      "# beams-design table: sigma^2, the variance of the beacon angle estimate, against the "
      "window width W\n"
      "# e = (er + ef)/2 is the angle error; sigma2 = var(e | detected), exact (p/q), phase "
      "uniform\n"
      "# sigma = sqrt(sigma2) is irrational in general: given as a rounded float only\n"
      "# p_detect: probability that a window of width W sees the beacon (exact)\n";
  out += "# " + grid_comment(table) + "\n# " + units_comment(table, unit) + "\n";
  for (const table_column& column : table.columns) {
    auto [what, bound] = code_comment(column, unit);
    out += "# " + what + "\n#   " + bound + "\n";
  }
  out += "code,bits,window_ticks,p_detect,sigma2_ticks2,sigma2_ticks2_approx,sigma_ticks_approx";
  if (unit)
    out +=
        fmt::format(",window_{0},window_{0}_approx,sigma2_{0}2,sigma2_{0}2_approx,sigma_{0}_approx",
                    unit->name);
  out += "\n";
  for (const table_column& column : table.columns) {
    std::string prefix =
        csv_field(column.source.name) + "," + csv_field(column.source.value.bits());
    for (std::size_t k = 0; k < table.windows.size(); ++k) {
      const rational& w = table.windows[k];
      const rational& v = column.variance[k];
      out += fmt::format("{},{},{},{},{},{}", prefix, to_string(w), to_string(column.p_detect[k]),
                         to_string(v), float_text(v), sqrt_text(v));
      if (unit) {
        rational w_unit = w * unit->per_tick, v_unit = v * unit->per_tick * unit->per_tick;
        out += fmt::format(",{},{},{},{},{}", to_string(w_unit), float_text(w_unit),
                           to_string(v_unit), float_text(v_unit), sqrt_text(v_unit));
      }
      out += "\n";
    }
  }
  return out;
}

namespace {

bool is_identifier(const std::string& text) {
  if (text.empty() || std::isdigit(static_cast<unsigned char>(text[0]))) return false;
  return std::all_of(text.begin(), text.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_';
  });
}

std::string upper(std::string text) {
  for (char& ch : text) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return text;
}

/// Removes "*/" so that user text cannot close a comment early.
std::string comment_safe(std::string text) {
  for (std::size_t at; (at = text.find("*/")) != std::string::npos;) text.replace(at, 2, "* /");
  return text;
}

/// A C string literal holding `text` (quotes, backslashes and control characters escaped).
std::string c_string(std::string_view text) {
  std::string out = "\"";
  for (char ch : text) {
    if (ch == '"' || ch == '\\') out += '\\';
    if (static_cast<unsigned char>(ch) < 0x20) {
      out += fmt::format("\\{:03o}", static_cast<unsigned char>(ch));
      continue;
    }
    out += ch;
  }
  return out + "\"";
}

std::string double_array(const std::string& name, const std::string& attribute,
                         const std::vector<double>& values) {
  std::string out =
      fmt::format("static const double {}[{}] {} = {{\n", name, values.size(), attribute);
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k % 4 == 0) out += "   ";
    out += fmt::format(" {:.17g},", values[k]);
    if (k % 4 == 3 || k + 1 == values.size()) out += "\n";
  }
  return out + "};\n";
}

}  // namespace

std::string table_header(const variance_table& table, const std::string& prefix) {
  if (!is_identifier(prefix))
    throw input_error(
        fmt::format("invalid --prefix '{}': expected a C identifier (letters, digits, _)", prefix));
  const std::optional<physical_unit> unit = unit_of(table.units);
  const rational scale = unit ? unit->per_tick : rational(1);
  const std::string unit_name = unit ? unit->name : "ticks";
  const std::string macro = upper(prefix);
  const std::string attribute = macro + "_TABLE_MAYBE_UNUSED";

  std::string out = fmt::format(
      "/* sigma^2 and sigma of the beacon angle estimate against the window width W "
      "({}_ identifiers). */\n",
      prefix);
  out +=
      "/*\n"
      " * Written by beams-design table --format header; regenerate it rather than edit it.\n"
      " * e = (er + ef)/2 is the angle error of the midpoint estimate; sigma2 = var(e | detected) "
      "with\n"
      " * the code phase uniform over its period. The exact values (p/q) are in the CSV of the "
      "same\n"
      " * command (--format csv); here sigma2 is the nearest double. sigma = sqrt(sigma2) is\n"
      " * irrational in general: the nearest double to the square root.\n"
      " * Values are given at the grid windows only: between them sigma2 is a piecewise cubic in "
      "W\n"
      " * (beams-design curve gives the exact pieces).\n";
  out += fmt::format(" * {}\n", comment_safe(grid_comment(table)));
  out += fmt::format(" * {}\n", comment_safe(units_comment(table, unit)));
  out += fmt::format(" * Arrays: W in {0}, sigma2 in {0}^2, sigma in {0}.\n", unit_name);
  for (std::size_t i = 0; i < table.columns.size(); ++i) {
    auto [what, bound] = code_comment(table.columns[i], unit);
    out += fmt::format(" * [{}] {}\n *     {}\n", i, comment_safe(what), comment_safe(bound));
  }
  out += " */\n";
  out += fmt::format("#ifndef {0}_TABLE_H\n#define {0}_TABLE_H\n\n", macro);
  out += fmt::format(
      "#if defined(__GNUC__)\n#define {0} __attribute__((unused))\n#else\n#define {0}\n#endif\n\n",
      attribute);
  out += fmt::format("#define {}_TABLE_SAMPLES {}\n#define {}_TABLE_CODES {}\n\n", macro,
                     table.windows.size(), macro, table.columns.size());

  std::vector<double> values;
  for (const rational& w : table.windows) values.push_back(to_double(w * scale));
  out += fmt::format("/* W, {}: the grid windows */\n", unit_name);
  out += double_array(fmt::format("{}_window_{}", prefix, unit_name), attribute, values);
  for (std::size_t i = 0; i < table.columns.size(); ++i) {
    const table_column& column = table.columns[i];
    out += fmt::format("\n/* [{}] {}: sigma2 in {}^2, then sigma in {} */\n", i,
                       comment_safe(column.source.name), unit_name, unit_name);
    values.clear();
    for (const rational& v : column.variance) values.push_back(to_double(v * scale * scale));
    out += double_array(fmt::format("{}_sigma2_{}", prefix, i), attribute, values);
    for (double& v : values) v = std::sqrt(v);
    out += double_array(fmt::format("{}_sigma_{}", prefix, i), attribute, values);
  }

  out += fmt::format(
      "\n/* Per code, in the order above. */\nstatic const char* const {}_code_names[{}] {} = {{\n",
      prefix, table.columns.size(), attribute);
  for (const table_column& column : table.columns)
    out += fmt::format("    {},\n", c_string(column.source.name));
  out += "};\n";
  out += fmt::format("static const char* const {}_code_bits[{}] {} = {{\n", prefix,
                     table.columns.size(), attribute);
  for (const table_column& column : table.columns)
    out += fmt::format("    {},\n", c_string(column.source.value.bits()));
  out += "};\n";
  for (const char* what : {"sigma2", "sigma"}) {
    out += fmt::format("static const double* const {}_{}[{}] {} = {{", prefix, what,
                       table.columns.size(), attribute);
    for (std::size_t i = 0; i < table.columns.size(); ++i)
      out += fmt::format("{}{}_{}_{}", i == 0 ? "" : ", ", prefix, what, i);
    out += "};\n";
  }
  out += fmt::format("\n#endif /* {}_TABLE_H */\n", macro);
  return out;
}

std::vector<code_summary> summarize_codes(const std::vector<table_code>& codes,
                                          const std::optional<rational>& from,
                                          const std::optional<rational>& to) {
  if (codes.empty()) throw input_error("no --code given: a summary needs at least one code");
  std::vector<code_summary> out;
  for (const table_code& source : codes) {
    window_range range = default_window_range(source.value);
    rational lo = from.value_or(range.from), hi = to.value_or(range.to);
    variance_curve curve = compute_curve(source.value, lo, hi);
    out.push_back({source, lo, hi, variance_bound(source.value), curve.worst, curve.mean});
  }
  return out;
}

std::string summary_csv(const std::vector<code_summary>& summaries) {
  std::string out =
      "# beams-design table --summary: worst and mean of sigma^2(W) over a window range, exact\n"
      "# sigma^2 in ticks^2, W in ticks; bound = sum(g^3)/(6P); worst_exact = 0: the worst lies at "
      "a root\n"
      "# of a cubic (below the longest gap) and only its float is meaningful; mean_exact = 0: the "
      "range\n"
      "# reaches below the longest gap, where a logarithm appears, and only mean_approx is given\n"
      "code,bits,t1,t0,period_ticks,longest_gap_ticks,from,to,bound,bound_approx,worst,worst_"
      "approx,"
      "worst_at,worst_at_approx,worst_exact,mean,mean_approx,mean_exact,worst_over_bound_approx\n";
  for (const code_summary& s : summaries) {
    const code& c = s.source.value;
    double worst = s.worst.exact ? s.worst.value.to_double() : s.worst.approx;
    double where = s.worst.exact ? s.worst.where.to_double() : s.worst.where_approx;
    double bound = to_double(s.bound);
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
                       csv_field(s.source.name), csv_field(c.bits()), s.source.t1, s.source.t0,
                       c.period(), c.longest_gap(), to_string(s.from), to_string(s.to),
                       to_string(s.bound), float_text(bound),
                       s.worst.exact ? csv_field(s.worst.value.to_string()) : "", float_text(worst),
                       s.worst.exact ? csv_field(s.worst.where.to_string()) : "", float_text(where),
                       s.worst.exact ? 1 : 0, s.mean.exact ? to_string(s.mean.value) : "",
                       float_text(s.mean.approx), s.mean.exact ? 1 : 0,
                       bound > 0 ? float_text(worst / bound) : "");
  }
  return out;
}

}  // namespace beams
