// Search and verify results as text, JSON, CSV, Markdown and a C header.
#include "output/search_output.hpp"

#include <fmt/format.h>

#include <cmath>

#include "beams/analysis.hpp"
#include "beams/family_file.hpp"
#include "beams/search/identified.hpp"
#include "output/c_header.hpp"
#include "output/flag_names.hpp"
#include "output/text.hpp"
#include "output/units_output.hpp"

namespace beams::output {

using namespace beams::search;

namespace {

/// sigma in microseconds for a variance in ticks^2 (for reading only).
double sigma_us(const exact_real& variance, const rational& tick_us) {
  return std::sqrt(std::max(0.0, approx(variance))) * approx(tick_us);
}

/// The physical units of scores: ticks^2 times (us per tick)^2, and times (deg per tick)^2
/// when the turret speed is known.
struct score_units {
  rational us2;
  std::optional<rational> deg2;
  std::optional<rational> deg2_fast;  ///< at the fast end of a speed range
  rational tick_us;
};

score_units units_of(const receiver_limits& limits, const std::optional<turret_speed>& turret,
                     const std::optional<turret_speed>& fast = std::nullopt) {
  score_units u{limits.tick_us * limits.tick_us, std::nullopt, std::nullopt, limits.tick_us};
  auto deg2 = [&](const turret_speed& t) {
    const rational deg = unit_system(symbol_timing{limits.tick_us}, t).degrees_per_tick();
    return rational(deg * deg);
  };
  if (turret) u.deg2 = deg2(*turret);
  if (fast) u.deg2_fast = deg2(*fast);
  return u;
}

/// A variance in ticks^2 in the result's display unit: deg^2 with a turret (at the fast end
/// of a speed range, where it is largest), else us^2.
double display_variance(const exact_real& v, const score_units& u) {
  return approx(v) * approx(u.deg2_fast ? *u.deg2_fast : u.deg2 ? *u.deg2 : u.us2);
}
const char* display_unit(const score_units& u) {
  return u.deg2 ? "deg^2" : "us^2";
}

/// {"ticks2": ..., "us2": ..., "deg2": ...} with floats beside (exact: "p/q" or surd).
json physical_json(const exact_real& v, const score_units& u) {
  json out = json::make_object();
  out.set("ticks2", exact(v)).set("ticks2_approx", approx(v));
  const exact_real us2 = v * exact_real(u.us2);
  out.set("us2", exact(us2)).set("us2_approx", approx(us2));
  if (u.deg2) {
    const exact_real deg2 = v * exact_real(*u.deg2);
    out.set("deg2", exact(deg2)).set("deg2_approx", approx(deg2));
  }
  return out;
}

/// A family's W_id in ticks, or "never" (some code is never identified against another).
std::string w_id_text(const family& f) {
  return f.identification_window ? to_string(*f.identification_window) : "never";
}

/// A timing margin in us ("-" when identification is not required, "inf" when no
/// tolerance breaks it; a trailing "-" when the margin itself is not attained).
std::string margin_text(const std::optional<timing_margin>& m, const rational& tick_us) {
  if (!m) return "-";
  if (!m->tolerance) return "inf";
  return fmt::format("{:.4g}{}", to_double(*m->tolerance * tick_us), m->attained ? "" : "-");
}

json margin_json(const std::optional<timing_margin>& m, const rational& tick_us) {
  if (!m) return json(nullptr);
  return json::make_object()
      .set("tolerance_ticks", m->tolerance ? exact(*m->tolerance) : json(nullptr))
      .set("tolerance_us", m->tolerance ? exact(*m->tolerance * tick_us) : json(nullptr))
      .set("tolerance_us_approx",
           m->tolerance ? json(approx(*m->tolerance * tick_us)) : json(nullptr))
      .set("attained", m->attained);
}

std::string readable(const rational& v) {
  return exact_text(v);
}
std::string readable(const exact_real& v) {
  return exact_text(v);
}

/// A decimal when the value has one ("100000"), else the exact "p/q".
std::string decimal_or_exact(const rational& v) {
  const big_int d = boost::multiprecision::denominator(v);
  big_int rest = d;
  while (rest % 2 == 0) rest /= 2;
  while (rest % 5 == 0) rest /= 5;
  return rest == 1 ? decimal_text(v) : exact(v);
}

std::string limits_range(const us_range& r) {
  return range_text(r.min, r.max);
}

std::string bits_range(int lo, int hi) {
  return output::bits_range(lo, hi, max_length);
}

std::string mask_text(std::uint64_t bits) {
  return fmt::format("0x{:X}", bits);
}

std::string max_zero_run_text(const std::optional<int>& bits) {
  return bits ? std::to_string(*bits) : "none";
}

rational code_bound(const scored_code& c, symbol_ticks durations) {
  return variance_bound(to_code(c.bits, c.length, durations));
}

/// The tie count as shown: exact, or ">=k" when only k families were seen (1 shown, >= k tied).
std::string ties_text(const family& f) {
  return f.ties_exact ? f.ties.str() : ">=" + f.ties.str();
}

std::vector<std::string> code_bits(const family& f) {
  std::vector<std::string> out;
  for (const scored_code& c : f.codes) out.push_back(to_bits(c.bits, c.length));
  return out;
}
std::vector<std::string> code_masks(const family& f) {
  std::vector<std::string> out;
  for (const scored_code& c : f.codes) out.push_back(mask_text(c.bits));
  return out;
}

json family_json(const family& f, int rank, symbol_ticks durations, const rational& tick_us,
                 const score_units& units) {
  json out = json::make_object();
  if (rank > 0) out.set("rank", rank);
  out.set("length", f.length).set("ties", json::raw_number(f.ties.str()));
  out.set("ties_exact", f.ties_exact);
  out.set("worst", exact(f.worst)).set("worst_approx", approx(f.worst));
  out.set("mean", exact(f.mean)).set("mean_approx", approx(f.mean));
  out.set("worst_sigma_us_approx", sigma_us(f.worst, tick_us));
  out.set("worst_units", physical_json(f.worst, units))
      .set("mean_units", physical_json(exact_real(f.mean), units));
  if (units.deg2_fast) {  // a speed range: deg^2 at its fast end too (the larger)
    score_units fast = units;
    fast.deg2 = units.deg2_fast;
    out.set("worst_units_fast", physical_json(f.worst, fast))
        .set("mean_units_fast", physical_json(exact_real(f.mean), fast));
  }
  out.set("w_id_ticks", f.identification_window ? exact(*f.identification_window) : json(nullptr));
  out.set("margin", margin_json(f.margin, tick_us));
  json codes = json::make_array(), masks = json::make_array(), per_code = json::make_array();
  for (const scored_code& c : f.codes) {
    codes.push(to_bits(c.bits, c.length));
    masks.push(mask_text(c.bits));
    const rational bound = code_bound(c, durations);
    per_code.push(json::make_object()
                      .set("bits", to_bits(c.bits, c.length))
                      .set("weight", c.weight())
                      .set("worst", exact(c.worst))
                      .set("mean", exact(c.mean))
                      .set("bound", exact(bound))
                      .set("worst_approx", approx(c.worst))
                      .set("mean_approx", approx(c.mean))
                      .set("bound_approx", approx(bound)));
  }
  out.set("codes", std::move(codes))
      .set("masks", std::move(masks))
      .set("code_scores", std::move(per_code));
  return out;
}

/// The tie count where it says something: "" for a family alone in its class (or one seen
/// alone: ">=1" says nothing), "k" for k exactly, ">=k" for at least k seen.
std::string ties_cell(const family& f) {
  if (f.ties <= 1) return "";
  return ties_text(f);
}

/// Codes for reading: a periodic code as its repeat ("(0111)^6").
std::string codes_text(const family& f) {
  std::vector<std::string> out;
  for (const std::string& bits : code_bits(f)) out.push_back(repeat_text(bits));
  return join(out, " ");
}

/// The family table of search_text: decimals first; exact values in columns of their own
/// with --exact; ties only where they say something; columns as wide as their cells.
std::string family_table(const std::vector<family>& families, bool ranked, const score_units& u,
                         const text_style& style) {
  std::vector<text_column> columns;
  if (ranked) columns.push_back({"rank"});
  columns.push_back({"length"});
  columns.push_back({"worst ticks^2"});
  columns.push_back({"mean ticks^2"});
  columns.push_back({fmt::format("worst {}", display_unit(u))});
  columns.push_back({fmt::format("mean {}", display_unit(u))});
  columns.push_back({"W_id"});
  columns.push_back({"margin us", true, true});
  columns.push_back({"ties", true, true});
  if (style.exact) {
    columns.push_back({"worst (exact ticks^2)", false});
    columns.push_back({"mean (exact ticks^2)", false});
  }
  columns.push_back({"codes", false});
  std::vector<std::vector<std::string>> rows;
  int rank = 0;
  for (const family& f : families) {
    std::vector<std::string> row;
    if (ranked) row.push_back(std::to_string(++rank));
    row.push_back(std::to_string(f.length));
    row.push_back(rounded(approx(f.worst), 6));
    row.push_back(rounded(approx(f.mean), 6));
    row.push_back(rounded(display_variance(f.worst, u), 5));
    row.push_back(rounded(display_variance(exact_real(f.mean), u), 5));
    row.push_back(w_id_text(f));
    row.push_back(f.margin ? margin_text(f.margin, u.tick_us) : "");
    row.push_back(ties_cell(f));
    if (style.exact) {
      row.push_back(exact(f.worst));
      row.push_back(exact(f.mean));
    }
    row.push_back(codes_text(f));
    rows.push_back(std::move(row));
  }
  return text_table(std::move(columns), std::move(rows));
}

std::string md_row(const family& f, const std::string& first, const score_units& u) {
  return fmt::format("| {}{} | {} | {} | {:.5g} | {:.5g} | {} | {} | {} | {} |\n", first, f.length,
                     readable(f.worst), readable(f.mean), display_variance(f.worst, u),
                     display_variance(exact_real(f.mean), u), w_id_text(f),
                     margin_text(f.margin, u.tick_us), ties_text(f), join(code_bits(f), " "));
}

std::string md_header(const std::string& first, const score_units& u) {
  return fmt::format(
      "| {}length | worst sigma^2 (ticks^2) | mean sigma^2 (ticks^2) | worst ({}) | mean ({}) | "
      "W_id (ticks) | margin (us) | ties | codes |\n|{}---|---|---|---|---|---|---|---|---|\n",
      first, display_unit(u), display_unit(u), first.empty() ? "" : "---|");
}

}  // namespace

json limits_json(const receiver_limits& limits, const run_limits& runs) {
  auto bits = [](int hi) { return hi >= max_length ? json(nullptr) : json(hi); };
  return json::make_object()
      .set("t1_us", decimal_text(limits.t1_us))
      .set("t0_us", decimal_text(limits.t0_us))
      .set("tick_us", decimal_text(limits.tick_us))
      .set("burst_us", limits_range(limits.burst_us))
      .set("gap_us", limits_range(limits.gap_us))
      .set("max_zero_run", limits.max_zero_run ? json(*limits.max_zero_run) : json(nullptr))
      .set("on_run_bits", json::make_array().push(runs.min_on).push(bits(runs.max_on)))
      .set("off_run_bits", json::make_array().push(runs.min_off).push(bits(runs.max_off)));
}

std::vector<std::pair<std::string, std::string>> search_parameters(const search_result& r) {
  const search_settings& s = r.settings;
  const receiver_limits& l = s.limits;
  std::vector<std::pair<std::string, std::string>> p;
  p.emplace_back("ncodes", std::to_string(s.query.ncodes));
  p.emplace_back(
      "lengths",
      fmt::format("{}..{}{}", r.lengths.from, r.lengths.to,
                  s.lengths ? std::string()
                  : s.identify_from
                      ? fmt::format(" (default: shortest length with ncodes candidates to the "
                                    "last with at most {} codes identified alone)",
                                    search::max_default_vertices)
                      : std::string(" (default: shortest length with ncodes candidates to 2N+2)")));
  p.emplace_back("t1_us", decimal_text(l.t1_us));
  p.emplace_back("t0_us", decimal_text(l.t0_us));
  p.emplace_back("tick_us", decimal_text(l.tick_us));
  p.emplace_back("t1_ticks", std::to_string(r.durations.t1));
  p.emplace_back("t0_ticks", std::to_string(r.durations.t0));
  p.emplace_back("burst_us", limits_range(l.burst_us));
  p.emplace_back("gap_us", limits_range(l.gap_us));
  p.emplace_back("max_zero_run", max_zero_run_text(l.max_zero_run));
  p.emplace_back("on_runs", bits_range(r.runs.min_on, r.runs.max_on));
  p.emplace_back("off_runs", bits_range(r.runs.min_off, r.runs.max_off));
  p.emplace_back("constant_weight", s.query.constant_weight ? "yes" : "no");
  p.emplace_back("min_distance", std::to_string(s.query.min_distance));
  p.emplace_back("top", std::to_string(s.query.top));
  p.emplace_back("window_range",
                 s.window ? fmt::format("{}:{} ticks", exact(s.window->from), exact(s.window->to))
                          : "one period of W above each code's longest gap");
  p.emplace_back("identify_from", s.identify_from
                                     ? fmt::format("{} ticks", exact(*s.identify_from))
                                     : std::string("none (no identification constraint)"));
  p.emplace_back("turret_period_us",
                 s.turret ? decimal_or_exact(s.turret->period_us) : std::string("none"));
  if (s.turret_fast)
    p.emplace_back("turret_fast_period_us",
                   fmt::format("{} (a speed range: degrees at the range's narrow end and deg^2 at "
                               "this end, the larger)",
                               decimal_or_exact(s.turret_fast->period_us)));
  p.emplace_back("timing", timing_model_text(s.timing, l.tick_us));
  if (s.min_margin)
    p.emplace_back("min_margin_us", decimal_or_exact(*s.min_margin * l.tick_us));
  p.emplace_back("margin", s.identify_from
                               ? "the largest --tolerance-us at which every code is still "
                                 "identified from identify_from, us ('-' after it: not at it)"
                               : "none (no identification constraint)");
  p.emplace_back("units", s.turret ? "sigma^2 in ticks^2, us^2 and deg^2 beside"
                                   : "sigma^2 in ticks^2, us^2 beside");
  p.emplace_back("ranking", "by (worst, mean, length)");
  p.emplace_back("pareto_front",
                 s.front == front_axis::margin
                     ? "over (worst, mean, margin): the larger margin is better"
                     : "over (worst, mean, W_id): the narrower W_id is better");
  p.emplace_back("tie_break", tie_break_rule);
  p.emplace_back("periodic_necklaces", "included (each is a distinct necklace)");
  p.emplace_back("repeated_families",
                 s.include_repeats ? "ranked (--include-repeats)"
                                   : "not ranked: a family of codes r^k whose root family is at a "
                                     "searched length is the same signals; the root ranks");
  return p;
}

/// The operating-range flags that reproduce a run: --window-range and --identify-from (or
/// --no-identify under a range); empty without either.
std::string range_flags(const std::optional<window_option>& window,
                        const std::optional<rational>& identify_from) {
  std::string out;
  if (window) out += fmt::format(" --window-range {}:{}", exact(window->from), exact(window->to));
  if (identify_from)
    out += fmt::format(" --identify-from {}", exact(*identify_from));
  else if (window)
    out += " --no-identify";
  return out;
}

/// The timing-model flags that reproduce a run (none for the exact receiver), and
/// --min-margin-us when a margin was required.
std::string timing_flags(const timing_model& timing, const std::optional<rational>& min_margin,
                         const rational& tick_us) {
  std::string out;
  if (!timing.ideal())
    out += fmt::format(" --tolerance-us {} --tolerance-rel {} --mark-excess-us {}",
                       decimal_or_exact(timing.tolerance * tick_us),
                       decimal_or_exact(timing.relative),
                       decimal_or_exact(timing.mark_excess * tick_us));
  if (min_margin)
    out += fmt::format(" --min-margin-us {}", decimal_or_exact(*min_margin * tick_us));
  return out;
}

/// The speed flags: one period, or a range A:B from the fast end to the slow one.
std::string turret_flags(const std::optional<turret_speed>& slow,
                         const std::optional<turret_speed>& fast) {
  if (!slow) return "";
  if (!fast) return fmt::format(" --turret-period-us {}", decimal_or_exact(slow->period_us));
  return fmt::format(" --turret-period-us {}:{}", decimal_or_exact(fast->period_us),
                     decimal_or_exact(slow->period_us));
}

std::string search_command_line(const search_result& r) {
  const search_settings& s = r.settings;
  const receiver_limits& l = s.limits;
  std::string cmd = fmt::format("beams-design search --ncodes {} --length-range {}:{}",
                                s.query.ncodes, r.lengths.from, r.lengths.to);
  cmd += fmt::format(" --t1-us {} --t0-us {} --tick-us {}", decimal_text(l.t1_us),
                     decimal_text(l.t0_us), decimal_text(l.tick_us));
  cmd += fmt::format(" --burst-us {} --gap-us {} --max-zero-run {}", limits_range(l.burst_us),
                     limits_range(l.gap_us), max_zero_run_text(l.max_zero_run));
  if (s.query.constant_weight) cmd += " --constant-weight";
  if (s.query.min_distance > 0) cmd += fmt::format(" --min-distance {}", s.query.min_distance);
  cmd += range_flags(s.window, s.identify_from) + turret_flags(s.turret, s.turret_fast);
  cmd += timing_flags(s.timing, s.min_margin, l.tick_us);
  if (s.include_repeats) cmd += " --include-repeats";
  cmd += fmt::format(" --top {}", s.query.top);
  return cmd;
}

/// "2777 ticks (277.7 us, 1 deg)": a width with its physical values, for reading.
/// A window width in ticks, with us (and degrees given a turret) beside.
std::string width_text(const rational& w, const rational& tick_us,
                       const std::optional<turret_speed>& turret) {
  const unit_system u(symbol_timing{tick_us}, turret);
  std::string out = fmt::format("{} ticks ({:.6g} us", exact(w), approx(u.us_from_ticks(w)));
  if (u.has_degrees()) out += fmt::format(", {:.6g} deg", approx(u.degrees_from_ticks(w)));
  return out + ")";
}

/// The front's third axis as the outputs name it.
std::string front_axis_text(front_axis axis) {
  return axis == front_axis::margin ? "margin" : "W_id";
}

/// Why the front is incomplete and how far it is exact, in words.
std::string front_incomplete_text(const search_result& r) {
  if (r.settings.front == front_axis::margin)
    return r.front_explored_to > 0
               ? fmt::format("incomplete: exact for margins up to {:.4g} us; families with a "
                             "larger margin were not all searched (the budget of {} pairs, {} "
                             "nodes, or a stop)",
                             approx(r.front_explored_to * r.settings.limits.tick_us),
                             max_front_pairs, max_front_nodes)
               : "incomplete: the search stopped early";
  return r.front_explored_to > 0
             ? fmt::format("incomplete: W_id explored down to {} ticks; the budget of the "
                           "threshold passes ({} pairs, {} nodes) ran out below",
                           exact(r.front_explored_to), max_front_pairs, max_front_nodes)
             : "incomplete: the search stopped early";
}

/// What the front leaves out at the lengths pruned to the ranks (family_query::
/// full_graph_vertices), in words; empty when none was.
std::string front_pruned_text(const search_result& r) {
  const family_ranking::pruned_pools& p = r.families.front_pruned;
  if (p.lengths.empty() || !p.above) return {};
  std::vector<std::string> lengths;
  for (int l : p.lengths) lengths.push_back(std::to_string(l));
  return fmt::format(
      "it leaves out the families of length{} {} with worst above {:.6g} ticks^2 (rank {}'s over the other lengths): "
      "those lengths have more than {} codes, and their graphs hold only the codes that can "
      "enter a rank",
      lengths.size() > 1 ? "s" : "", join(lengths, ", "), approx(*p.above),
      r.families.ranked.size(), p.codes_over);
}

std::string search_text(const search_result& r, const text_style& style) {
  const search_settings& s = r.settings;
  const score_units units = units_of(s.limits, s.turret, s.turret_fast);
  std::string out = fmt::format(
      "search: families of {} code{}, lengths {}..{}{}{}\n", s.query.ncodes,
      s.query.ncodes == 1 ? "" : "s", r.lengths.from, r.lengths.to,
      s.query.constant_weight ? ", constant weight" : "",
      s.query.min_distance > 1 ? fmt::format(", cyclic distance >= {}", s.query.min_distance) : "");
  out += fmt::format("symbols: 1 = {} us ({} ticks), 0 = {} us ({} ticks), tick {} us{}\n",
                     decimal_text(s.limits.t1_us), r.durations.t1, decimal_text(s.limits.t0_us),
                     r.durations.t0, decimal_text(s.limits.tick_us),
                     !s.turret ? ""
                     : s.turret_fast
                         ? fmt::format(", turret {}..{} rev/s (degrees at the range's narrow end "
                                       "at the fast speed, at its wide end at the slow one; deg^2 "
                                       "columns at the fast speed, the larger)",
                                       float_text(s.turret->revolutions_per_second()),
                                       float_text(s.turret_fast->revolutions_per_second()))
                         : fmt::format(", turret {} rev/s",
                                       float_text(s.turret->revolutions_per_second())));
  out += fmt::format("timing: {}{}\n", timing_model_text(s.timing, s.limits.tick_us),
                     s.min_margin ? fmt::format("; a margin of at least {} us required",
                                                decimal_text(*s.min_margin * s.limits.tick_us))
                                  : "");
  // The narrow end of a speed range's windows is decided by the fast speed.
  const std::optional<turret_speed>& narrow_speed = s.turret_fast ? s.turret_fast : s.turret;
  out +=
      fmt::format("limits: ON runs {} (bursts {} us), OFF runs {} (gaps {} us, max zero run {})\n",
                  bits_range(r.runs.min_on, r.runs.max_on), limits_range(s.limits.burst_us),
                  bits_range(r.runs.min_off, r.runs.max_off), limits_range(s.limits.gap_us),
                  max_zero_run_text(s.limits.max_zero_run));
  out += fmt::format("scores: exact sigma^2 in ticks^2 over {}; {} beside\n",
                     s.window ? fmt::format("W from {} to {}",
                                            width_text(s.window->from, s.limits.tick_us, narrow_speed),
                                            width_text(s.window->to, s.limits.tick_us, s.turret))
                              : "one period of W above each code's longest gap",
                     display_unit(units));
  out += s.identify_from
             ? fmt::format("identification: every code identified from {} on (W_id <= it){}\n",
                           width_text(*s.identify_from, s.limits.tick_us, narrow_speed),
                           s.window ? "; so on the whole range sigma^2_id = sigma^2, the variance "
                                      "of the measurements kept"
                                    : "")
             : "identification: not required; W_id: each family's own, in ticks\n";
  std::vector<std::string> counts;
  for (const length_summary& l : r.per_length) {
    std::string text = fmt::format("{}:{}", l.length, l.candidates);
    if (!l.searched)
      text += "*";
    else if (s.identify_from)
      text += fmt::format(" ({} identified)", l.identified);
    if (l.searched && l.scored < l.candidates) text += fmt::format(" (scored {})", l.scored);
    counts.push_back(text);
  }
  bool skipped = false;
  for (const length_summary& l : r.per_length) skipped = skipped || !l.searched;
  out += fmt::format(
      "candidates per length: {}{}\n", join(counts, " "),
      skipped ? fmt::format("   (* fewer than {} usable: not searched)", s.query.ncodes) : "");
  if (r.partial) out += fmt::format("PARTIAL RESULT: {}\n", r.partial_reason);
  if (!s.include_repeats)
    out += "repeats: a family whose codes all repeat those of a family at a searched length "
           "(r^k) is the same signals: its root ranks, it does not (--include-repeats ranks "
           "it)\n";
  out += "\n" + family_table(r.families.ranked, true, units, style);
  if (r.families.ranked.empty()) out += "      (no family found before the stop)\n";
  out += fmt::format("ties: {}\n", tie_break_rule);
  bool seen_only = false;
  for (const family& f : r.families.ranked) seen_only = seen_only || (!f.ties_exact && f.ties > 1);
  for (const family& f : r.families.pareto) seen_only = seen_only || (!f.ties_exact && f.ties > 1);
  if (seen_only)
    out +=
        "ties >=k: 1 shown, at least k tied (the families the search saw; --count-ties counts "
        "them exactly)\n";
  if (r.partial && r.ranks_proven())
    out += fmt::format(
        "optimality: the ranks are proven (the branch and bound finished ranking, {} nodes); "
        "the Pareto front below is incomplete\n",
        r.families.nodes);
  else if (r.partial && r.scored_all && r.families.worst_bound && !r.families.ranked.empty())
    out += fmt::format(
        "optimality: NOT proven optimal; every family not yet ranked has worst >= {}: the gap to "
        "rank 1 is at most {} ticks^2 ({} of its worst)\n",
        text_number(*r.families.worst_bound, style),
        float_text(approx(r.families.ranked.front().worst) - approx(*r.families.worst_bound)),
        fmt::format("{:.3g}%", 100 * (1 - approx(*r.families.worst_bound) /
                                              approx(r.families.ranked.front().worst))));
  else if (r.partial)
    out += "optimality: NOT proven optimal (the search stopped early)\n";
  else if (s.query.pairwise() || s.identify_from)
    out += fmt::format(
        "optimality: proven: the branch and bound over every clique of the compatibility graph "
        "finished ({} nodes)\n",
        r.families.nodes);
  else
    out += "optimality: proven: every family is ranked (exhaustive, exact)\n";
  out += fmt::format(
      "proof reach: {} lengths {}..{} only; nothing is claimed for longer codes (the lengths "
      "stop there: {}; no bound on a longer family's worst is derived)\n",
      r.ranks_proven() ? "covers" : "would cover (once finished)", r.lengths.from, r.lengths.to,
      with_flags(r.reach_reason));
  out += fmt::format("\nPareto front over (worst, mean, {}), length a column (ties not counted):\n",
                     front_axis_text(s.front));
  if (!r.front_complete) out += fmt::format("({})\n", front_incomplete_text(r));
  if (const std::string pruned = front_pruned_text(r); !pruned.empty())
    out += fmt::format("(pruned: {})\n", pruned);
  out += family_table(r.families.pareto, false, units, style);
  return out;
}

json search_json(const search_result& r) {
  json params = json::make_object();
  for (auto& [k, v] : search_parameters(r)) params.set(k, v);
  params.set("command", search_command_line(r));
  json counts = json::make_array();
  for (const length_summary& l : r.per_length)
    counts.push(json::make_object()
                    .set("length", l.length)
                    .set("count", l.candidates)
                    .set("scored", l.scored)
                    .set("searched", l.searched));
  json ranked = json::make_array(), pareto = json::make_array();
  int rank = 0;
  const score_units units = units_of(r.settings.limits, r.settings.turret, r.settings.turret_fast);
  for (const family& f : r.families.ranked)
    ranked.push(family_json(f, ++rank, r.durations, r.settings.limits.tick_us, units));
  for (const family& f : r.families.pareto)
    pareto.push(family_json(f, 0, r.durations, r.settings.limits.tick_us, units));
  json out = json::make_object();
  out.set("parameters", std::move(params)).set("candidates", std::move(counts));
  out.set("tie_break", tie_break_rule);
  out.set("ranked", std::move(ranked)).set("pareto", std::move(pareto));
  const bool margin_axis = r.settings.front == front_axis::margin;
  out.set("pareto_axes",
          json::make_array().push("worst").push("mean").push(margin_axis ? "margin" : "w_id"));
  out.set("pareto_complete", r.front_complete);
  if (!r.front_complete)
    out.set(margin_axis ? "pareto_margin_exact_to_ticks" : "pareto_w_id_explored_to",
            exact(r.front_explored_to))
        .set("pareto_incomplete_reason", front_incomplete_text(r));
  if (const family_ranking::pruned_pools& p = r.families.front_pruned;
      !p.lengths.empty() && p.above) {
    json lengths = json::make_array();
    for (int l : p.lengths) lengths.push(l);
    out.set("pareto_pruned_lengths", std::move(lengths))
        .set("pareto_pruned_above", exact(*p.above))
        .set("pareto_pruned_reason", front_pruned_text(r));
  }
  out.set("partial", r.partial);
  if (r.partial) out.set("partial_reason", r.partial_reason);
  out.set("proven_optimal", r.ranks_proven());
  out.set("proof_lengths", json::make_array().push(r.lengths.from).push(r.lengths.to));
  out.set("proof_lengths_stop", with_flags(r.reach_reason));
  if (!r.ranks_proven() && r.scored_all && r.families.worst_bound)
    out.set("worst_lower_bound", exact(*r.families.worst_bound))
        .set("worst_lower_bound_approx", approx(*r.families.worst_bound));
  out.set("search_nodes", json::raw_number(std::to_string(r.families.nodes)));
  return out;
}

std::string search_csv(const search_result& r) {
  std::string out;
  for (auto& [k, v] : search_parameters(r)) out += fmt::format("# {}: {}\n", k, v);
  out += fmt::format("# command: {}\n", search_command_line(r));
  if (r.partial) out += fmt::format("# partial: {}\n", r.partial_reason);
  out +=
      "table,rank,length,ties,worst,worst_approx,mean,mean_approx,worst_sigma_us_approx,codes,"
      "masks,w_id_ticks,worst_us2_approx,mean_us2_approx,worst_deg2_approx,mean_deg2_approx,"
      "margin_us,margin_attained,worst_deg2_fast_approx\n";
  const score_units units = units_of(r.settings.limits, r.settings.turret, r.settings.turret_fast);
  auto scaled = [](const exact_real& v, const std::optional<rational>& unit2) {
    return unit2 ? fmt::format("{:.9g}", approx(v) * approx(*unit2)) : std::string();
  };
  auto row = [&](const char* table, int rank, const family& f) {
    const exact_real mean(f.mean);
    // The margin: exact us, "inf" when unbounded, empty without identification.
    const std::string margin =
        !f.margin ? "" : f.margin->tolerance ? exact(*f.margin->tolerance * r.settings.limits.tick_us) : "inf";
    out += fmt::format("{},{},{},{},{},{:.17g},{},{:.17g},{:.6g},{},{},{},{},{},{},{},{},{},{}\n", table,
                       rank, f.length, ties_text(f), exact(f.worst), approx(f.worst),
                       exact(f.mean), approx(f.mean), sigma_us(f.worst, r.settings.limits.tick_us),
                       join(code_bits(f), " "), join(code_masks(f), " "),
                       f.identification_window ? exact(*f.identification_window) : "",
                       scaled(f.worst, units.us2), scaled(mean, units.us2),
                       scaled(f.worst, units.deg2), scaled(mean, units.deg2), margin,
                       f.margin ? (f.margin->attained ? "yes" : "no") : "",
                       scaled(f.worst, units.deg2_fast));
  };
  int rank = 0;
  for (const family& f : r.families.ranked) row("ranked", ++rank, f);
  for (const family& f : r.families.pareto) row("pareto", 0, f);
  return out;
}

std::string search_markdown(const search_result& r) {
  std::string out = fmt::format("# Code families of {} codes\n\nGenerated by `{}`.\n\n",
                                r.settings.query.ncodes, search_command_line(r));
  if (r.partial) out += fmt::format("**Partial result**: {}.\n\n", r.partial_reason);
  out += "| parameter | value |\n|---|---|\n";
  for (auto& [k, v] : search_parameters(r)) out += fmt::format("| {} | {} |\n", k, v);
  std::vector<std::string> counts;
  for (const length_summary& l : r.per_length)
    counts.push_back(fmt::format("{}: {}", l.length, l.candidates));
  out += fmt::format("\nCandidates per length: {}.\n\n## Ranked families\n\n", join(counts, ", "));
  const score_units units = units_of(r.settings.limits, r.settings.turret, r.settings.turret_fast);
  out += md_header("rank | ", units);
  int rank = 0;
  for (const family& f : r.families.ranked)
    out += md_row(f, fmt::format("{} | ", ++rank), units);
  out +=
      fmt::format("\nTies: {}.\n\n## Pareto front over (worst, mean, {})\n\nLength is a column; "
                  "ties on the front are not counted.{}{}\n\n",
                  tie_break_rule, front_axis_text(r.settings.front),
                  r.front_complete ? "" : fmt::format(" {}.", front_incomplete_text(r)),
                  front_pruned_text(r).empty() ? "" : fmt::format(" The front {}.", front_pruned_text(r)));
  out += md_header("", units);
  for (const family& f : r.families.pareto) out += md_row(f, "", units);
  return out;
}

std::string search_c_header(const search_result& r) {
  const std::size_t ncodes = static_cast<std::size_t>(r.settings.query.ncodes);
  std::vector<std::string> about{"Code families from beams-design search (generated; do not edit).",
                                 "command: " + search_command_line(r), "parameters:"};
  for (auto& [k, v] : search_parameters(r)) about.push_back(fmt::format("  {}: {}", k, v));
  if (r.partial) about.push_back("PARTIAL RESULT: " + r.partial_reason);
  about.push_back(
      "sigma^2 is the variance of the angle error in ticks^2; exact values are strings, doubles");
  about.push_back(
      "beside them. mask: bit (length - 1) is the first symbol sent; bits: the same, as text.");
  about.push_back("bound: sum(g^3)/(6P) over the gaps g, the generalised Theorem 1 bound.");
  c_header h;
  h.comment(about).open_guard("BEAMS_SEARCH_FAMILIES_H").code("#include <stdint.h>\n\n");
  h.define("BEAMS_TICK_US", decimal_text(r.settings.limits.tick_us))
      .define("BEAMS_T1_TICKS", std::to_string(r.durations.t1))
      .define("BEAMS_T0_TICKS", std::to_string(r.durations.t0))
      .define("BEAMS_NCODES", std::to_string(ncodes))
      .define("BEAMS_NRANKED", std::to_string(r.families.ranked.size()))
      .define("BEAMS_NPARETO", std::to_string(r.families.pareto.size()))
      .code("\n");
  h.code(
      "typedef struct {\n  const char *bits;\n  uint64_t mask;\n  int weight;\n"
      "  const char *worst;\n  double worst_ticks2;\n  const char *mean;\n  double mean_ticks2;\n"
      "  const char *bound;\n  double bound_ticks2;\n} beams_code;\n\n");
  h.code(
      "typedef struct {\n  int rank; /* 0 on the Pareto front */\n  int length;\n"
      "  const char *ties; /* families with the same (worst, mean, length) */\n"
      "  const char *worst;\n  double worst_ticks2;\n  const char *mean;\n  double mean_ticks2;\n"
      "  beams_code codes[BEAMS_NCODES];\n} beams_family;\n\n");
  auto families = [&](const char* name, const std::vector<family>& list, bool ranked) {
    if (list.empty()) return;
    h.code(fmt::format("static const beams_family {}[{}] = {{\n", name, list.size()));
    int rank = 0;
    for (const family& f : list) {
      h.code(fmt::format("  {{{}, {}, {}, {}, {}, {}, {}, {{\n", ranked ? ++rank : 0, f.length,
                         c_string(f.ties.str()), c_string(exact(f.worst)),
                         c_double(approx(f.worst)), c_string(exact(f.mean)),
                         c_double(approx(f.mean))));
      for (const scored_code& c : f.codes) {
        const rational bound = code_bound(c, r.durations);
        h.code(fmt::format("    {{{}, UINT64_C({}), {}, {}, {}, {}, {}, {}, {}}},\n",
                           c_string(to_bits(c.bits, c.length)), mask_text(c.bits), c.weight(),
                           c_string(exact(c.worst)), c_double(approx(c.worst)),
                           c_string(exact(c.mean)), c_double(approx(c.mean)),
                           c_string(exact(bound)), c_double(approx(bound))));
      }
      h.code("  }},\n");
    }
    h.code("};\n\n");
  };
  families("beams_ranked", r.families.ranked, true);
  families("beams_pareto", r.families.pareto, false);
  return h.finish();
}

// ---------------------------------------------------------------------------------------
// Verdicts.

namespace {

/// "1 family", "5 families".
std::string count_text(const big_int& n, std::string_view what) {
  std::string noun(what);
  if (n != 1) noun = noun.ends_with('y') ? noun.substr(0, noun.size() - 1) + "ies" : noun + "s";
  return fmt::format("{} {}", n.str(), noun);
}

/// How verify writes a score: the Markdown report exactly ("p/q (~x)"); text decimals first,
/// the exact value beside only under --exact (text_number).
struct score_text {
  std::optional<text_style> text;  ///< nullopt: Markdown
  template <class T>
  std::string operator()(const T& value) const {
    return text ? text_number(value, *text) : readable(value);
  }
};

/// "worst"/"mean": how the report's value compares with the best of the set.
template <class T>
std::string score_line(const char* what, const T& report, const T& best,
                       const std::optional<big_int>& ties, const constraint_verdict& v,
                       const score_text& number) {
  const bool admissible = v.report_admissible;
  const std::string reached = ties ? count_text(*ties, "family") + " reach it"
                                   : "families reaching it are not counted under a pairwise constraint";
  if (report < best)  // only possible for a family outside the set
    return fmt::format(
        "{}: {} is below every family here (best {}, {}), only because the report's family is "
        "not a candidate ({})",
        what, number(report), number(best), reached, v.excluded);
  if (report == best) {
    if (admissible && ties && *ties == 1)
      return fmt::format("{}: optimal, uniquely: {}", what, number(report));
    return ties ? fmt::format("{}: optimal, {}, tied: {}", what, number(report), reached)
                : fmt::format("{}: optimal, {} ({})", what, number(report), reached);
  }
  // Scores that differ past the digits shown say by how much.
  std::string best_text = number(best);
  if (best_text == number(report))
    best_text += fmt::format(" (lower by {:.3g})", approx(report) - approx(best));
  return fmt::format("{}: NOT optimal, {} > best {} ({})", what, number(report), best_text,
                     reached);
}

/// One line per score: what the report's family achieves against the best here.
std::vector<std::string> verdict_lines(const verify_result& r, const constraint_verdict& v,
                                       const score_text& number) {
  std::vector<std::string> lines;
  if (!v.best) {
    lines.push_back("no family of these codes exists here");
    return lines;
  }
  if (!v.report_admissible)
    lines.push_back(fmt::format(
        "the report's family is not a candidate here ({}); it is compared with the families "
        "that are",
        v.excluded));
  lines.push_back(score_line("worst", r.worst, v.best_worst, v.worst_ties, v, number));
  lines.push_back(score_line("mean", r.mean, v.best_mean, v.mean_ties, v, number));
  if (v.unique)
    lines.push_back("rank 1 by (worst, mean, length), uniquely");
  else if (v.optimal)
    lines.push_back(fmt::format("rank 1 by (worst, mean, length), tied with {}",
                                count_text(v.best->ties - 1, "other family")));
  else
    lines.push_back(fmt::format("not rank 1: rank 1 is length {}, worst {}, mean {} ({}): {}",
                                v.best->length, number(v.best->worst), number(v.best->mean),
                                count_text(v.best->ties, "family"), join(code_bits(*v.best), " ")));
  lines.push_back(v.on_front ? "on the Pareto front (worst, mean, length)"
                             : (v.report_admissible
                                    ? "dominated: not on the Pareto front (worst, mean, length)"
                                    : "not on the Pareto front (not a candidate)"));
  return lines;
}

std::string beats_text(const better_family& b) {
  return b.on_worst && b.on_mean ? "worst and mean" : (b.on_worst ? "worst" : "mean");
}

}  // namespace

/// The command that reproduces a verify run (its range, speeds and timing flags).
std::string verify_command_line(const verify_result& r) {
  return fmt::format("beams-design verify --ncodes {}{}{}{}", r.ncodes,
                     range_flags(r.range.window, r.range.identify_from),
                     turret_flags(r.range.turret, r.range.turret_fast),
                     timing_flags(r.timing, r.range.min_margin, r.limits.tick_us));
}

/// What verify scores over, in words: the operating range, or one period above the gap.
std::string verify_scoring_text(const verify_result& r) {
  const operating_range& g = r.range;
  if (!g.window) return "exact sigma^2 in ticks^2 over one period of W above each code's longest gap";
  // A speed range: the narrow end is decided by the fast speed, the wide end by the slow one.
  return fmt::format("exact sigma^2 in ticks^2 over W from {} to {}",
                     width_text(g.window->from, r.limits.tick_us,
                                g.turret_fast ? g.turret_fast : g.turret),
                     width_text(g.window->to, r.limits.tick_us, g.turret));
}

/// The report family's timing margin from the identified sets' width, in words.
std::string verify_margin_text(const verify_result& r) {
  if (!r.identify_from) return "no timing margin (no width to identify from)";
  if (!r.margin) return "not identified from it: no timing margin";
  return fmt::format("timing margin {} us from {} ticks", margin_text(r.margin, r.limits.tick_us),
                     text_number(*r.identify_from, {}));
}

std::string verify_text(const verify_result& r, const text_style& style) {
  const score_text number{style};
  std::string out = fmt::format(
      "verify: the report's family C_i = 1^i 0 1^(2Nc-i) 0, Nc = {} (length {}), 1 = {} us, 0 = {} "
      "us, tick {} us\n",
      r.ncodes, r.length, decimal_text(r.limits.t1_us), decimal_text(r.limits.t0_us),
      decimal_text(r.limits.tick_us));
  out += fmt::format("scores: {}\n", verify_scoring_text(r));
  out += fmt::format("timing: {}{}\n", timing_model_text(r.timing, r.limits.tick_us),
                     r.range.min_margin
                         ? fmt::format("; the identified sets require a margin of at least {} us",
                                       decimal_text(*r.range.min_margin * r.limits.tick_us))
                         : "");
  out += fmt::format("verdict: {}\n", verify_summary(r));
  // The codes as a table: decimals, the exact values in columns of their own under --exact.
  std::vector<text_column> columns{{"code", false},   {"as written", false}, {"necklace", false},
                                   {"worst ticks^2"}, {"mean ticks^2"},      {"bound ticks^2"}};
  if (style.exact)
    for (const char* what : {"worst", "mean", "bound"})
      columns.push_back({fmt::format("{} (exact ticks^2)", what), false});
  std::vector<std::vector<std::string>> rows;
  for (const report_code& c : r.codes) {
    std::vector<std::string> row{fmt::format("C_{}", c.index),
                                 c.written,
                                 to_bits(c.scores.bits, c.scores.length),
                                 text_number(c.scores.worst, {}),
                                 text_number(c.scores.mean, {}),
                                 text_number(c.bound, {})};
    if (style.exact) {
      row.push_back(exact(c.scores.worst));
      row.push_back(exact(c.scores.mean));
      row.push_back(exact(c.bound));
    }
    rows.push_back(std::move(row));
  }
  out += text_table(std::move(columns), std::move(rows), "  ");
  out += fmt::format("  family: worst {} ticks^2, mean {} ticks^2, W_id {}, {}\n", number(r.worst),
                     number(r.mean),
                     r.identification_window
                         ? fmt::format("{} ticks", text_number(*r.identification_window, {}))
                         : std::string("none (some code is never identified)"),
                     verify_margin_text(r));
  if (r.within_limits)
    out += fmt::format("  receiver limits: met (ON runs {}, OFF runs {})\n",
                       bits_range(r.runs.min_on, r.runs.max_on),
                       bits_range(r.runs.min_off, r.runs.max_off));
  else
    for (const std::string& v : r.violations)
      out += fmt::format("  receiver limits BROKEN: {}\n", v);
  if (r.partial) out += fmt::format("PARTIAL RESULT: {}\n", r.partial_reason);
  for (const constraint_verdict& v : r.sets) {
    out += fmt::format("\n[{}] {}\n", v.name, v.description);
    for (const std::string& line : verdict_lines(r, v, number)) out += fmt::format("  {}\n", line);
    for (const better_family& b : v.better)
      out += fmt::format("  beaten on {} by: length {}, worst {}, mean {} ({}): {}\n",
                         beats_text(b), b.f.length, number(b.f.worst), number(b.f.mean),
                         count_text(b.f.ties, "family"), join(code_bits(b.f), " "));
  }
  if (!style.exact)
    out += "\nscores in ticks^2 to 6 digits; --exact shows the exact rationals (JSON has them)\n";
  return out;
}

json verify_json(const verify_result& r) {
  const rational& tick = r.limits.tick_us;
  const score_units units = units_of(r.limits, std::nullopt);
  json codes = json::make_array();
  for (const report_code& c : r.codes)
    codes.push(json::make_object()
                   .set("index", c.index)
                   .set("written", c.written)
                   .set("necklace", to_bits(c.scores.bits, c.scores.length))
                   .set("worst", exact(c.scores.worst))
                   .set("mean", exact(c.scores.mean))
                   .set("bound", exact(c.bound)));
  json violations = json::make_array();
  for (const std::string& v : r.violations) violations.push(v);
  json sets = json::make_array();
  for (const constraint_verdict& v : r.sets) {
    json better = json::make_array(), front = json::make_array();
    for (const better_family& b : v.better) {
      json beaten_on = json::make_array();
      if (b.on_worst) beaten_on.push("worst");
      if (b.on_mean) beaten_on.push("mean");
      better.push(family_json(b.f, 0, r.durations, tick, units).set("beats_on", std::move(beaten_on)));
    }
    for (const family& f : v.front) front.push(family_json(f, 0, r.durations, tick, units));
    json set = json::make_object();
    set.set("name", v.name).set("description", v.description);
    set.set("lengths", json::make_array().push(v.lengths.from).push(v.lengths.to));
    set.set("constant_weight", v.constant_weight).set("min_distance", v.min_distance);
    set.set("identify_from_ticks", exact_or_null(v.identify_from));
    set.set("report_admissible", v.report_admissible);
    set.set("excluded_because", v.excluded.empty() ? json(nullptr) : json(v.excluded));
    set.set("worst", exact(r.worst)).set("mean", exact(r.mean));
    set.set("optimal_worst", v.optimal_worst).set("optimal_mean", v.optimal_mean);
    set.set("optimal", v.optimal).set("unique", v.unique).set("on_front", v.on_front);
    if (v.best) {
      set.set("best", family_json(*v.best, 1, r.durations, tick, units));
      auto count = [](const std::optional<big_int>& n) {
        return n ? json::raw_number(n->str()) : json(nullptr);
      };
      set.set("best_worst", exact(v.best_worst)).set("worst_ties", count(v.worst_ties));
      set.set("best_mean", exact(v.best_mean)).set("mean_ties", count(v.mean_ties));
    } else {
      set.set("best", nullptr);
    }
    set.set("better", std::move(better)).set("front", std::move(front));
    sets.push(std::move(set));
  }
  json out = json::make_object();
  out.set("ncodes", r.ncodes).set("length", r.length);
  out.set("parameters",
          limits_json(r.limits, r.runs)
              .set("t1_ticks", r.durations.t1)
              .set("t0_ticks", r.durations.t0)
              .set("units", "sigma^2 in ticks^2")
              .set("window_range", r.range.window
                                       ? json::make_array()
                                             .push(exact(r.range.window->from))
                                             .push(exact(r.range.window->to))
                                       : json(nullptr))
              .set("scores", verify_scoring_text(r))
              .set("timing", timing_model_json(r.timing, r.limits.tick_us))
              .set("min_margin_us", r.range.min_margin
                                        ? exact(*r.range.min_margin * r.limits.tick_us)
                                        : json(nullptr))
              .set("command", verify_command_line(r)));
  out.set("report_family", json::make_object()
                               .set("codes", std::move(codes))
                               .set("worst", exact(r.worst))
                               .set("mean", exact(r.mean))
                               .set("within_limits", r.within_limits)
                               .set("violations", std::move(violations))
                               .set("w_id_ticks", exact_or_null(r.identification_window))
                               .set("identify_from_ticks", exact_or_null(r.identify_from))
                               .set("margin", margin_json(r.margin, tick)));
  out.set("verdict", verify_summary(r));
  out.set("sets", std::move(sets)).set("partial", r.partial);
  if (r.partial) {
    json unfinished = json::make_array();
    for (const std::string& name : r.unfinished) unfinished.push(name);
    out.set("partial_reason", r.partial_reason).set("unfinished_sets", std::move(unfinished));
  }
  return out;
}

std::string verify_summary(const verify_result& r) {
  std::vector<std::string> parts;
  for (const constraint_verdict& v : r.sets) {
    std::string status;
    if (!v.best)
      status = "no family exists";
    else if (!v.report_admissible)
      status = "not a candidate";
    else if (v.unique)
      status = "rank 1, unique";
    else if (v.optimal)
      status = "rank 1, tied";
    else if (v.optimal_worst)
      status = "optimal worst, not mean";
    else if (v.optimal_mean)
      status = "optimal mean, not worst";
    else
      status = v.on_front ? "not optimal, on the front" : "not optimal";
    parts.push_back(fmt::format("{}: {}", v.name, status));
  }
  for (const std::string& name : r.unfinished) parts.push_back(name + ": not settled (stopped)");
  return fmt::format("NC = {}: {}", r.ncodes, join(parts, "; "));
}

std::string verify_markdown(const verify_result& r) {
  std::string out = fmt::format(
      "## Nc = {} (length {})\n\nGenerated by `{} --format md`; "
      "1 = {} us, 0 = {} us, tick {} us, bursts {} us, gaps {} us, max zero run {}; "
      "{}.\n\n",
      r.ncodes, r.length, verify_command_line(r),
      decimal_text(r.limits.t1_us), decimal_text(r.limits.t0_us),
      decimal_text(r.limits.tick_us), limits_range(r.limits.burst_us),
      limits_range(r.limits.gap_us), max_zero_run_text(r.limits.max_zero_run),
      verify_scoring_text(r));
  out += fmt::format("**Verdict** {}\n\n", verify_summary(r));
  if (r.partial) out += fmt::format("**Partial result**: {}.\n\n", r.partial_reason);
  out += "| code | as written | necklace | worst | mean | bound |\n|---|---|---|---|---|---|\n";
  for (const report_code& c : r.codes)
    out += fmt::format("| C_{} | {} | {} | {} | {} | {} |\n", c.index, c.written,
                       to_bits(c.scores.bits, c.scores.length), readable(c.scores.worst),
                       readable(c.scores.mean), readable(c.bound));
  out += fmt::format("\nFamily: worst {}, mean {}, W_id {}, {}. ", readable(r.worst),
                     readable(r.mean),
                     r.identification_window ? to_readable(*r.identification_window, "ticks")
                                             : "none",
                     verify_margin_text(r));
  out += r.within_limits ? "Receiver limits: met.\n" : "Receiver limits: **broken**:\n";
  for (const std::string& v : r.violations) out += fmt::format("- {}\n", v);
  out +=
      "\n| set | lengths | optimal worst | optimal mean | rank 1 | unique | on front "
      "|\n|---|---|---|---|---|---|---|\n";
  auto yes = [](bool b) { return b ? "yes" : "no"; };
  for (const constraint_verdict& v : r.sets)
    out += fmt::format("| {} | {}..{}{}{} | {} | {} | {} | {} | {} |\n", v.name, v.lengths.from,
                       v.lengths.to, v.constant_weight ? ", constant weight" : "",
                       v.min_distance > 1 ? fmt::format(", distance >= {}", v.min_distance) : "",
                       yes(v.optimal_worst), yes(v.optimal_mean), yes(v.optimal), yes(v.unique),
                       yes(v.on_front));
  for (const constraint_verdict& v : r.sets) {
    out += fmt::format("\n**{}**: {}.\n\n", v.name, v.description);
    for (const std::string& line : verdict_lines(r, v, score_text{}))
      out += fmt::format("- {}\n", line);
    for (const better_family& b : v.better)
      out += fmt::format("- beaten on {} by length {}, worst {}, mean {} ({}): `{}`\n",
                         beats_text(b), b.f.length, readable(b.f.worst), readable(b.f.mean),
                         count_text(b.f.ties, "family"), join(code_bits(b.f), " "));
  }
  return out;
}

}  // namespace beams::output
