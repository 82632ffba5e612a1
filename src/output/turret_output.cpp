// Turret-period rankings as text, JSON and CSV.
#include "output/turret_output.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "beams/analysis.hpp"
#include "output/text.hpp"
#include "output/units_output.hpp"

namespace beams::output {

namespace {

json class_json(const turret_options& o, const lattice_worst& w) {
  json out = json::make_object();
  out.set("code", o.codes[w.code_index].label()).set("code_index", w.code_index);
  out.set("gcd", w.gcd).set("turns", w.turns).set("detected", w.detected);
  if (!w.detected) return out;
  out.set("value", exact_json(w.value)).set("value_approx", to_double(w.value));
  out.set("excess", exact_json(w.excess)).set("excess_approx", to_double(w.excess));
  out.set("window", exact_json(w.window)).set("offset", w.offset);
  out.set("worst_bias", exact_json(w.worst_bias)).set("worst_bias_approx", to_double(w.worst_bias));
  return out;
}

json output_json(const turret_options& o, const turret_ranking& r, std::size_t top,
                 const unit_system& u) {
  json out = json::make_object();
  out.set("units", units_json(u));
  json codes = json::make_array();
  for (std::size_t ci = 0; ci < o.codes.size(); ++ci) {
    const code& c = o.codes[ci];
    codes.push(json::make_object()
                   .set("code", c.label())
                   .set("bits", c.bits())
                   .set("period", c.period())
                   .set("period_units", quantity_json(c.period(), u))
                   .set("longest_gap", c.longest_gap())
                   .set("bound", exact_json(variance_bound(c)))
                   .set("windows", r.windows[ci].size())
                   .set("window_from", exact_json(r.windows[ci].front()))
                   .set("window_to", exact_json(r.windows[ci].back())));
  }
  out.set("codes", codes).set("metric", to_string(r.metric));
  out.set("threshold", exact_json(r.threshold)).set("threshold_approx", to_double(r.threshold));
  out.set("periods", r.periods.size())
      .set("passing", r.passing)
      .set("distinct_work", r.classes.size());
  json classes = json::make_array();
  for (const lattice_worst& w : r.classes) classes.push(class_json(o, w));
  out.set("classes", classes);
  json groups = json::make_array();
  for (const turret_group& g : r.groups) {
    json gcds = json::make_array();
    for (std::size_t k : g.classes) gcds.push(r.classes[k].gcd);
    groups.push(json::make_object()
                    .set("gcds", gcds)
                    .set("periods", g.periods)
                    .set("first_period", g.first_period)
                    .set("excess", exact_json(g.excess))
                    .set("excess_approx", to_double(g.excess))
                    .set("worst", class_json(o, r.classes[g.worst_class]))
                    .set("worst_bias", exact_json(g.worst_bias))
                    .set("passes", g.passes));
  }
  out.set("groups", groups);
  json ranked = json::make_array();
  for (std::size_t k = 0; k < std::min(top, r.periods.size()); ++k) {
    const turret_period_result& p = r.periods[k];
    const lattice_worst& w = r.classes[p.worst_class];
    ranked.push(json::make_object()
                    .set("rank", p.rank)
                    .set("turret_period", p.turret_period)
                    .set("turret_period_units", quantity_json(p.turret_period, u))
                    .set("excess", exact_json(p.excess))
                    .set("excess_approx", to_double(p.excess))
                    .set("passes", p.passes)
                    .set("code", o.codes[w.code_index].label())
                    .set("gcd", w.gcd)
                    .set("window", exact_json(w.window))
                    .set("offset", w.offset));
  }
  out.set("top", ranked);
  json passing = json::make_array();
  for (const turret_period_result& p : r.periods)
    if (p.passes) passing.push(p.turret_period);
  out.set("passing_periods", passing);
  out.set("partial", r.partial);
  if (r.partial) out.set("partial_reason", r.partial_reason);
  return out;
}

/// A code in a CSV cell: its bits (the label can hold a comma), or its runs.
std::string csv_name(const code& c) {
  return c.bits().empty() ? c.label() : c.bits();
}

std::string output_csv(const turret_options& o, const turret_ranking& r) {
  std::string out =
      "rank,turret_period,excess,excess_approx,passes,code,gcd,turns,window,offset,value\n";
  for (const turret_period_result& p : r.periods) {
    const lattice_worst& w = r.classes[p.worst_class];
    out += fmt::format(
        "{},{},{},{:.9g},{},{},{},{},{},{},{}\n", p.rank, p.turret_period, to_string(p.excess),
        to_double(p.excess), p.passes ? 1 : 0, csv_name(o.codes[w.code_index]), w.gcd, w.turns,
        w.detected ? to_string(w.window) : "", w.offset, w.detected ? to_string(w.value) : "");
  }
  return out;
}

std::string output_text(const turret_options& o, const turret_ranking& r, std::size_t top,
                        const unit_system& u) {
  std::string out;
  if (r.partial) out += fmt::format("PARTIAL RESULT: {}\n", r.partial_reason);
  out += fmt::format("units      {}\n", units_text(u));
  bool one_period = true;
  for (const code& c : o.codes) one_period = one_period && c.period() == o.codes.front().period();
  out += fmt::format("codes      {}\n", o.codes.size());
  for (std::size_t ci = 0; ci < o.codes.size(); ++ci) {
    const code& c = o.codes[ci];
    out += fmt::format(
        "  [{}] {}  period {}, longest gap {} ticks, bound {}; W = {} .. {} ticks ({} windows)\n", ci,
        c.label(), quantity_text(c.period(), u), c.longest_gap(), exact_text(variance_bound(c)),
        to_string(r.windows[ci].front()), to_string(r.windows[ci].back()), r.windows[ci].size());
  }
  auto [lowest, highest] = std::minmax_element(o.turret_periods.begin(), o.turret_periods.end());
  out += fmt::format(
      "periods    {} turret periods, {} .. {}; every start offset; full cycles of P/gcd(P, T) "
      "turns\n",
      r.periods.size(), quantity_text(*lowest, u), quantity_text(*highest, u));
  out += fmt::format(
      "metric     {} (excess = worst {} / bound - 1, over codes, windows and offsets)\n",
      to_string(r.metric), r.metric == turret_metric::variance ? "variance" : "E[e^2]");
  out += fmt::format(
      "work       the result depends on T only through gcd(P, T): {} groups, {} code x class "
      "computations\n",
      r.groups.size(), r.classes.size());
  out +=
      fmt::format("threshold  excess < {} ({}): {} of {} periods pass\n\n", to_string(r.threshold),
                  percent_excess(r.threshold), r.passing, r.periods.size());

  out += fmt::format("{:>14} {:>7} {:>8} {:>11} {:>5} {:>9} {:>6} {:>10}  {}\n",
                     one_period ? "gcd(P, T)" : "gcds", "turns", "periods", "excess", "code", "W",
                     "offset", "max |bias|", "pass");
  for (const turret_group& g : r.groups) {
    const lattice_worst& w = r.classes[g.worst_class];
    std::string gcds;
    if (one_period) {
      gcds = std::to_string(r.classes[g.classes.front()].gcd);
    } else {
      for (std::size_t k : g.classes)
        gcds += (gcds.empty() ? "" : ",") + std::to_string(r.classes[k].gcd);
    }
    out += fmt::format("{:>14} {:>7} {:>8} {:>11} {:>5} {:>9} {:>6} {:>10.4g}  {}\n", gcds,
                       one_period ? std::to_string(w.turns) : "-", g.periods,
                       w.detected ? percent_excess(g.excess) : "none", w.code_index,
                       w.detected ? to_string(w.window) : "-", w.offset, to_double(g.worst_bias),
                       g.passes ? "yes" : "no");
  }
  if (r.metric == turret_metric::variance) {
    out +=
        "note: a short cycle (few turns) can have a small variance and a systematic bias; see max "
        "|bias|, "
        "or rank with --metric mse\n";
    for (const turret_group& g : r.groups)
      if (g.passes && r.classes[g.worst_class].turns == 1) {
        out +=
            "note: with gcd(P, T) = P every turn sees the same phase: variance 0, but a constant "
            "error "
            "(the max |bias| column)\n";
        break;
      }
  }

  out += fmt::format("\n{:>5} {:>12} {:>14} {:>11} {:>6} {:>5}  {}\n", "rank", "T ticks", "T us",
                     "excess", "gcd", "code", "pass");
  for (std::size_t k = 0; k < std::min(top, r.periods.size()); ++k) {
    const turret_period_result& p = r.periods[k];
    const lattice_worst& w = r.classes[p.worst_class];
    out += fmt::format("{:>5} {:>12} {:>14} {:>11} {:>6} {:>5}  {}\n", p.rank, p.turret_period,
                       decimal_text(u.us_from_ticks(p.turret_period)), w.detected ? percent_excess(p.excess) : "none", w.gcd, w.code_index,
                       p.passes ? "yes" : "no");
  }
  return out;
}

}  // namespace

std::string turret_text(const turret_options& options, const turret_ranking& ranking,
                        std::size_t top, const unit_system& units) {
  return output_text(options, ranking, top, units);
}

json turret_json(const turret_options& options, const turret_ranking& ranking, std::size_t top,
                 const unit_system& units) {
  return output_json(options, ranking, top, units);
}

std::string turret_csv(const turret_options& options, const turret_ranking& ranking) {
  return output_csv(options, ranking);
}

}  // namespace beams::output
