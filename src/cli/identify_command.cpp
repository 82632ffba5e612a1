// beams-design identify: from which window each code of a family is always recognised (W_id),
// the pairwise W_id matrix, and P_id(W), sigma^2_id(W) beside sigma^2(W).
#include <fmt/format.h>

#include <algorithm>

#include "beams/analysis.hpp"
#include "beams/curve.hpp"
#include "beams/identification.hpp"
#include "cli/commands.hpp"
#include "cli/identification_options.hpp"

namespace beams::cli {

namespace {

/// W_id of one code in every unit.
json window_json(const std::optional<rational>& w, const identification_setup& s, ticks bit_ticks) {
  if (!w) return json(nullptr);
  json out = json::make_object()
                 .set("ticks", exact_json(*w))
                 .set("us", exact_json(*w * s.tick_us))
                 .set("bits", exact_json(*w / bit_ticks));
  if (auto d = s.degrees_per_tick()) out.set("degrees", exact_json(*w * *d));
  return out;
}

std::string window_text(const std::optional<rational>& w, const identification_setup& s,
                        ticks bit_ticks) {
  if (!w) return "never (some phase is never identified)";
  std::string out = fmt::format("{} ticks = {} us = {} bits", to_string(*w),
                                exact_text(*w * s.tick_us), exact_text(*w / bit_ticks));
  if (auto d = s.degrees_per_tick()) out += fmt::format(" = {} deg", exact_text(*w * *d));
  return out;
}

json optional_json(const std::optional<rational>& v) {
  return v ? exact_json(*v) : json(nullptr);
}

}  // namespace

int run_identify(arguments args) {
  po::options_description options("identify options");
  add_identification_options(options);
  options.add_options()("window", po::value<std::string>(), "one window width W, ticks")(
      "from", po::value<std::string>(), "start of a W range, ticks")(
      "to", po::value<std::string>(), "end of a W range, ticks (default: W_id + period)")(
      "format", po::value<std::string>()->default_value("text"), "text|json|csv");
  po::variables_map values;
  if (!parse("identify", "--family CODES... [--window W | --from A --to B] [options]", options,
             args, values))
    return 0;
  const output_format format =
      parse_format(values["format"].as<std::string>(),
                   {output_format::text, output_format::json, output_format::csv});
  const identification_setup s = identification_from(values);
  const std::optional<rational> window = optional_rational(values, "window");
  const std::optional<rational> from = optional_rational(values, "from"),
                                to = optional_rational(values, "to");
  if (window && (from || to)) throw input_error("give either --window or --from/--to, not both");
  const std::size_t n = s.family.size();

  // W_id per code, and the pairwise matrix.
  std::vector<std::optional<rational>> w_id(n);
  std::vector<std::vector<std::optional<rational>>> matrix(n,
                                                           std::vector<std::optional<rational>>(n));
  for (std::size_t i = 0; i < n; ++i) {
    w_id[i] = identification_window(s.family, i, s.tolerance);
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) {
        auto self = self_identification_window(s.family[i]);
        if (self) matrix[i][j] = rational(*self);
      } else {
        matrix[i][j] = pairwise_identification_window(s.family[i], s.family[j], s.tolerance);
      }
    }
  }
  const std::optional<rational> family_w = family_identification_window(s.family, s.tolerance);

  json codes = json::make_array();
  std::string text, csv;
  if (window)
    csv = "code,window,p_identify,bias,variance_identified,variance\n";
  else
    csv = "code,from,to,l0,l1,s1_0,s1_1,s1_2,s2_0,s2_1,s2_2,s2_3\n";
  text += fmt::format("family W_id: {}  (bits of t1 = {} ticks)\n",
                      window_text(family_w, s, s.bit_ticks), s.bit_ticks);
  for (std::size_t i = 0; i < n; ++i) {
    const code& c = s.family[i];
    const ticks bit = s.bit_ticks;
    json row = json::make_array();
    for (std::size_t j = 0; j < n; ++j) row.push(optional_json(matrix[i][j]));
    json entry = json::make_object()
                     .set("code", s.specs[i])
                     .set("label", c.label())
                     .set("period", c.period())
                     .set("w_id", window_json(w_id[i], s, bit))
                     .set("pairwise_w_id_ticks", row);
    text += fmt::format("\ncode {} ({}), period {} ticks\n  W_id  {}\n", s.specs[i], c.label(),
                        c.period(), window_text(w_id[i], s, bit));
    if (window) {
      const identification_analysis a = analyze_identification(s.family, i, *window, s.tolerance);
      const bool kept = a.p_identify > 0, seen = a.all.p_detect > 0;
      entry.set("window", exact_json(*window))
          .set("p_detect", exact_json(a.all.p_detect))
          .set("p_identify", exact_json(a.p_identify))
          .set("bias", kept ? exact_json(a.identified.moments.mean_error) : json(nullptr))
          .set("variance_identified",
               kept ? exact_json(a.identified.moments.var_error) : json(nullptr))
          .set("variance", seen ? exact_json(a.all.moments.var_error) : json(nullptr));
      text += fmt::format("  W = {} ticks: P_detect {}, P_id {}\n", to_string(*window),
                          exact_text(a.all.p_detect), exact_text(a.p_identify));
      if (kept)
        text += fmt::format("  bias_id {}, sigma^2_id {} ticks^2\n",
                            exact_text(a.identified.moments.mean_error),
                            exact_text(a.identified.moments.var_error));
      if (seen)
        text += fmt::format("  sigma^2  {} ticks^2 (all detected windows)\n",
                            exact_text(a.all.moments.var_error));
      csv += fmt::format("{},{},{},{},{},{}\n", s.specs[i], to_string(*window),
                         to_string(a.p_identify),
                         kept ? to_string(a.identified.moments.mean_error) : "",
                         kept ? to_string(a.identified.moments.var_error) : "",
                         seen ? to_string(a.all.moments.var_error) : "");
    } else {
      const rational lo = from.value_or(rational(0));
      const rational hi = to ? *to : (w_id[i] ? *w_id[i] : rational(c.longest_gap())) + c.period();
      const identification_curve curve =
          compute_identification_curve(s.family, i, lo, hi, s.tolerance);
      const variance_curve plain = compute_curve(c, lo, hi);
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
        csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", s.specs[i], to_string(p.from),
                           to_string(p.to), to_string(p.length[0]), to_string(p.length[1]),
                           to_string(p.first[0]), to_string(p.first[1]), to_string(p.first[2]),
                           to_string(p.second[0]), to_string(p.second[1]), to_string(p.second[2]),
                           to_string(p.second[3]));
      }
      const identification_summary& sum = curve.summary;
      json summary = json::make_object()
                         .set("min_p_identify", exact_json(sum.min_p_identify))
                         .set("mean_p_identify", exact_json(sum.mean_p_identify));
      text += fmt::format("  W in [{}, {}] ticks: P_id from {}, mean {}\n", to_string(lo),
                          to_string(hi), exact_text(sum.min_p_identify),
                          exact_text(sum.mean_p_identify));
      if (sum.worst) {
        summary.set("worst_variance_identified", json::make_object()
                                                     .set("exact", sum.worst->exact)
                                                     .set("value", exact_json(sum.worst->value))
                                                     .set("value_approx", sum.worst->approx)
                                                     .set("where", exact_json(sum.worst->where)));
        text += fmt::format("  worst sigma^2_id {} at W = {}{}\n", exact_text(sum.worst->value),
                            exact_text(sum.worst->where),
                            sum.worst->exact ? "" : " (numeric: a root of a quartic, not exact)");
      }
      if (sum.mean) {
        summary.set("mean_variance_identified",
                    json::make_object()
                        .set("exact", sum.mean->exact)
                        .set("value", sum.mean->exact ? exact_json(sum.mean->value) : json(nullptr))
                        .set("value_approx", sum.mean->approx));
        text += sum.mean->exact ? fmt::format("  mean sigma^2_id {}\n", exact_text(sum.mean->value))
                                : fmt::format(
                                      "  mean sigma^2_id ~ {:.12g} (floating point: P_id varies, a "
                                      "logarithm appears)\n",
                                      sum.mean->approx);
      }
      text += fmt::format("  sigma^2 over the same range: worst {}, mean {}\n",
                          exact_text(plain.worst.value),
                          plain.mean.exact ? exact_text(plain.mean.value)
                                           : fmt::format("~ {:.12g}", plain.mean.approx));
      entry.set("from", exact_json(lo))
          .set("to", exact_json(hi))
          .set("formula",
               "L = l0 + l1 W (identified phases, ticks), S1 = sum first[k] W^k, S2 = sum "
               "second[k] W^k; P_id = L / period, bias = S1 / L, sigma^2_id = S2 / L - bias^2")
          .set("pieces", pieces)
          .set("summary", summary)
          .set("variance_worst", exact_json(plain.worst.value))
          .set("variance_mean", plain.mean.exact ? exact_json(plain.mean.value) : json(nullptr));
    }
    codes.push(entry);
  }
  text += "\npairwise W_id(row | {row, column}), ticks (diagonal: W_id(i | {i}))\n";
  for (std::size_t i = 0; i < n; ++i) {
    text += fmt::format("  {:<16}", s.specs[i]);
    for (std::size_t j = 0; j < n; ++j)
      text += fmt::format(" {:>8}", matrix[i][j] ? to_string(*matrix[i][j]) : "never");
    text += "\n";
  }
  switch (format) {
    case output_format::json:
      print(json::make_object()
                .set("tick_us", exact_json(s.tick_us))
                .set("tolerance_ticks", exact_json(s.tolerance))
                .set("family_w_id_ticks", optional_json(family_w))
                .set("codes", codes)
                .dump() +
            "\n");
      break;
    case output_format::csv:
      print(csv);
      break;
    default:
      print(text);
  }
  return 0;
}

}  // namespace beams::cli
