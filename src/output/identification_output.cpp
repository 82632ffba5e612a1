// Identification (identify) and decoding (decode) as text, JSON and CSV.
#include "output/identification_output.hpp"

#include <fmt/format.h>

#include "output/text.hpp"
#include "beams/family_file.hpp"
#include "output/units_output.hpp"

namespace beams::output {

namespace {

/// W_id of one code in every unit.
json window_json(const std::optional<rational>& w, const identification_family& f) {
  if (!w) return json(nullptr);
  json out = json::make_object()
                 .set("ticks", exact_json(*w))
                 .set("us", exact_json(*w * f.tick_us))
                 .set("bits", exact_json(*w / f.bit_ticks));
  if (f.degrees_per_tick) out.set("degrees", exact_json(*w * *f.degrees_per_tick));
  return out;
}

/// W_id in ticks (exact: whole ticks or a short fraction) and in us, bits and degrees
/// (decimals; exact too under style.exact).
std::string window_text(const std::optional<rational>& w, const identification_family& f,
                        const text_style& style) {
  if (!w) return "never (some phase is never identified)";
  std::string out =
      fmt::format("{} ticks = {} us = {} bits", text_number(*w, style),
                  text_number(*w * f.tick_us, style), text_number(*w / f.bit_ticks, style));
  if (f.degrees_per_tick)
    out += fmt::format(" = {} deg", text_number(*w * *f.degrees_per_tick, style));
  return out;
}

json optional_json(const std::optional<rational>& v) {
  return v ? exact_json(*v) : json(nullptr);
}

json window_analysis_json(json entry, const rational& window, const identification_analysis& a) {
  const bool kept = a.p_identify > 0, seen = a.all.p_detect > 0;
  entry.set("window", exact_json(window))
      .set("p_detect", exact_json(a.all.p_detect))
      .set("p_identify", exact_json(a.p_identify))
      .set("bias", kept ? exact_json(a.identified.moments.mean_error) : json(nullptr))
      .set("variance_identified", kept ? exact_json(a.identified.moments.var_error) : json(nullptr))
      .set("variance", seen ? exact_json(a.all.moments.var_error) : json(nullptr));
  return entry;
}

json range_json(json entry, const code_identification& ci) {
  const identification_curve& curve = *ci.curve;
  const variance_curve& plain = *ci.plain;
  json pieces = json::make_array();
  for (const identification_piece& p : curve.pieces) {
    json l = json::make_array(), f = json::make_array(), g = json::make_array();
    for (const rational& k : p.length) l.push(exact_json(k));
    for (const rational& k : p.first) f.push(exact_json(k));
    for (const rational& k : p.second) g.push(exact_json(k));
    pieces.push(json::make_object()
                    .set("from", exact_json(p.from))
                    .set("to", exact_json(p.to))
                    .set("length", l)
                    .set("first", f)
                    .set("second", g));
  }
  const identification_summary& sum = curve.summary;
  json summary = json::make_object()
                     .set("min_p_identify", exact_json(sum.min_p_identify))
                     .set("mean_p_identify", exact_json(sum.mean_p_identify));
  if (sum.worst)
    summary.set("worst_variance_identified", json::make_object()
                                                 .set("exact", sum.worst->exact)
                                                 .set("value", exact_json(sum.worst->value))
                                                 .set("value_approx", sum.worst->approx)
                                                 .set("where", exact_json(sum.worst->where)));
  if (sum.mean)
    summary.set("mean_variance_identified",
                json::make_object()
                    .set("exact", sum.mean->exact)
                    .set("value", sum.mean->exact ? exact_json(sum.mean->value) : json(nullptr))
                    .set("value_approx", sum.mean->approx));
  entry.set("from", exact_json(ci.from))
      .set("to", exact_json(ci.to))
      .set("formula",
           "L = l0 + l1 W (identified phases, ticks), S1 = sum first[k] W^k, S2 = sum "
           "second[k] W^k; P_id = L / period, bias = S1 / L, sigma^2_id = S2 / L - bias^2")
      .set("pieces", pieces)
      .set("summary", summary)
      .set("variance_worst", exact_json(plain.worst.value))
      .set("variance_mean", plain.mean.exact ? exact_json(plain.mean.value) : json(nullptr));
  return entry;
}

std::string window_analysis_text(const rational& window, const identification_analysis& a,
                                 const text_style& style) {
  const bool kept = a.p_identify > 0, seen = a.all.p_detect > 0;
  std::string text =
      fmt::format("  W = {} ticks: P_detect {}, P_id {}\n", text_number(window, style),
                  text_number(a.all.p_detect, style), text_number(a.p_identify, style));
  if (kept)
    text += fmt::format("  bias_id {}, sigma^2_id {} ticks^2\n",
                        text_number(a.identified.moments.mean_error, style),
                        text_number(a.identified.moments.var_error, style));
  if (seen)
    text += fmt::format("  sigma^2  {} ticks^2 (all detected windows)\n",
                        text_number(a.all.moments.var_error, style));
  return text;
}

std::string range_text(const code_identification& ci, const text_style& style) {
  const identification_summary& sum = ci.curve->summary;
  const variance_curve& plain = *ci.plain;
  std::string text =
      fmt::format("  W in [{}, {}] ticks: P_id from {}, mean {}\n", text_number(ci.from, style),
                  text_number(ci.to, style), text_number(sum.min_p_identify, style),
                  text_number(sum.mean_p_identify, style));
  if (sum.worst)
    text += fmt::format("  worst sigma^2_id {} at W = {}{}\n", text_number(sum.worst->value, style),
                        text_number(sum.worst->where, style),
                        sum.worst->exact ? "" : " (numeric: a root of a quartic, not exact)");
  if (sum.mean)
    text += sum.mean->exact
                ? fmt::format("  mean sigma^2_id {}\n", text_number(sum.mean->value, style))
                : fmt::format(
                      "  mean sigma^2_id ~ {:.12g} (floating point: P_id varies, a "
                      "logarithm appears)\n",
                      sum.mean->approx);
  text += fmt::format("  sigma^2 over the same range: worst {}, mean {}\n",
                      text_number(plain.worst.value, style),
                      plain.mean.exact ? text_number(plain.mean.value, style)
                                       : fmt::format("~ {:.12g}", plain.mean.approx));
  return text;
}

}  // namespace

json identification_json(const identification_report& r) {
  const identification_family& f = r.family;
  json codes = json::make_array();
  for (std::size_t i = 0; i < r.codes.size(); ++i) {
    const code& c = f.codes[i];
    const code_identification& ci = r.codes[i];
    json row = json::make_array();
    for (const std::optional<rational>& w : ci.pairwise) row.push(optional_json(w));
    json entry = json::make_object()
                     .set("code", f.specs[i])
                     .set("label", c.label())
                     .set("period", c.period())
                     .set("w_id", window_json(ci.w_id, f))
                     .set("pairwise_w_id_ticks", row);
    codes.push(r.window ? window_analysis_json(std::move(entry), *r.window, *ci.at_window)
                        : range_json(std::move(entry), ci));
  }
  return json::make_object()
      .set("tick_us", exact_json(f.tick_us))
      .set("timing", timing_model_json(f.timing, f.tick_us))
      .set("family_w_id_ticks", optional_json(r.family_w_id))
      .set("margin_from_ticks", optional_json(r.margin_from))
      .set("margin", !r.margin ? json()
                               : json::make_object()
                                     .set("tolerance_ticks", optional_json(r.margin->tolerance))
                                     .set("tolerance_us", r.margin->tolerance
                                                              ? exact_json(*r.margin->tolerance *
                                                                           f.tick_us)
                                                              : json())
                                     .set("attained", r.margin->attained))
      .set("codes", codes);
}

std::string identification_text(const identification_report& r, const text_style& style) {
  const identification_family& f = r.family;
  std::string text = fmt::format("family W_id: {}  (bits of t1 = {} ticks)\n",
                                 window_text(r.family_w_id, f, style), f.bit_ticks);
  text += fmt::format("timing: {}\n", timing_model_text(f.timing, f.tick_us));
  if (r.margin_from)
    text += fmt::format(
        "timing margin from {}: {}\n", window_text(r.margin_from, f, style),
        !r.margin ? std::string("none (not every code is identified there even without error)")
        : !r.margin->tolerance
            ? std::string("unbounded")
            : fmt::format("{} us{} (identified for every --tolerance-us below it, not above)",
                          to_decimal(*r.margin->tolerance * f.tick_us),
                          r.margin->attained ? ", attained" : ", not attained"));
  for (std::size_t i = 0; i < r.codes.size(); ++i) {
    const code& c = f.codes[i];
    const code_identification& ci = r.codes[i];
    text += fmt::format("\ncode {} ({}), period {} ticks\n  W_id  {}\n", f.specs[i], c.label(),
                        c.period(), window_text(ci.w_id, f, style));
    text +=
        r.window ? window_analysis_text(*r.window, *ci.at_window, style) : range_text(ci, style);
  }
  text += "\npairwise W_id(row | {row, column}), ticks (diagonal: W_id(i | {i}))\n";
  std::vector<text_column> columns{{"", false}};
  for (std::size_t j = 0; j < r.codes.size(); ++j) columns.push_back({std::to_string(j + 1)});
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < r.codes.size(); ++i) {
    std::vector<std::string> row{fmt::format("{} {}", i + 1, repeat_text(f.specs[i]))};
    for (const std::optional<rational>& w : r.codes[i].pairwise)
      row.push_back(w ? table_number(*w, style) : "never");
    rows.push_back(std::move(row));
  }
  return text + text_table(std::move(columns), std::move(rows), "  ");
}

