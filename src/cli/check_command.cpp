// beams-design check: validates a user's family against receiver limits and the exhaustive optimum.
#include <fmt/format.h>

#include "beams/error.hpp"
#include "beams/search/check.hpp"
#include "cli/commands.hpp"
#include "cli/family_options.hpp"
#include "cli/search_options.hpp"
#include "cli/unit_options.hpp"
#include "output/check_output.hpp"

namespace beams::cli {

int run_check(arguments args) {
  po::options_description options("check options");
  options.add_options()("family", po::value<std::string>()->required(),
                        "the family file to check (search --save, verify --save, or your own)");
  add_limit_options(options, false);
  add_turret_speed_options(options, "for --window-range-deg");
  add_quantity_range_option(options, "window-range",
                            "window widths scored (default: the file's, else one period above "
                            "each code's longest gap)");
  add_quantity_option(options, "identify-from",
                      "every code identified from this window width on (default: the file's "
                      "design, else none)");
  add_timing_model_options(options);
  options.add_options()("no-identify", po::bool_switch(),
                        "no identification requirement, even if the file's design has one")(
      "length-range", po::value<std::string>(),
      "lengths A:B to rank among (default: the file's design, else the family's own length)")(
      "constant-weight", po::bool_switch(),
      "rank against constant-weight families only (default: the file's design)")(
      "min-distance", po::value<int>(),
      "rank against families with at least this cyclic Hamming distance (default: the file's "
      "design, else 0)")("top", po::value<int>()->default_value(20),
                         "ranks of the exhaustive search to compare with");
  add_output_options(options, "text", "text|json");
  add_long_run_options(options);
  po::variables_map values;
  if (!parse("check",
             "--family FILE [limits] [--window-range A:B] [options]\n\nUnits: the symbol timing "
             "comes from the file; receiver limits in us (BeAMS defaults);\nwindows in ticks, us "
             "or degrees; scores sigma^2 in ticks^2. Exit status 1 when the family breaks\nthe "
             "limits or two codes are rotations of each other.",
             options, args, values))
    return 0;
  const output_choice output = read_output(values, {output_format::text, output_format::json});
  const output_format format = output.format;
  output::check_report c;
  c.path = values["family"].as<std::string>();
  c.file = load_family(c.path);
  const unit_choice speeds = read_units(values);
  c.units = unit_system(c.file.timing, speeds.units.turret());
  c.request.limits = limits_from(values, c.file.timing);
  // The constraints the family was designed under (the file's design), each overridden by
  // its option; the report lists those that were.
  const family_design& design = c.file.design;
  c.request.timing = design.timing;
  if (auto timing = read_timing_model(values, c.file.timing.tick_us)) {
    c.request.timing = *timing;
    c.overridden.push_back("timing model");
  }
  c.request.identify_from = design.identify_from;
  if (values["no-identify"].as<bool>()) {
    if (has_quantity(values, "identify-from"))
      throw input_error("give --identify-from or --no-identify, not both");
    c.request.identify_from.reset();
    if (design.identify_from) c.overridden.push_back("identification (--no-identify)");
  } else if (has_quantity(values, "identify-from")) {
    c.request.identify_from = read_quantity(values, "identify-from", speeds.fast_units());
    c.overridden.push_back("identify_from");
  }
  if (design.length_from && design.length_to)
    c.request.lengths = search::length_range{*design.length_from, *design.length_to};
  if (values.count("length-range")) {
    c.request.lengths = search::parse_length_range(values["length-range"].as<std::string>());
    c.overridden.push_back("lengths");
  }
  for (const family_beacon& b : c.file.beacons) c.request.bits.push_back(b.bits);
  if (auto range = read_quantity_range(values, "window-range", c.units)) {
    if (!range->from || !range->to)
      throw input_error("invalid --window-range: expected A:B with both ends");
    c.request.window = search::window_option{*range->from, *range->to};
  } else if (c.file.window_from && c.file.window_to) {
    c.request.window = search::window_option{*c.file.window_from, *c.file.window_to};
  }
  c.request.constant_weight = design.constant_weight || values["constant-weight"].as<bool>();
  if (values["constant-weight"].as<bool>() && !design.constant_weight)
    c.overridden.push_back("constant weight");
  c.request.min_distance = design.min_distance;
  if (values.count("min-distance")) {
    c.request.min_distance = values["min-distance"].as<int>();
    c.overridden.push_back("min_distance");
  }
  c.request.top = values["top"].as<int>();
  if (c.request.top < 1)
    throw input_error(fmt::format("invalid --top {}: must be >= 1", c.request.top));
  c.result = long_run(
      values, [&](const run_control& control) { return search::check_family(c.request, control); });
  // Scores recorded in the file must be the ones computed here (same timing and range).
  const bool same_range = !values.count("window-range") && !values.count("window-range-us") &&
                          !values.count("window-range-deg");
  if (same_range) c.disagreements = output::file_score_disagreements(c.file, c.result);
  // The identification numbers the file states must be the ones computed under its design.
  if (c.request.timing == design.timing && c.request.identify_from == design.identify_from) {
    const auto more = output::file_identification_disagreements(c.file, c.result);
    c.disagreements.insert(c.disagreements.end(), more.begin(), more.end());
  }
  print(format == output_format::json ? output::check_json(c).dump() + "\n"
                                      : output::check_text(c, output.style));
  return output::check_passes(c) && !c.result.partial ? 0 : 1;
}

}  // namespace beams::cli
