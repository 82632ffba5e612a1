// check's result as text and JSON.
#include "output/check_output.hpp"

#include <fmt/format.h>

#include "beams/family_file.hpp"

#include "output/text.hpp"
#include "output/units_output.hpp"

namespace beams::output {

namespace {

json family_codes_json(const search::family& f) {
  json codes = json::make_array();
  for (const search::scored_code& s : f.codes) codes.push(search::to_bits(s.bits, s.length));
  return codes;
}

}  // namespace

std::vector<std::string> file_score_disagreements(const family_file& file,
                                                  const search::family_check& r) {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < file.beacons.size(); ++k) {
    const family_beacon& b = file.beacons[k];
    if (b.worst && *b.worst != r.beacons[k].worst)
      out.push_back(fmt::format("id {}: the file's worst {} is not {}", b.id, b.worst->to_string(),
                                r.beacons[k].worst.to_string()));
    if (b.mean && *b.mean != r.beacons[k].mean)
      out.push_back(fmt::format("id {}: the file's mean {} is not {}", b.id, to_string(*b.mean),
                                to_string(r.beacons[k].mean)));
  }
  if (file.worst && *file.worst != r.worst)
    out.push_back(fmt::format("the file's family worst {} is not {}", file.worst->to_string(),
                              r.worst.to_string()));
  if (file.mean && *file.mean != r.mean)
    out.push_back(fmt::format("the file's family mean {} is not {}", to_string(*file.mean),
                              to_string(r.mean)));
  return out;
}

std::vector<std::string> file_identification_disagreements(const family_file& file,
                                                           const search::family_check& r) {
  std::vector<std::string> out;
  auto text = [](const std::optional<rational>& w) {
    return w ? to_string(*w) : std::string("never");
  };
  for (std::size_t k = 0; k < file.beacons.size(); ++k) {
    const family_beacon& b = file.beacons[k];
    if (b.w_id && b.w_id != r.w_id[k])
      out.push_back(fmt::format("id {}: the file's W_id {} ticks is not {}", b.id, text(b.w_id),
                                text(r.w_id[k])));
  }
  if (file.w_id && file.w_id != r.family_w_id)
    out.push_back(fmt::format("the file's family W_id {} ticks is not {}", text(file.w_id),
                              text(r.family_w_id)));
  if (file.margin) {
    const bool same = r.margin && file.margin->tolerance == r.margin->tolerance &&
                      file.margin->attained == r.margin->attained;
    if (!same)
      out.push_back(fmt::format(
          "the file's margin {} ticks{} is not {}", text(file.margin->tolerance),
          file.margin->attained ? "" : " (not attained)",
          r.margin ? fmt::format("{} ticks{}",
                                 r.margin->tolerance ? to_string(*r.margin->tolerance) : "unbounded",
                                 r.margin->attained ? "" : " (not attained)")
                   : std::string("none (not identified)")));
  }
  return out;
}

bool check_passes(const check_report& c) {
  return c.result.within_limits && c.result.distinct && c.result.identified && c.disagreements.empty();
}

