// beams-design search: the best code families, ranked with exact scores, and the Pareto front.
#include <fmt/format.h>

#include <cstdio>
#include <numeric>
#include <optional>

#include "beams/error.hpp"
#include "beams/field.hpp"
#include "beams/field_file.hpp"
#include "beams/field_plot.hpp"
#include "beams/search/search.hpp"
#include "cli/commands.hpp"
#include "cli/output_files.hpp"
#include "cli/family_options.hpp"
#include "cli/field_options.hpp"
#include "cli/search_options.hpp"
#include "cli/unit_options.hpp"
#include "output/field_output.hpp"
#include "output/search_output.hpp"

namespace beams::cli {

namespace {

/// "--count-ties 100" means "--count-ties=100": the optional LIMIT may follow as its own word.
std::vector<std::string> join_count_ties(arguments args) {
  std::vector<std::string> out(args.begin(), args.end());
  for (std::size_t k = 0; k + 1 < out.size(); ++k)
    if (out[k] == "--count-ties" && !out[k + 1].empty() &&
        out[k + 1].find_first_not_of("0123456789") == std::string::npos) {
      out[k] += "=" + out[k + 1];
      out.erase(out.begin() + static_cast<std::ptrdiff_t>(k) + 1);
    }
  return out;
}

/// The options the field file gives under --field (its family's symbol timing, its turret,
/// its timing model, the window range and identification from the field's windows).
void refuse_with_field(const po::variables_map& values) {
  for (const char* name :
       {"t1-us", "t0-us", "tick-us", "t1", "t0", "turret-rps", "turret-period-us", "turret-period",
        "tolerance-us", "tolerance-rel", "mark-excess-us", "window-range", "window-range-us",
        "window-range-deg", "identify-from", "identify-from-us", "identify-from-deg",
        "no-identify", "save-rank"})
    if (values.count(name) && !values[name].defaulted())
      throw input_error(fmt::format(
          "give --{} or --field, not both: the field file gives the symbol timing (its family's), "
          "the turret speed, the timing model, and the window range with identification from "
          "its narrow end",
          name));
}

/// What search --field computes: the search over the field's window range, then (unless it
/// was stopped or found nothing) the assignment of its best family to the beacons and the map.
struct field_design {
  search::search_result search;
  std::optional<field_file> designed;
  std::optional<field_assignment> assignment;
  std::optional<field_evaluation> map;
  std::optional<field_monte_carlo> monte_carlo;  ///< with --monte-carlo, on a complete map
  bool partial = false;
};

/// search --field after the settings are read: the search, the assignment of its best family
/// to the field's beacons, the map under it; --save writes the family as search --save does.
int run_field_design(const po::variables_map& values, arguments args, const loaded_field& field,
                     const field_window_span& span, const search::search_settings& settings,
                     const output_choice& output) {
  const field_design d = long_run(values, [&](const run_control& control) {
    field_design r;
    r.search = search::run_search(settings, control);
    r.partial = r.search.partial;
    if (r.partial || r.search.families.ranked.empty()) return r;
    const family_file found = family_from_search(
        r.search, 1, provenance_of("search", args, fmt::format("search --field '{}' rank 1", field.path)));
    // The found family's codes in order (IDs 1..N on the first beacons), then the best order.
    std::vector<std::size_t> in_order(field.file.model.beacons.size());
    std::iota(in_order.begin(), in_order.end(), std::size_t{0});
    field_file designed = with_family(field.file, found, in_order);
    r.assignment = assign_field_codes(designed.model, field.grid, control);
    r.designed = with_family(designed, found, r.assignment->codes);
    r.map = evaluate_field(r.designed->model, field.grid, control);
    const std::optional<monte_carlo_request> mc = read_monte_carlo(values);
    if (mc && !r.map->partial)
      r.monte_carlo = monte_carlo_field(r.designed->model, *r.map, mc->draws, mc->seed, control);
    r.partial = r.assignment->partial || r.map->partial || (r.monte_carlo && r.monte_carlo->partial);
    return r;
  });
  if (values.count("plot") && d.map)
    write_file_option(values["plot"].as<std::string>(),
                      plot_field_svg(d.designed->model, *d.map,
                                     field_plot_look(*d.designed, field.path, *d.map)),
                      "--plot");
  if (values.count("save") && !d.search.families.ranked.empty()) {
    const family_file saved = family_from_search(
        d.search, 1,
        provenance_of("search", args,
                      fmt::format("search --field '{}' rank 1{}", field.path,
                                  d.search.partial ? " (partial run)" : "")));
    write_file_option(values["save"].as<std::string>(), family_json(saved).dump() + "\n", "--save");
  }
  std::optional<output::assign_report> assign;
  std::optional<output::field_report> map;
  if (d.assignment && d.map) {
    assign = output::assign_report{.source = field.path, .file = &*d.designed,
                                   .assignment = &*d.assignment,
                                   .baseline = "the found family's codes in order"};
    map = output::field_report{.source = field.path, .file = &*d.designed, .evaluation = &*d.map,
                               .worst_exact = worst_point_exact(d.designed->model, *d.map),
                               .monte_carlo = d.monte_carlo ? &*d.monte_carlo : nullptr};
  }
  const output::field_design_report report{.source = field.path, .span = span,
                                           .beacons = field.file.model.beacons.size(),
                                           .assignment = assign ? &*assign : nullptr,
                                           .map = map ? &*map : nullptr,
                                           .search_partial = d.search.partial};
  if (output.format == output_format::json)
    print(output::field_design_json(report, output::search_json(d.search)).dump() + "\n");
  else
    print(output::search_text(d.search, output.style) + "\n" + output::field_design_text(report));
  return d.partial ? 1 : 0;
}

}  // namespace

int run_search(arguments raw_args) {
  const std::vector<std::string> joined = join_count_ties(raw_args);
  const arguments args(joined);
  po::options_description options("search options");
  options.add_options()("ncodes", po::value<int>(),
                        "codes per family (N >= 1; required, except with --field: its beacons)")(
      "length", po::value<long long>(),
      "code length in bits (default: a range, see --length-range)")(
      "length-range", po::value<std::string>(),
      "lengths A:B in bits (default: shortest length with N candidates to 2N+2; under "
      "identification, to the longest the clique search takes)")(
      "constant-weight", po::bool_switch(), "every code of a family has the same number of ones")(
      "min-distance", po::value<int>()->default_value(0),
      "least cyclic Hamming distance between two codes")(
      "count-ties", po::value<std::string>()->implicit_value("0"),
      "[LIMIT] count the families tied with each one shown exactly (stop at LIMIT; 0: no limit); "
      "under pairwise constraints the default shows only the ties the search saw (\">= k\")")(
      "top", po::value<int>()->default_value(10), "ranks to print")(
      "include-repeats", po::bool_switch(),
      "rank a family whose codes all repeat a family of a searched length (r^k) as a family of "
      "its own (default: its root family ranks in its place; the search covers both)")(
      "front-axis", po::value<std::string>()->default_value("wid"),
      "the Pareto front's third axis beside (worst, mean): wid (W_id, narrower is better) or "
      "margin (the timing margin from the narrowest window, larger is better)")(
      "save", po::value<std::string>(),
      "also write the family of rank --save-rank as a family file (JSON) for --family FILE")(
      "save-rank", po::value<int>()->default_value(1), "the rank --save writes");
  add_output_options(options, "table", "table|json|csv|md|header");
  add_limit_options(options);
  add_operating_range_options(options, "one period above each code's longest gap");
  add_long_run_options(options);
  add_field_options(options,
                    "design for a field file: the window range from its windows (the narrowest "
                    "to the widest W_b), identification from the narrow end, its family's "
                    "timing, turret and timing model; the best family's codes are then assigned "
                    "to its beacons and the map printed");
  add_monte_carlo_options(options);
  options.add_options()("plot", po::value<std::string>(),
                        "with --field: also draw the map of the designed layout (plot field) to "
                        "this SVG file");
  po::variables_map values;
  if (!parse("search",
             "--ncodes N [--length L | --length-range A:B] [options]\n"
             "       beams-design search --field FILE [--grid-mm G] [--ncodes N] [--plot MAP.svg]\n"
             "                    [--monte-carlo N [--seed S]] [options]\n\nUnits: symbols and "
             "receiver limits in us (BeAMS defaults), or symbols in ticks (--t1/--t0);\nwindows "
             "in ticks, us or degrees; scores sigma^2 in ticks^2 with us^2 (deg^2 given a turret "
             "speed) beside.",
             options, args, values))
    return 0;
  const output_choice output =
      read_output(values, {output_format::text, output_format::json, output_format::csv,
                           output_format::md, output_format::header});
  const output_format format = output.format;
  std::optional<loaded_field> field;
  std::optional<field_window_span> span;
  if (values.count("field")) {
    refuse_with_field(values);
    if (format != output_format::text && format != output_format::json)
      throw input_error("search --field prints text or json (--format text|json)");
    field = read_field(values);
    span = field_window_range(field->file.model, field->grid);
    if (!span)
      throw input_error(fmt::format("invalid --field '{}': no beacon is seen from any grid point "
                                    "(the window law gives W = 0 everywhere): no window to design for",
                                    field->path));
    (void)read_monte_carlo(values);  // its errors before the work
    if (values.count("plot")) check_output_file("--plot", values["plot"].as<std::string>());
  } else if (values.count("grid-mm") || values.count("plot") || values.count("monte-carlo") ||
             values.count("seed")) {
    throw input_error(fmt::format("{} needs --field FILE",
                                  values.count("grid-mm")  ? "--grid-mm"
                                  : values.count("plot")   ? "--plot"
                                  : values.count("seed")   ? "--seed"
                                                           : "--monte-carlo"));
  } else if (!values.count("ncodes")) {
    throw input_error("missing --ncodes N (codes per family), or --field FILE");
  }
  search::search_settings settings;
  settings.limits = field ? limits_from(values, field->file.family.timing) : limits_from(values);
  settings.query.ncodes = values.count("ncodes")
                              ? values["ncodes"].as<int>()
                              : static_cast<int>(field->file.model.beacons.size());
  if (field) {
    const std::size_t beacons = field->file.model.beacons.size();
    if (settings.query.ncodes < static_cast<int>(beacons))
      throw input_error(fmt::format("invalid --ncodes {}: the field has {} beacons, each needs its "
                                    "own code",
                                    settings.query.ncodes, beacons));
    if (beacons > max_assign_beacons)
      throw input_error(fmt::format("invalid --field '{}': {} beacons, the exact assignment takes "
                                    "at most {}",
                                    field->path, beacons, max_assign_beacons));
  }
  settings.query.constant_weight = values["constant-weight"].as<bool>();
  settings.query.min_distance = values["min-distance"].as<int>();
  settings.query.top = values["top"].as<int>();
  settings.include_repeats = values["include-repeats"].as<bool>();
  if (const std::string& axis = values["front-axis"].as<std::string>(); axis == "margin")
    settings.front = search::front_axis::margin;
  else if (axis != "wid")
    throw input_error(
        fmt::format("invalid --front-axis '{}': expected wid or margin", axis));
  if (values.count("count-ties")) {
    const std::string text = values["count-ties"].as<std::string>();
    settings.query.count_ties = true;
    if (text.empty() || text.size() > 19 ||
        text.find_first_not_of("0123456789") != std::string::npos)
      throw input_error(fmt::format(
          "invalid --count-ties '{}': expected a limit of families >= 0 (0: no limit)", text));
    settings.query.tie_limit = std::stoull(text);
  }
  if (values.count("length") && values.count("length-range"))
    throw input_error("give --length or --length-range, not both");
  if (values.count("length")) {
    const int length = search::checked_length(values["length"].as<long long>(), "--length");
    settings.lengths = search::length_range{length, length};
  }
  if (values.count("length-range"))
    settings.lengths = search::parse_length_range(values["length-range"].as<std::string>());
  if (field) {
    // docs/field.md: the range the field needs, every code identified from its narrow end.
    const field_model& m = field->file.model;
    settings.window = search::window_option{span->min_ticks, span->max_ticks};
    settings.identify_from = span->min_ticks;
    settings.turret = m.units.turret();
    settings.timing = m.timing;
    settings.min_margin = read_min_margin(values, m.units);
  } else {
    const search::operating_range range = read_operating_range(values);
    settings.window = range.window;
    settings.identify_from = range.identify_from;
    settings.turret = range.turret;
    settings.turret_fast = range.turret_fast;
    if (range.timing) settings.timing = *range.timing;
    settings.min_margin = range.min_margin;
  }
  // Everything the output needs is checked before the work starts.
  const int rank = values["save-rank"].as<int>();
  if (!values["save-rank"].defaulted() && !values.count("save"))
    throw input_error("--save-rank needs --save FILE");
  if (rank < 1) throw input_error(fmt::format("invalid --save-rank {}: must be >= 1", rank));
  if (rank > settings.query.top)
    throw input_error(fmt::format("invalid --save-rank {}: above --top {}, the ranks computed",
                                  rank, settings.query.top));
  if (values.count("save")) check_output_file("--save", values["save"].as<std::string>());
  if (field) return run_field_design(values, args, *field, *span, settings, output);
  const search::search_result result =
      long_run(values, [&](const run_control& control) { return search::run_search(settings, control); });
  if (values.count("save")) {
    const family_file saved = family_from_search(
        result, static_cast<std::size_t>(rank),
        provenance_of(
            "search", args,
            fmt::format("search rank {}{}", rank, result.partial ? " (partial run)" : "")));
    write_file_option(values["save"].as<std::string>(), family_json(saved).dump() + "\n", "--save");
  }
  switch (format) {
    case output_format::json:
      print(output::search_json(result).dump() + "\n");
      break;
    case output_format::csv:
      print(output::search_csv(result));
      break;
    case output_format::md:
      print(output::search_markdown(result));
      break;
    case output_format::header:
      print(output::search_c_header(result));
      break;
    default:
      print(output::search_text(result, output.style));
      break;
  }
  return result.partial ? 1 : 0;
}

}  // namespace beams::cli
