// beams-design table: sigma^2 and sigma sampled against W, as CSV or a C header; or summaries.
#include <fmt/format.h>

#include "beams/error.hpp"
#include "beams/table.hpp"
#include "cli/commands.hpp"
#include "cli/family_options.hpp"
#include "output/table_output.hpp"

namespace beams::cli {

namespace {

std::vector<table_code> table_codes(const code_list& list) {
  std::vector<table_code> codes;
  const symbol_timing& t = list.units.timing();
  for (std::size_t k = 0; k < list.codes.size(); ++k)
    codes.push_back({list.names[k], list.codes[k], t.t1, t.t0});
  return codes;
}

}  // namespace

int run_table(arguments args) {
  po::options_description options("table options");
  add_code_list_options(options, true);
  add_turret_speed_options(options, "the table is then in degrees");
  add_quantity_option(options, "from", "first window W (> 0)");
  add_quantity_option(options, "to", "last window W (included when on the grid)");
  add_quantity_option(options, "step", "grid step (> 0)");
  options.add_options()("unit", po::value<std::string>(),
                        "unit of the samples: ticks|us|deg (default: deg with a turret speed, else "
                        "ticks)")("format", po::value<std::string>()->default_value("csv"),
                                  "csv|header (a C/C++ header of static arrays)")(
      "prefix", po::value<std::string>()->default_value("beams"),
      "identifier prefix for --format header")(
      "summary", po::bool_switch(),
      "instead of samples: worst and mean sigma^2 per code, exact, in ticks^2, over [--from, --to] "
      "(default: one period of W above the longest gap)");
  po::variables_map values;
  if (!parse(
          "table",
          "(--code C [--code C ...] | --family FILE) --from A --to B --step S [options]\n\n"
          "Units: symbols default to BeAMS (30.8 us = 308 ticks of 0.1 us). The grid is given in\n"
          "ticks (--from), us (--from-us) or degrees (--from-deg). The samples are in --unit:\n"
          "degrees when a turret speed is given, else ticks.",
          options, args, values))
    return 0;
  output_format format =
      parse_format(values["format"].as<std::string>(), {output_format::csv, output_format::header});
  if (!values["prefix"].defaulted() && format != output_format::header)
    throw input_error("--prefix needs --format header (it names the C identifiers)");
  const code_list list = read_code_list(values, false);
  std::vector<table_code> codes = table_codes(list);
  const unit_system& u = list.units;
  unit out_unit = u.has_degrees() ? unit::deg : unit::tick;
  if (values.count("unit")) {
    const std::string name = values["unit"].as<std::string>();
    if (name == "ticks")
      out_unit = unit::tick;
    else if (name == "us")
      out_unit = unit::us;
    else if (name == "deg")
      out_unit = unit::deg;
    else
      throw input_error(fmt::format("invalid --unit '{}': expected ticks|us|deg", name));
    if (out_unit == unit::deg && !u.has_degrees())
      throw input_error(
          "--unit deg needs a turret speed (--turret-rps, --turret-period-us or "
          "--turret-period)");
  }

  if (values["summary"].as<bool>()) {
    if (format != output_format::csv)
      throw input_error("--summary writes CSV only: drop --format header");
    if (has_quantity(values, "step"))
      throw input_error("--step has no meaning with --summary (the range is exact)");
    if (values.count("unit") && out_unit != unit::tick)
      throw input_error("--summary is in ticks^2: drop --unit");
    print(output::summary_csv(
        summarize_codes(codes, read_quantity(values, "from", u), read_quantity(values, "to", u))));
    return 0;
  }
  for (const char* name : {"from", "to", "step"})
    if (!has_quantity(values, name))
      throw input_error(fmt::format("table: missing --{} (the grid of windows)", name));
  table_units table_unit;
  if (out_unit != unit::tick) table_unit.tick_us = u.tick_us();
  if (out_unit == unit::deg) table_unit.turret_period_us = u.turret()->period_us;
  variance_table table =
      sample_table(codes, *read_quantity(values, "from", u), *read_quantity(values, "to", u),
                   *read_quantity(values, "step", u), table_unit);
  print(format == output_format::header
            ? output::table_header(table, values["prefix"].as<std::string>())
            : output::table_csv(table));
  return 0;
}

}  // namespace beams::cli