json check_json(const check_report& c) {
  const search::family_check& r = c.result;
  json out = json::make_object();
  out.set("family", c.path).set("units", units_json(c.units));
  out.set("window", c.request.window
                        ? json::make_object()
                              .set("from", exact_json(c.request.window->from))
                              .set("to", exact_json(c.request.window->to))
                        : json("default: one period of W above each code's longest gap"));
  json beacons = json::make_array();
  for (std::size_t k = 0; k < r.beacons.size(); ++k) {
    const search::beacon_check& b = r.beacons[k];
    json v = json::make_array();
    for (const std::string& s : b.violations) v.push(s);
    beacons.push(json::make_object()
                     .set("id", c.file.beacons[k].id)
                     .set("bits", b.bits)
                     .set("necklace", search::to_bits(b.necklace, b.length))
                     .set("within_limits", b.violations.empty())
                     .set("violations", v)
                     .set("worst", exact_json(b.worst))
                     .set("worst_approx", b.worst.to_double())
                     .set("mean", exact_json(b.mean))
                     .set("mean_approx", to_double(b.mean)));
  }
  out.set("beacons", beacons);
  out.set("within_limits", r.within_limits).set("distinct_under_rotation", r.distinct);
  json rotations = json::make_array();
  for (auto [i, j] : r.rotations)
    rotations.push(json::make_array().push(c.file.beacons[i].id).push(c.file.beacons[j].id));
  out.set("rotation_pairs", rotations).set("rotation_pair_count", r.rotation_pairs);
  out.set("min_cyclic_distance", r.min_distance ? json(*r.min_distance) : json());
  out.set("constant_weight", r.constant_weight);
  out.set("worst", exact_json(r.worst)).set("worst_approx", r.worst.to_double());
  out.set("mean", exact_json(r.mean)).set("mean_approx", to_double(r.mean));
  json d = json::make_array();
  for (const std::string& s : c.disagreements) d.push(s);
  out.set("file_scores_agree", c.disagreements.empty()).set("file_score_disagreements", d);
  json rank = json::make_object().set("ranked", r.ranked);
  if (r.ranked) {
    rank.set("rank", r.rank).set("beyond_top", r.rank_beyond_top).set("top", c.request.top);
    rank.set("ties_optimum", r.ties_optimum).set("partial", r.partial);
    rank.set("constant_weight", c.request.constant_weight)
        .set("min_distance", c.request.min_distance);
    if (r.optimum)
      rank.set("optimum", json::make_object()
                              .set("codes", family_codes_json(*r.optimum))
                              .set("worst", exact_json(r.optimum->worst))
                              .set("mean", exact_json(r.optimum->mean))
                              .set("ties", r.optimum->ties.str()));
  } else {
    rank.set("reason", r.not_ranked);
  }
  auto opt = [](const std::optional<rational>& v) { return v ? exact_json(*v) : json(); };
  json w_ids = json::make_array();
  for (const auto& w : r.w_id) w_ids.push(opt(w));
  const rational& tick_us = c.units.tick_us();
  json overridden = json::make_array();
  for (const std::string& o : c.overridden) overridden.push(o);
  out.set("identification",
          json::make_object()
              .set("timing", timing_model_json(c.request.timing, tick_us))
              .set("identify_from_ticks", opt(c.request.identify_from))
              .set("w_id_ticks", w_ids)
              .set("family_w_id_ticks", opt(r.family_w_id))
              .set("identified", r.identified)
              .set("margin", r.margin ? json::make_object()
                                            .set("tolerance_ticks", opt(r.margin->tolerance))
                                            .set("tolerance_us",
                                                 r.margin->tolerance
                                                     ? exact_json(*r.margin->tolerance * tick_us)
                                                     : json())
                                            .set("attained", r.margin->attained)
                                      : json()));
  out.set("overridden", overridden);
  out.set("rank", rank).set("passes", check_passes(c));
  return out;
}