std::string identification_csv(const identification_report& r) {
  const identification_family& f = r.family;
  std::string csv = r.window ? "code,window,p_identify,bias,variance_identified,variance\n"
                             : "code,from,to,l0,l1,s1_0,s1_1,s1_2,s2_0,s2_1,s2_2,s2_3\n";
  for (std::size_t i = 0; i < r.codes.size(); ++i) {
    const code_identification& ci = r.codes[i];
    if (r.window) {
      const identification_analysis& a = *ci.at_window;
      const bool kept = a.p_identify > 0, seen = a.all.p_detect > 0;
      csv += fmt::format("{},{},{},{},{},{}\n", f.specs[i], to_string(*r.window),
                         to_string(a.p_identify),
                         kept ? to_string(a.identified.moments.mean_error) : "",
                         kept ? to_string(a.identified.moments.var_error) : "",
                         seen ? to_string(a.all.moments.var_error) : "");
      continue;
    }
    for (const identification_piece& p : ci.curve->pieces)
      csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", f.specs[i], to_string(p.from),
                         to_string(p.to), to_string(p.length[0]), to_string(p.length[1]),
                         to_string(p.first[0]), to_string(p.first[1]), to_string(p.first[2]),
                         to_string(p.second[0]), to_string(p.second[1]), to_string(p.second[2]),
                         to_string(p.second[3]));
  }
  return csv;
}

