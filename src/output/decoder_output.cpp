// The receiver's decoder of a family file as C99: integer-tick bounds, the library's predicate.
//
// The consistency predicate of identification.hpp compares measured durations with rational
// bounds: b <= B + m + t(B) for the bursts the window may have cut (b_1, b_n), B + m - t(B)
// <= b <= B + m + t(B) for the interior bursts and G - m - t(G) <= g <= G - m + t(G) for
// the gaps, t(d) = max(tolerance, relative * d). For a measurement b in whole ticks,
// b <= x is b <= floor(x) and b >= x is b >= ceil(x), exactly; so the generator computes
// every bound once, exactly, and the C code only compares int32_t values: no arithmetic on
// the measurements at all, hence no overflow and no dependence on the size of `int`. A
// bound beyond int32_t is clamped to its limit, which changes no verdict on int32_t inputs.
#include "output/decoder_output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <limits>

#include "beams/error.hpp"
#include "beams/identification.hpp"
#include "output/c_header.hpp"

namespace beams::output {

namespace {

constexpr std::size_t max_entries = 8191;  // int32_t tables under 32 KiB: 16-bit size_t is fine
constexpr std::size_t max_beacons = 65535;

rational slack(const timing_model& t, const rational& d) { return t.slack(d); }

rational ceil_of(const rational& x) {
  return rational(-floor(rational(-x)));
}

/// A bound as an int32_t literal, clamped (exact for int32_t inputs).
std::string int32_literal(const rational& bound) {
  const rational lo(std::numeric_limits<std::int32_t>::min());
  const rational hi(std::numeric_limits<std::int32_t>::max());
  const rational v = bound < lo ? lo : bound > hi ? hi : bound;
  const auto value = static_cast<long long>(numerator(v));
  if (value == std::numeric_limits<std::int32_t>::min()) return "INT32_MIN";
  return fmt::format("INT32_C({})", value);
}

std::string int32_rows(const std::vector<std::string>& values) {
  std::string out;
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k % 6 == 0) out += "   ";
    out += " " + values[k] + ",";
    if (k % 6 == 5 || k + 1 == values.size()) out += "\n";
  }
  return out;
}

std::string double_literal(const std::optional<double>& value) {
  return value ? c_double(*value) : "-1.0";
}

}  // namespace