std::string check_text(const check_report& c, const text_style& style) {
  const search::family_check& r = c.result;
  std::string out = fmt::format("family    {} ({} beacons)\n", c.path, r.beacons.size());
  out += fmt::format("units     {}\n", units_text(c.units));
  out += fmt::format(
      "limits    ON runs {}..{} bits, OFF runs {}..{} bits\n", r.runs.min_on,
      r.runs.max_on >= search::max_length ? std::string("any") : std::to_string(r.runs.max_on),
      r.runs.min_off,
      r.runs.max_off >= search::max_length ? std::string("any") : std::to_string(r.runs.max_off));
  out += c.request.window
             ? fmt::format("window    W in [{}, {}] ticks\n", to_string(c.request.window->from),
                           to_string(c.request.window->to))
             : "window    one period of W above each code's longest gap\n";
  // The beacons as a table (decimals; the exact values in columns of their own under
  // --exact), then each beacon's broken limits.
  std::vector<text_column> columns{{"id"}, {"code", false}, {"worst ticks^2"}, {"mean ticks^2"}};
  if (style.exact) {
    columns.push_back({"worst (exact ticks^2)", false});
    columns.push_back({"mean (exact ticks^2)", false});
  }
  columns.push_back({"limits", false});
  std::vector<std::vector<std::string>> rows;
  for (std::size_t k = 0; k < r.beacons.size(); ++k) {
    const search::beacon_check& b = r.beacons[k];
    std::vector<std::string> row{std::to_string(c.file.beacons[k].id), b.bits,
                                 text_number(b.worst, {}), text_number(b.mean, {})};
    if (style.exact) {
      row.push_back(exact(b.worst));
      row.push_back(exact(b.mean));
    }
    row.push_back(b.violations.empty() ? "within limits" : "BREAKS LIMITS");
    rows.push_back(std::move(row));
  }
  out += text_table(std::move(columns), std::move(rows), "  ");
  for (std::size_t k = 0; k < r.beacons.size(); ++k)
    for (const std::string& v : r.beacons[k].violations)
      out += fmt::format("  id {}: {}\n", c.file.beacons[k].id, v);
  if (r.distinct) out += "rotation  distinct: no code is a rotation of another\n";
  for (auto [i, j] : r.rotations)
    out += fmt::format("rotation  NOT DISTINCT: ids {} and {} are rotations of each other\n",
                       c.file.beacons[i].id, c.file.beacons[j].id);
  if (r.rotation_pairs > r.rotations.size())
    out += fmt::format("rotation  ... {} pairs of rotations in all ({} listed)\n", r.rotation_pairs,
                       r.rotations.size());
  out += r.min_distance
             ? fmt::format("distance  least cyclic Hamming distance {}\n", *r.min_distance)
             : "distance  n/a (one code, or codes of different lengths)\n";
  out += fmt::format("scores    worst {}  mean {} (ticks^2){}\n", text_number(r.worst, style),
                     text_number(r.mean, style), r.constant_weight ? ", constant weight" : "");
  const rational& tick_us = c.units.tick_us();
  out += fmt::format("timing    {}\n", timing_model_text(c.request.timing, tick_us));
  out += fmt::format("W_id      {}\n", r.family_w_id ? quantity_text(*r.family_w_id, c.units)
                                                    : std::string("never (some code is never identified)"));
  if (c.request.identify_from) {
    out += fmt::format("identify  from {}: {}\n", quantity_text(*c.request.identify_from, c.units),
                       r.identified ? "every code identified" : "NOT every code identified");
    if (r.margin)
      out += fmt::format(
          "margin    {}\n",
          r.margin->tolerance
              ? fmt::format("{} us{} (every code identified from {} ticks for any --tolerance-us "
                            "below it, none above)",
                            to_decimal(*r.margin->tolerance * tick_us),
                            r.margin->attained ? ", attained" : ", not attained",
                            to_string(*c.request.identify_from))
              : std::string("unbounded (no tolerance breaks identification)"));
  }
  for (const std::string& o : c.overridden)
    out += fmt::format("override  {} (the option replaces the file's design)\n", o);
  for (const std::string& d : c.disagreements) out += fmt::format("file      DISAGREES: {}\n", d);
  if (!r.ranked) {
    out += fmt::format("rank      not ranked: {}\n", r.not_ranked);
  } else {
    const int length = r.beacons.front().length;
    const search::length_range lengths = c.request.lengths.value_or(search::length_range{length, length});
    std::string constraints =
        lengths.from == lengths.to
            ? fmt::format("{} codes of {} bits", r.beacons.size(), length)
            : fmt::format("{} codes, one length in {}..{} bits", r.beacons.size(), lengths.from,
                          lengths.to);
    if (c.request.identify_from) constraints += ", identified";
    if (c.request.constant_weight) constraints += ", constant weight";
    if (c.request.min_distance > 1)
      constraints += fmt::format(", cyclic distance >= {}", c.request.min_distance);
    if (r.rank_beyond_top)
      out += fmt::format("rank      beyond the best {} classes of the exhaustive search ({})\n",
                         c.request.top, constraints);
    else
      out += fmt::format("rank      {} of the exhaustive search ({}){}{}\n", r.rank, constraints,
                         r.ties_optimum ? ": optimal" : "", r.partial ? " (partial search)" : "");
    if (r.optimum) {
      std::string codes;
      for (const search::scored_code& s : r.optimum->codes)
        codes += (codes.empty() ? "" : " ") + search::to_bits(s.bits, s.length);
      out += fmt::format("optimum   worst {}  mean {}  ({} famil{}), e.g. {}\n",
                         text_number(r.optimum->worst, style), text_number(r.optimum->mean, style),
                         r.optimum->ties.str(), r.optimum->ties == 1 ? "y" : "ies", codes);
    }
  }
  if (!check_passes(c))
    out += "verdict   FAILS: see above\n";
  else if (r.partial)
    out += "verdict   INCOMPLETE: within the receiver limits and distinct under rotation, but "
           "the rank search was stopped\n";
  else
    out += "verdict   OK: within the receiver limits and distinct under rotation\n";
  if (!style.exact)
    out += "(scores to 6 digits; --exact shows the exact rationals, as JSON has them)\n";
  return out;
}

}  // namespace beams::output
