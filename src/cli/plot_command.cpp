// beams-design plot curve|support: SVG pictures of the exact curve and of the joint support.
#include <fmt/format.h>

#include "beams/error.hpp"
#include "beams/field_plot.hpp"
#include "beams/identification_plot.hpp"
#include "beams/plot.hpp"
#include "cli/commands.hpp"
#include "cli/output_files.hpp"
#include "cli/identification_options.hpp"
#include "cli/family_options.hpp"
#include "cli/unit_options.hpp"
#include "cli/field_options.hpp"
#include "cli/search_options.hpp"

namespace beams::cli {

namespace {

constexpr const char* plot_usage =
    "usage: beams-design plot curve (--code C | --family FILE [--id K]) [--from A] [--to B] "
    "[--output FILE]\n"
    "       (--family FILE without --id: every code of the family in one figure)\n"
    "       beams-design plot support (--code C | --family FILE [--id K]) --window W [--output "
    "FILE]\n"
    "       beams-design plot identify --family CODES... [--from A] [--to B] [--output FILE]\n"
    "       beams-design plot field --field FILE [--grid-mm G] [--output FILE]\n\n"
    "  curve    sigma^2(W) with the bound sum(g^3)/(6P) and the case bands (report Figures 14-18)\n"
    "  support  the joint support of (er, ef) at one window (report Tables 2 and 4)\n"
    "  identify P_id(W) and sigma^2_id(W) over sigma^2(W), one panel per code of a family\n"
    "  field    the field map: position sigma (heatmap, contours), no-fix and collision regions,\n"
    "           the beacons, and the identified-beacon counts\n\n"
    "Units: symbols default to BeAMS (30.8 us = 308 ticks of 0.1 us); --t1 1 --t0 1 gives the\n"
    "report's unit bits. Windows in ticks (--window), us (--window-us) or degrees (--window-deg,\n"
    "with a turret speed); the axes (W, er and ef, and the variances) are in the unit of --window,\n"
    "or of the first of --from/--to given. SVG goes to standard output unless --output is given.\n"
    "`beams-design plot curve --help` lists the options of each picture.\n";

void add_output_option(po::options_description& options) {
  options.add_options()("output,o", po::value<std::string>(),
                        "write the SVG to this file, replaced atomically (default or -: stdout)");
}

/// The --output path, checked before the picture is computed.
void check_output(const po::variables_map& values) {
  if (values.count("output")) check_output_file("--output", values["output"].as<std::string>());
}

void write_output(const po::variables_map& values, const std::string& svg) {
  if (!values.count("output")) return print(svg);
  write_output_file("--output", values["output"].as<std::string>(), svg);
}

int run_plot_curve(arguments args) {
  po::options_description options("plot curve options");
  add_code_list_options(options, false);
  add_turret_speed_options(options, "for a range in degrees");
  add_quantity_option(options, "from", "start of the W range (default 0)");
  add_quantity_option(options, "to", "end of the W range (default longest gap + period)");
  add_output_option(options);
  po::variables_map values;
  if (!parse("plot curve",
             "(--code C | --family FILE [--id K]) [--from A] [--to B] [--output FILE]\n\nUnits: "
             "symbols default to BeAMS (30.8 us = 308 ticks of 0.1 us); W in ticks, us or degrees.",
             options, args, values))
    return 0;
  check_output(values);
  // --family without --id draws every code of the family in one figure.
  const bool whole_family = values.count("family") && !values.count("id");
  const code_list codes = read_code_list(values, !whole_family);
  std::optional<rational> from = read_quantity(values, "from", codes.units),
                          to = read_quantity(values, "to", codes.units);
  curve_plot_options look;
  look.units = axis_units(values, {"from", "to"}, codes.units);
  if (whole_family) {
    std::vector<family_curve> curves;
    rational hi = 0;
    for (const code& c : codes.codes) hi = std::max(hi, default_window_range(c).to);
    for (std::size_t k = 0; k < codes.codes.size(); ++k) {
      const code& c = codes.codes[k];
      curves.push_back({fmt::format("{}: {}", codes.names[k], output::repeat_text(c.bits())), c,
                        compute_curve(c, from ? *from : rational(0), to ? *to : hi)});
    }
    look.code_name = values["family"].as<std::string>();
    write_output(values, plot_family_curves_svg(curves, look));
    return 0;
  }
  const code& c = codes.codes.front();
  variance_curve curve =
      compute_curve(c, from ? *from : rational(0), to ? *to : default_window_range(c).to);
  look.code_name = codes.names.front();
  write_output(values, plot_curve_svg(c, curve, look));
  return 0;
}

int run_plot_support(arguments args) {
  po::options_description options("plot support options");
  add_code_list_options(options, false);
  add_turret_speed_options(options, "for a window in degrees");
  add_quantity_option(options, "window", "window width W (required)");
  add_output_option(options);
  po::variables_map values;
  if (!parse("plot support",
             "(--code C | --family FILE [--id K]) --window W [--output FILE]\n\nUnits: symbols "
             "default to BeAMS (30.8 us = 308 ticks of 0.1 us); W in ticks, us or degrees.",
             options, args, values))
    return 0;
  check_output(values);
  const code_list codes = read_code_list(values, true);
  const code& c = codes.codes.front();
  const std::optional<rational> window = read_quantity(values, "window", codes.units);
  if (!window)
    throw input_error("plot support: missing the window (--window, --window-us or --window-deg)");
  window_analysis analysis = analyze_window(c, *window);
  support_plot_options look;
  look.code_name = codes.names.front();
  look.units = axis_units(values, {"window"}, codes.units);
  write_output(values, plot_support_svg(c, analysis, look));
  return 0;
}

int run_plot_identify(arguments args) {
  po::options_description options("plot identify options");
  add_identification_options(options);
  add_window_options(options, false);
  add_output_option(options);
  po::variables_map values;
  if (!parse("plot identify",
             "--family CODES... [--from A] [--to B] [--output FILE]\n\nUnits: W in ticks "
             "(--from), us (--from-us) or degrees (--from-deg, with a turret speed).",
             options, args, values))
    return 0;
  const identification_setup s = identification_from(values);
  const window_choice windows = read_windows(values, s.units);
  const std::optional<rational>&from = windows.from, &to = windows.to;
  check_identification_family(s, "plot identify");
  std::vector<identification_panel> panels;
  std::vector<std::pair<rational, rational>> ranges;  // checked for size before any curve
  double total = 0;
  std::string given;
  for (std::size_t i = 0; i < s.family.size(); ++i) {
    const code& c = s.family[i];
    identification_panel panel;
    panel.code_name = s.specs[i];
    panel.w_id = identification_window(s.family, i, s.timing);
    const rational lo = from.value_or(rational(0));
    const rational hi =
        to ? *to : (panel.w_id ? *panel.w_id : rational(c.longest_gap())) + c.period();
    if (lo >= 0 && hi >= lo) {  // else refused by the curve, naming them
      given = to ? fmt::format("--from {} --to {}", to_string(lo), to_string(hi))
                 : fmt::format("the default range {}..{} (W_id + period)", to_string(lo),
                               to_string(hi));
      total += check_identification_work(s, i, lo, hi, "plot identify", given,
                                         to ? "narrow --from/--to" : "give a narrower --to");
    }
    ranges.emplace_back(lo, hi);
    panels.push_back(std::move(panel));
  }
  check_identification_total(total, s, "plot identify", given);
  for (std::size_t i = 0; i < s.family.size(); ++i) {
    const code& c = s.family[i];
    identification_panel& panel = panels[i];
    const auto& [lo, hi] = ranges[i];
    panel.identified = compute_identification_curve(s.family, i, lo, hi, s.timing);
    panel.plain = compute_curve(c, lo, hi);
  }
  write_output(values,
               plot_identification_svg(panels, axis_units(values, {"from", "to"}, s.units)));
  return 0;
}

int run_plot_field(arguments args) {
  po::options_description options("plot field options");
  add_field_options(options);
  add_long_run_options(options);
  add_output_option(options);
  po::variables_map values;
  if (!parse("plot field", "--field FILE [--grid-mm G] [--output FILE]", options, args, values))
    return 0;
  loaded_field f = read_field(values);
  const field_evaluation map = long_run(values, [&](const run_control& control) {
    return evaluate_field(f.file.model, f.grid, control);
  });
  write_output(values, plot_field_svg(f.file.model, map, field_plot_look(f.file, f.path, map)));
  return map.partial ? 1 : 0;
}

}  // namespace

int run_plot(arguments args) {
  if (args.empty())
    throw hinted_error("plot: missing picture (curve, support, identify or field)",
                       "run 'beams-design plot --help' for the pictures and their options");
  const std::string& what = args[0];
  if (what == "--help" || what == "-h") {
    print(plot_usage);
    return 0;
  }
  if (what == "curve") return run_plot_curve(args.subspan(1));
  if (what == "support") return run_plot_support(args.subspan(1));
  if (what == "identify") return run_plot_identify(args.subspan(1));
  if (what == "field") return run_plot_field(args.subspan(1));
  throw input_error(fmt::format("plot: unknown picture '{}'{}", what,
                                did_you_mean(what, {"curve", "support", "identify", "field"},
                                             "expected curve, support, identify or field")));
}

}  // namespace beams::cli