decoding_verdict verdict_of(const decoding& d) {
  if (d.identified) return decoding_verdict::identified;
  return d.consistent.empty() ? decoding_verdict::none : decoding_verdict::ambiguous;
}

const char* verdict_name(decoding_verdict verdict) {
  switch (verdict) {
    case decoding_verdict::identified:
      return "identified";
    case decoding_verdict::ambiguous:
      return "ambiguous";
    default:
      return "none";
  }
}

json decoding_json(const identification_family& f, const observed_durations& o, const decoding& d) {
  json consistent = json::make_array(), ids = json::make_array();
  for (std::size_t j : d.consistent) {
    consistent.push(f.specs[j]);
    ids.push(json(f.ids[j]));
  }
  json bursts = json::make_array(), gaps = json::make_array();
  for (const rational& b : o.bursts) bursts.push(exact_json(b));
  for (const rational& g : o.gaps) gaps.push(exact_json(g));
  return json::make_object()
      .set("bursts_ticks", bursts)
      .set("gaps_ticks", gaps)
      .set("timing", timing_model_json(f.timing, f.tick_us))
      .set("verdict", verdict_name(verdict_of(d)))
      .set("consistent", consistent)
      .set("consistent_ids", ids)
      .set("identified", d.identified ? json(f.specs[*d.identified]) : json(nullptr))
      .set("identified_id", d.identified ? json(f.ids[*d.identified])
                                         : json(nullptr));
}

std::string decoding_text(const identification_family& f, const observed_durations& o,
                          const decoding& d) {
  std::string names;
  for (std::size_t j : d.consistent)
    names += fmt::format("{}beacon {} ({})", names.empty() ? "" : ", ", f.ids[j], f.specs[j]);
  std::string text = fmt::format("consistent codes: {}\n", names.empty() ? "none" : names);
  if (d.identified)
    text += fmt::format("identified: beacon {} ({})\n", f.ids[*d.identified],
                        f.specs[*d.identified]);
  else if (o.bursts.size() < 2)
    text += "not identified: the window shows no gap (the report's case 0)\n";
  else
    text += fmt::format("not identified: {} codes fit\n", d.consistent.size());
  return text;
}

}  // namespace beams::output
