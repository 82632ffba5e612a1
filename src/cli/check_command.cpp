// beams-design check: validates a user's family against receiver limits and the exhaustive optimum.
#include <fmt/format.h>

#include "beams/error.hpp"
#include "beams/search/check.hpp"
#include "cli/commands.hpp"
#include "cli/family_options.hpp"
#include "cli/search_options.hpp"
#include "output/units_output.hpp"

namespace beams::cli {

namespace {

struct checked {
  std::string path;
  family_file file;
  unit_system units;
  search::family_check result;
  search::check_request request;
  bool file_scores_agree = true;
  std::vector<std::string> disagreements;
};

bool passes(const checked& c) {
  return c.result.within_limits && c.result.distinct;
}

json family_codes_json(const search::family& f) {
  json codes = json::make_array();
  for (const search::scored_code& s : f.codes) codes.push(search::to_bits(s.bits, s.length));
  return codes;
}

std::string check_json(const checked& c) {
  const search::family_check& r = c.result;
  json out = json::make_object();
  out.set("family", c.path).set("units", output::units_json(c.units));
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
  out.set("rotation_pairs", rotations);
  out.set("min_cyclic_distance", r.min_distance ? json(*r.min_distance) : json());
  out.set("constant_weight", r.constant_weight);
  out.set("worst", exact_json(r.worst)).set("worst_approx", r.worst.to_double());
  out.set("mean", exact_json(r.mean)).set("mean_approx", to_double(r.mean));
  json d = json::make_array();
  for (const std::string& s : c.disagreements) d.push(s);
  out.set("file_scores_agree", c.file_scores_agree).set("file_score_disagreements", d);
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
  out.set("rank", rank).set("passes", passes(c));
  return out.dump() + "\n";
}

std::string check_text(const checked& c) {
  const search::family_check& r = c.result;
  std::string out = fmt::format("family    {} ({} beacons)\n", c.path, r.beacons.size());
  out += fmt::format("units     {}\n", output::units_text(c.units));
  out += fmt::format(
      "limits    ON runs {}..{} bits, OFF runs {}..{} bits\n", r.runs.min_on,
      r.runs.max_on >= search::max_length ? std::string("any") : std::to_string(r.runs.max_on),
      r.runs.min_off,
      r.runs.max_off >= search::max_length ? std::string("any") : std::to_string(r.runs.max_off));
  out += c.request.window
             ? fmt::format("window    W in [{}, {}] ticks\n", to_string(c.request.window->from),
                           to_string(c.request.window->to))
             : "window    one period of W above each code's longest gap\n";
  for (std::size_t k = 0; k < r.beacons.size(); ++k) {
    const search::beacon_check& b = r.beacons[k];
    out += fmt::format("  id {:<4} {}  worst {}  mean {}  {}\n", c.file.beacons[k].id, b.bits,
                       exact_text(b.worst), exact_text(b.mean),
                       b.violations.empty() ? "within limits" : "BREAKS LIMITS");
    for (const std::string& v : b.violations) out += fmt::format("           {}\n", v);
  }
  if (r.distinct) out += "rotation  distinct: no code is a rotation of another\n";
  for (auto [i, j] : r.rotations)
    out += fmt::format("rotation  NOT DISTINCT: ids {} and {} are rotations of each other\n",
                       c.file.beacons[i].id, c.file.beacons[j].id);
  out += r.min_distance
             ? fmt::format("distance  least cyclic Hamming distance {}\n", *r.min_distance)
             : "distance  n/a (one code, or codes of different lengths)\n";
  out += fmt::format("scores    worst {}  mean {} (ticks^2){}\n", exact_text(r.worst),
                     exact_text(r.mean), r.constant_weight ? ", constant weight" : "");
  for (const std::string& d : c.disagreements) out += fmt::format("file      DISAGREES: {}\n", d);
  if (!r.ranked) {
    out += fmt::format("rank      not ranked: {}\n", r.not_ranked);
  } else {
    std::string constraints =
        fmt::format("{} codes of {} bits", r.beacons.size(), r.beacons.front().length);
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
                         exact_text(r.optimum->worst), exact_text(r.optimum->mean),
                         r.optimum->ties.str(), r.optimum->ties == 1 ? "y" : "ies", codes);
    }
  }
  out += passes(c) ? "verdict   OK: within the receiver limits and distinct under rotation\n"
                   : "verdict   FAILS: see above\n";
  return out;
}

}  // namespace

