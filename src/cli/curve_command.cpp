// beams-design curve: the exact piecewise sigma^2(W), its worst case and its mean.
#include <fmt/format.h>

#include "beams/analysis.hpp"
#include "beams/curve.hpp"
#include "cli/commands.hpp"
#include "cli/family_options.hpp"
#include "output/curve_output.hpp"

namespace beams::cli {

int run_curve(arguments args) {
  po::options_description options("curve options");
  add_code_list_options(options, false);
  add_turret_speed_options(options, "for a range in degrees");
  add_quantity_option(options, "from", "start of the W range (default 0)");
  add_quantity_option(options, "to", "end of the W range (default longest gap + period)");
  options.add_options()("format", po::value<std::string>()->default_value("text"), "text|json|csv");
  po::variables_map values;
  const std::string usage = fmt::format(
      "(--code BITS | --family FILE [--id K]) [--from A] [--to B] [options]\n\nUnits: symbols "
      "default to BeAMS (30.8 us = 308 ticks of 0.1 us); the range in ticks (--from),\nus "
      "(--from-us) or degrees (--from-deg); sigma^2(W) with W in ticks, sigma^2 in ticks^2.\n\n"
      "size limit: a code with G gaps over a range of K periods needs about G^2 (K + 1) <= {} gap "
      "pairs\n(about 1000 gaps over one period); a longer code is refused before any work",
      max_curve_gap_pairs);
  if (!parse("curve", usage, options, args, values)) return 0;
  output_format format =
      parse_format(values["format"].as<std::string>(),
                   {output_format::text, output_format::json, output_format::csv});
  const code_list codes = read_code_list(values, true);
  const code& c = codes.codes.front();
  const unit_system& u = codes.units;
  rational from = read_quantity(values, "from", u).value_or(rational(0));
  rational to = read_quantity(values, "to", u).value_or(default_window_range(c).to);
  variance_curve curve = compute_curve(c, from, to);
  switch (format) {
    case output_format::json:
      print(output::curve_json(c, curve, u).dump() + "\n");
      break;
    case output_format::csv:
      print(output::curve_csv(curve));
      break;
    default:
      print(output::curve_text(c, curve, u));
  }
  return 0;
}

}  // namespace beams::cli
