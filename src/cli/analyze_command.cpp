// beams-design analyze: the exact joint distribution and variance at one window width.
#include <fmt/format.h>

#include "beams/analysis.hpp"
#include "beams/error.hpp"
#include "cli/commands.hpp"
#include "cli/family_options.hpp"
#include "output/analysis_output.hpp"

namespace beams::cli {

int run_analyze(arguments args) {
  po::options_description options("analyze options");
  add_code_list_options(options, false);
  add_turret_speed_options(options, "for windows and errors in degrees");
  add_quantity_option(options, "window", "window width W (required)");
  options.add_options()("format", po::value<std::string>()->default_value("text"), "text|json");
  po::variables_map values;
  if (!parse("analyze",
             "(--code BITS | --family FILE [--id K]) (--window W | --window-us W | --window-deg W) "
             "[options]\n\nUnits: symbols default to BeAMS (30.8 us = 308 ticks of 0.1 us); W in "
             "ticks, us or degrees;\nresults in ticks with us (and degrees, given a turret speed) "
             "beside.",
             options, args, values))
    return 0;
  output_format format =
      parse_format(values["format"].as<std::string>(), {output_format::text, output_format::json});
  const code_list codes = read_code_list(values, true);
  const code& c = codes.codes.front();
  const unit_system& u = codes.units;
  const std::optional<rational> window = read_quantity(values, "window", u);
  if (!window)
    throw input_error("analyze: missing the window (--window, --window-us or --window-deg)");
  if (*window < 0)
    throw input_error(fmt::format("invalid {}: a window width must be >= 0",
                                  *quantity_as_typed(values, "window")));
  window_analysis a = analyze_window(c, *window);
  print(format == output_format::json ? output::analysis_json(c, a, u).dump() + "\n"
                                      : output::analysis_text(c, a, u));
  return 0;
}

}  // namespace beams::cli