decoder_files family_decoder(const family_file& f, std::string_view prefix,
                             std::string_view header_name, const timing_model& timing,
                             const span_variance_table& table,
                             const std::optional<turret_speed>& turret) {
  if (!is_c_identifier(prefix))
    throw input_error(fmt::format("invalid prefix '{}': expected a C identifier", prefix));
  if (f.beacons.size() > max_beacons)
    throw input_error(
        fmt::format("the decoder takes at most {} beacons, not {}", max_beacons, f.beacons.size()));
  std::string upper(prefix);
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  const std::vector<code> codes = f.codes();
  std::vector<std::string> first, count, ids, burst_lo, burst_hi, gap_lo, gap_hi;
  std::vector<std::string> per_beacon;
  std::size_t entries = 0;
  for (std::size_t k = 0; k < codes.size(); ++k) {
    const burst_profile p(codes[k]);
    const std::size_t m = p.has_gap() ? p.size() : 0;
    first.push_back(fmt::format("{}u", entries));
    count.push_back(fmt::format("{}u", m));
    ids.push_back(fmt::format("INT32_C({})", f.beacons[k].id));
    std::string line =
        fmt::format("beacon {} (index {}): {}; bursts", f.beacons[k].id, k, f.beacons[k].bits);
    for (std::size_t s = 0; s < m; ++s) {
      const rational b(p.burst[s]), g(p.gap[s]);
      burst_lo.push_back(int32_literal(ceil_of(b + timing.mark_excess - slack(timing, b))));
      burst_hi.push_back(int32_literal(rational(floor(b + timing.mark_excess + slack(timing, b)))));
      gap_lo.push_back(int32_literal(ceil_of(g - timing.mark_excess - slack(timing, g))));
      gap_hi.push_back(int32_literal(rational(floor(g - timing.mark_excess + slack(timing, g)))));
      line += fmt::format("{} {}/{}", s == 0 ? "" : ",", p.burst[s], p.gap[s]);
    }
    if (m == 0) line += " none: always ON, consistent only with one burst and no gap";
    per_beacon.push_back(line + " (burst/gap, ticks)");
    entries += m;
    if (entries > max_entries)
      throw input_error(
          fmt::format("the decoder's tables take at most {} bursts in all (16-bit targets); this "
                      "family has more",
                      max_entries));
  }
  if (burst_lo.empty())  // C99 has no empty arrays; no beacon reads this entry
    for (auto* v : {&burst_lo, &burst_hi, &gap_lo, &gap_hi}) v->push_back("INT32_C(0)");
  if (table.worst.size() != codes.size()) throw input_error("the span table is of another family");
  if (table.from > std::numeric_limits<std::int32_t>::max() ||
      table.from + static_cast<ticks>(table.cells) * table.step >
          std::numeric_limits<std::int32_t>::max() ||
      table.cells > max_entries / std::max<std::size_t>(1, codes.size()))
    throw input_error("the sigma^2 table does not fit int32_t spans and 16-bit tables");

  const std::string name(prefix);
  const std::string model = fmt::format(
      "tolerance {} ticks, relative {}, mark excess {} ticks{}", to_decimal(timing.tolerance),
      to_decimal(timing.relative), to_decimal(timing.mark_excess),
      timing.tolerance == 0 && timing.relative == 0 && timing.mark_excess == 0
          ? " (the ideal model: exact durations)"
          : "");
  std::vector<std::string> about{
      fmt::format("{}: the receiver's decoder of a beacon code family (C99).", header_name),
      fmt::format("Generated by {} {}; do not edit.", f.provenance.tool,
                  f.provenance.tool_version)};
  if (!f.provenance.source.empty()) about.push_back("Family: " + f.provenance.source);
  about.push_back(
      fmt::format("Timing: 1 tick = {} us; a 1 symbol lasts {} ticks, a 0 symbol {} ticks.",
                  to_decimal(f.timing.tick_us), f.timing.t1, f.timing.t0));
  about.push_back("Timing model: " + model + ".");
  about.insert(about.end(), per_beacon.begin(), per_beacon.end());
  about.push_back("");

  c_header h;
  h.comment(about);
  h.open_guard(upper + "_DECODER_H");
  h.code("#include <stdint.h>\n\n");
  h.define(upper + "_BEACON_COUNT", fmt::format("{}u", codes.size()));
  h.define(upper + "_DECODE_NONE", "0u      /* no beacon is consistent */");
  h.define(upper + "_DECODE_IDENTIFIED", "1u /* exactly one is, and a gap was seen */");
  h.define(upper + "_DECODE_AMBIGUOUS", "2u  /* several are, or no gap was seen */");
  h.code(fmt::format(
      "\n/* The beacon IDs of the family file, by index: {0}_beacon_id[index]. */\n"
      "extern const int32_t {0}_beacon_id[{1}_BEACON_COUNT];\n\n"
      "/* Whether beacon `index` is consistent with what a window showed: bursts[0..n-1]\n"
      " * (b_1 .. b_n) and gaps[0..n-2] (g_1 .. g_(n-1)), whole ticks, in the order seen.\n"
      " * b_1 and b_n may have been cut by the window (only upper bounds apply to them).\n"
      " * 1 or 0; 0 for n = 0, an index out of range or a duration < 1 tick. */\n"
      "uint8_t {0}_consistent(uint16_t index, const int32_t *bursts, const int32_t *gaps,\n"
      "                       uint16_t n);\n\n"
      "/* Decodes a window: {1}_DECODE_IDENTIFIED (and *index set, when index is not NULL)\n"
      " * when n >= 2 and exactly one beacon is consistent, {1}_DECODE_AMBIGUOUS when several\n"
      " * are, or one is but the window showed no gap (n = 1), {1}_DECODE_NONE when none\n"
      " * is. The library's decode, exactly. No allocation, no arithmetic on the\n"
      " * durations: comparisons with precomputed bounds. */\n"
      "uint8_t {0}_decode(const int32_t *bursts, const int32_t *gaps, uint16_t n,\n"
      "                   uint16_t *index);\n\n",
      name, upper));
  std::vector<std::string> sampling{
      "sigma_id^2 for a Kalman filter, by MEASURED span (whole ticks): span = b_1 + g_1 + ...",
      "+ b_n, first edge seen to last edge seen. The true window W is longer by the unseen",
      "parts of the gaps before b_1 and after b_n: span <= W < span + 2 G_max (G_max the",
      "beacon's longest gap), and sigma_id^2(W) changes piece within a gap's width of W, so",
      "the span cannot stand for W (docs/design.md section 4). Each entry is the WORST",
      "sigma_id^2(W) over every W a span of its cell can come from: cell k holds spans",
      fmt::format("[{0} + k*{1}, {0} + (k+1)*{1}) ticks, k < {2}, and the maximum of the exact",
                  table.from, table.step, table.cells),
      "curve (compute_identification_curve) over W in [cell start, cell end + 2 G_max], as",
      "the nearest double. -1.0: no such window identifies the beacon, or the span is",
      "outside the table."};
  h.comment(sampling);
  h.define(upper + "_SPAN_FROM", fmt::format("INT32_C({})", table.from));
  h.define(upper + "_SPAN_STEP", fmt::format("INT32_C({})", table.step));
  h.define(upper + "_SPAN_CELLS", fmt::format("{}u", table.cells));
  h.code(fmt::format("double {}_sigma2_ticks2(uint16_t index, int32_t span);\n", name));
  if (turret)
    h.code(fmt::format(
        "/* The same in deg^2, at a turret revolution of {} us ({} rev/s). */\n"
        "double {}_sigma2_deg2(uint16_t index, int32_t span);\n",
        to_decimal(turret->period_us), to_decimal(turret->revolutions_per_second()), name));
  else
    h.comment({"No deg^2 lookup: export without a turret speed (give --turret-rps)."});
  decoder_files out;
  out.header = h.finish();

  std::string s;
  s += fmt::format("/* The decoder declared in {}: generated by {} {}; do not edit. */\n",
                   header_name, f.provenance.tool, f.provenance.tool_version);
  s += fmt::format("#include \"{}\"\n\n", header_name);
  s += fmt::format(
      "/* Beacon `index` has count[index] bursts, entries first[index] .. of the bound tables;\n"
      " * burst k is followed by gap k, cyclically. count 0: a code without a gap. */\n"
      "static const uint16_t {0}_first[{1}_BEACON_COUNT] = {{\n{2}}};\n"
      "static const uint16_t {0}_count[{1}_BEACON_COUNT] = {{\n{3}}};\n"
      "const int32_t {0}_beacon_id[{1}_BEACON_COUNT] = {{\n{4}}};\n\n"
      "/* Bounds in whole ticks: a burst b fits B when lo <= b <= hi (b_1, b_n: b <= hi),\n"
      " * a gap g fits G when lo <= g <= hi. */\n"
      "static const int32_t {0}_burst_lo[{5}] = {{\n{6}}};\n"
      "static const int32_t {0}_burst_hi[{5}] = {{\n{7}}};\n"
      "static const int32_t {0}_gap_lo[{5}] = {{\n{8}}};\n"
      "static const int32_t {0}_gap_hi[{5}] = {{\n{9}}};\n\n",
      name, upper, int32_rows(first), int32_rows(count), int32_rows(ids), burst_lo.size(),
      int32_rows(burst_lo), int32_rows(burst_hi), int32_rows(gap_lo), int32_rows(gap_hi));
  s += fmt::format(
      "uint8_t {0}_consistent(uint16_t index, const int32_t *bursts, const int32_t *gaps,\n"
      "                       uint16_t n)\n"
      "{{\n"
      "  uint16_t m, base, k, t, at;\n"
      "  if (index >= {1}_BEACON_COUNT || n == 0u) return 0u;\n"
      "  for (t = 0u; t < n; ++t)\n"
      "    if (bursts[t] < 1 || (t + 1u < n && gaps[t] < 1)) return 0u;\n"
      "  m = {0}_count[index];\n"
      "  if (m == 0u) return (uint8_t)(n == 1u ? 1u : 0u);\n"
      "  base = {0}_first[index];\n"
      "  for (k = 0u; k < m; ++k) {{\n"
      "    if (bursts[0] > {0}_burst_hi[base + k]) continue;\n"
      "    at = k;\n"
      "    for (t = 0u; t + 1u < n; ++t) {{\n"
      "      if (gaps[t] < {0}_gap_lo[base + at] || gaps[t] > {0}_gap_hi[base + at]) break;\n"
      "      at = (uint16_t)(at + 1u == m ? 0u : at + 1u);\n"
      "      if (bursts[t + 1u] > {0}_burst_hi[base + at]) break;\n"
      "      if (t + 2u < n && bursts[t + 1u] < {0}_burst_lo[base + at]) break;\n"
      "    }}\n"
      "    if (t + 1u >= n) return 1u;\n"
      "  }}\n"
      "  return 0u;\n"
      "}}\n\n"
      "uint8_t {0}_decode(const int32_t *bursts, const int32_t *gaps, uint16_t n,\n"
      "                   uint16_t *index)\n"
      "{{\n"
      "  uint16_t j, found = 0u, which = 0u;\n"
      "  for (j = 0u; j < {1}_BEACON_COUNT; ++j)\n"
      "    if ({0}_consistent(j, bursts, gaps, n)) {{\n"
      "      if (found == 0u) which = j;\n"
      "      ++found;\n"
      "    }}\n"
      "  if (found == 0u) return {1}_DECODE_NONE;\n"
      "  if (found == 1u && n >= 2u) {{\n"
      "    if (index) *index = which;\n"
      "    return {1}_DECODE_IDENTIFIED;\n"
      "  }}\n"
      "  return {1}_DECODE_AMBIGUOUS;\n"
      "}}\n\n",
      name, upper);
  auto sigma_table = [&](std::string_view what, const std::optional<rational>& per_tick2) {
    std::string t =
        fmt::format("static const double {}_sigma2_{}_table[{}_BEACON_COUNT][{}] = {{\n", name,
                    what, upper, table.cells);
    for (std::size_t i = 0; i < codes.size(); ++i) {
      t += fmt::format("  {{ /* beacon {} */\n", f.beacons[i].id);
      for (std::size_t k = 0; k < table.cells; ++k) {
        if (k % 4 == 0) t += "   ";
        std::optional<double> v = table.worst[i][k];
        if (v && per_tick2) v = *v * to_double(*per_tick2);
        t += " " + double_literal(v) + ",";
        if (k % 4 == 3 || k + 1 == table.cells) t += "\n";
      }
      t += "  },\n";
    }
    t += "};\n\n";
    t += fmt::format(
        "double {0}_sigma2_{1}(uint16_t index, int32_t span)\n"
        "{{\n"
        "  int32_t cell;\n"
        "  if (index >= {2}_BEACON_COUNT || span < {2}_SPAN_FROM) return -1.0;\n"
        "  cell = (span - {2}_SPAN_FROM) / {2}_SPAN_STEP;\n"
        "  if (cell >= (int32_t){2}_SPAN_CELLS) return -1.0;\n"
        "  return {0}_sigma2_{1}_table[index][cell];\n"
        "}}\n",
        name, what, upper);
    return t;
  };
  s += sigma_table("ticks2", std::nullopt);
  if (turret) {
    const rational per_tick = unit_system(f.timing, turret).degrees_per_tick();
    s += "\n/* deg^2 = ticks^2 * (360 tick_us / turret period us)^2, as doubles. */\n";
    s += sigma_table("deg2", per_tick * per_tick);
  }
  out.source = std::move(s);
  return out;
}

}  // namespace beams::output