int run_check(arguments args) {
  po::options_description options("check options");
  options.add_options()("family", po::value<std::string>()->required(),
                        "the family file to check (search --save, verify --save, or your own)");
  add_limit_options(options, false);
  add_turret_speed_options(options, "for --window-range-deg");
  add_quantity_range_option(options, "window-range",
                            "window widths scored (default: the file's, else one period above "
                            "each code's longest gap)");
  options.add_options()("constant-weight", po::bool_switch(),
                        "rank against constant-weight families only")(
      "min-distance", po::value<int>()->default_value(0),
      "rank against families with at least this cyclic Hamming distance")(
      "top", po::value<int>()->default_value(20), "ranks of the exhaustive search to compare with")(
      "format", po::value<std::string>()->default_value("text"), "text|json");
  add_long_run_options(options);
  po::variables_map values;
  if (!parse("check",
             "--family FILE [limits] [--window-range A:B] [options]\n\nUnits: the symbol timing "
             "comes from the file; receiver limits in us (BeAMS defaults);\nwindows in ticks, us "
             "or degrees; scores sigma^2 in ticks^2. Exit status 1 when the family breaks\nthe "
             "limits or two codes are rotations of each other.",
             options, args, values))
    return 0;
  const output_format format =
      parse_format(values["format"].as<std::string>(), {output_format::text, output_format::json});
  checked c;
  c.path = values["family"].as<std::string>();
  c.file = load_family(c.path);
  c.units = unit_system(c.file.timing, read_units(values).units.turret());
  c.request.limits = limits_from(values, c.file.timing);
  for (const family_beacon& b : c.file.beacons) c.request.bits.push_back(b.bits);
  if (auto range = read_quantity_range(values, "window-range", c.units)) {
    if (!range->from || !range->to)
      throw input_error("invalid --window-range: expected A:B with both ends");
    c.request.window = search::window_option{*range->from, *range->to};
  } else if (c.file.window_from && c.file.window_to) {
    c.request.window = search::window_option{*c.file.window_from, *c.file.window_to};
  }
  c.request.constant_weight = values["constant-weight"].as<bool>();
  c.request.min_distance = values["min-distance"].as<int>();
  c.request.top = values["top"].as<int>();
  if (c.request.top < 1)
    throw input_error(fmt::format("invalid --top {}: must be >= 1", c.request.top));
  c.result = long_run(
      values, [&](const run_control& control) { return search::check_family(c.request, control); });
  // Scores recorded in the file must be the ones computed here (same timing and range).
  const bool same_range = !values.count("window-range") && !values.count("window-range-us") &&
                          !values.count("window-range-deg");
  if (same_range) {
    for (std::size_t k = 0; k < c.file.beacons.size(); ++k) {
      const family_beacon& b = c.file.beacons[k];
      if (b.worst && *b.worst != c.result.beacons[k].worst)
        c.disagreements.push_back(fmt::format("id {}: the file's worst {} is not {}", b.id,
                                              b.worst->to_string(),
                                              c.result.beacons[k].worst.to_string()));
      if (b.mean && *b.mean != c.result.beacons[k].mean)
        c.disagreements.push_back(fmt::format("id {}: the file's mean {} is not {}", b.id,
                                              to_string(*b.mean),
                                              to_string(c.result.beacons[k].mean)));
    }
    if (c.file.worst && *c.file.worst != c.result.worst)
      c.disagreements.push_back(fmt::format("the file's family worst {} is not {}",
                                            c.file.worst->to_string(), c.result.worst.to_string()));
    if (c.file.mean && *c.file.mean != c.result.mean)
      c.disagreements.push_back(fmt::format("the file's family mean {} is not {}",
                                            to_string(*c.file.mean), to_string(c.result.mean)));
  }
  c.file_scores_agree = c.disagreements.empty();
  print(format == output_format::json ? check_json(c) : check_text(c));
  return passes(c) && c.file_scores_agree && !c.result.partial ? 0 : 1;
}

}  // namespace beams::cli
