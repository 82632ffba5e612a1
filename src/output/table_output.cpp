// Sampled tables of sigma^2(W) as CSV and as a C header; per-code summaries as CSV.
#include "output/table_output.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>

#include "beams/error.hpp"
#include "output/c_header.hpp"
#include "output/text.hpp"

namespace beams::output {

namespace {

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

std::string upper(std::string text) {
  for (char& ch : text) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return text;
}

}  // namespace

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

std::string table_header(const variance_table& table, const std::string& prefix) {
  if (!is_c_identifier(prefix))
    throw input_error(fmt::format("invalid {} '{}': expected a C identifier (letters, digits, _)",
                                  param("prefix"), prefix));
  const std::optional<physical_unit> unit = unit_of(table.units);
  const rational scale = unit ? unit->per_tick : rational(1);
  const std::string unit_name = unit ? unit->name : "ticks";
  const std::string macro = upper(prefix);
  const std::string attribute = macro + "_TABLE_MAYBE_UNUSED";

  c_header h;
  h.comment(
      {fmt::format("sigma^2 and sigma of the beacon angle estimate against the window width W ({}_ "
                   "identifiers).",
                   prefix)});
  std::vector<std::string> about{
      "",
      "Written by beams-design table --format header; regenerate it rather than edit it.",
      "e = (er + ef)/2 is the angle error of the midpoint estimate; sigma2 = var(e | detected) "
      "with",
      "the code phase uniform over its period. The exact values (p/q) are in the CSV of the same",
      "command (--format csv); here sigma2 is the nearest double. sigma = sqrt(sigma2) is",
      "irrational in general: the nearest double to the square root.",
      "Values are given at the grid windows only: between them sigma2 is a piecewise cubic in W",
      "(beams-design curve gives the exact pieces).",
      grid_comment(table),
      units_comment(table, unit),
      fmt::format("Arrays: W in {0}, sigma2 in {0}^2, sigma in {0}.", unit_name)};
  for (std::size_t i = 0; i < table.columns.size(); ++i) {
    auto [what, bound] = code_comment(table.columns[i], unit);
    about.push_back(fmt::format("[{}] {}", i, what));
    about.push_back("    " + bound);
  }
  about.emplace_back();
  h.comment(about).open_guard(macro + "_TABLE_H");
  h.code(fmt::format(
      "#if defined(__GNUC__)\n#define {0} __attribute__((unused))\n#else\n#define {0}\n#endif\n\n",
      attribute));
  h.define(macro + "_TABLE_SAMPLES", std::to_string(table.windows.size()))
      .define(macro + "_TABLE_CODES", std::to_string(table.columns.size()))
      .code("\n");

  std::vector<double> values;
  for (const rational& w : table.windows) values.push_back(approx(w * scale));
  h.code(fmt::format("/* W, {}: the grid windows */\n", unit_name));
  h.double_array(fmt::format("{}_window_{}", prefix, unit_name), attribute, values);
  for (std::size_t i = 0; i < table.columns.size(); ++i) {
    const table_column& column = table.columns[i];
    h.code(fmt::format("\n/* [{}] {}: sigma2 in {}^2, then sigma in {} */\n", i,
                       comment_safe(column.source.name), unit_name, unit_name));
    values.clear();
    for (const rational& v : column.variance) values.push_back(approx(v * scale * scale));
    h.double_array(fmt::format("{}_sigma2_{}", prefix, i), attribute, values);
    for (double& v : values) v = std::sqrt(v);
    h.double_array(fmt::format("{}_sigma_{}", prefix, i), attribute, values);
  }

  std::string names = fmt::format(
      "\n/* Per code, in the order above. */\nstatic const char* const {}_code_names[{}] {} = {{\n",
      prefix, table.columns.size(), attribute);
  for (const table_column& column : table.columns)
    names += fmt::format("    {},\n", c_string(column.source.name));
  names += "};\n";
  names += fmt::format("static const char* const {}_code_bits[{}] {} = {{\n", prefix,
                       table.columns.size(), attribute);
  for (const table_column& column : table.columns)
    names += fmt::format("    {},\n", c_string(column.source.value.bits()));
  names += "};\n";
  for (const char* what : {"sigma2", "sigma"}) {
    names += fmt::format("static const double* const {}_{}[{}] {} = {{", prefix, what,
                         table.columns.size(), attribute);
    for (std::size_t i = 0; i < table.columns.size(); ++i)
      names += fmt::format("{}{}_{}_{}", i == 0 ? "" : ", ", prefix, what, i);
    names += "};\n";
  }
  h.code(names);
  return h.finish();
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

}  // namespace beams::output
