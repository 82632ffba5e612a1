// beams-design table: sigma^2 and sigma sampled against W, as CSV or a C header; or summaries.
#include <fmt/format.h>

#include "beams/error.hpp"
#include "beams/table.hpp"
#include "cli/commands.hpp"
#include "output/table_output.hpp"

namespace beams::cli {

namespace {

std::vector<table_code> codes_from(const po::variables_map& values) {
  ticks t1 = checked_symbol_ticks(values["t1"].as<long long>(), "--t1");
  ticks t0 = checked_symbol_ticks(values["t0"].as<long long>(), "--t0");
  std::vector<table_code> codes;
  for (const std::string& spec : values["code"].as<std::vector<std::string>>())
    codes.push_back({spec, code::parse(spec, t1, t0), t1, t0});
  return codes;
}

}  // namespace

int run_table(arguments args) {
  po::options_description options("table options");
  options.add_options()("code", po::value<std::vector<std::string>>()->required(),
                        "a code (repeatable): bits such as 111101111110, or paper:I / paper:I/NC")(
      "t1", po::value<long long>()->default_value(1), "duration of a 1 symbol, ticks (all codes)")(
      "t0", po::value<long long>()->default_value(1), "duration of a 0 symbol, ticks (all codes)")(
      "from", po::value<std::string>(), "first window W in ticks (> 0): integer, p/q or decimal")(
      "to", po::value<std::string>(), "last window W in ticks (included when on the grid)")(
      "step", po::value<std::string>(), "grid step in ticks (> 0)")(
      "format", po::value<std::string>()->default_value("csv"),
      "csv|header (a C/C++ header of static arrays)")(
      "prefix", po::value<std::string>()->default_value("beams"),
      "identifier prefix for --format header")(
      "summary", po::bool_switch(),
      "instead of samples: worst and mean sigma^2 per code, exact, over [--from, --to] (default: "
      "one period "
      "of W above the longest gap)");
  add_unit_options(options);
  po::variables_map values;
  if (!parse("table", "--code C [--code C ...] --from A --to B --step S [options]", options, args,
             values))
    return 0;
  output_format format =
      parse_format(values["format"].as<std::string>(), {output_format::csv, output_format::header});
  if (!values["prefix"].defaulted() && format != output_format::header)
    throw input_error("--prefix needs --format header (it names the C identifiers)");
  std::vector<table_code> codes = codes_from(values);
  units u = units_from(values);

  if (values["summary"].as<bool>()) {
    if (format != output_format::csv)
      throw input_error("--summary writes CSV only: drop --format header");
    if (values.count("step"))
      throw input_error("--step has no meaning with --summary (the range is exact)");
    if (u.tick_us) throw input_error("--summary is in ticks: drop --tick-us/--turret-period-us");
    print(output::summary_csv(summarize_codes(codes, optional_rational(values, "from"),
                                              optional_rational(values, "to"))));
    return 0;
  }
  for (const char* name : {"from", "to", "step"})
    if (!values.count(name))
      throw input_error(fmt::format("table: missing --{} (the grid of windows)", name));
  variance_table table =
      sample_table(codes, rational_option(values, "from"), rational_option(values, "to"),
                   rational_option(values, "step"), u);
  print(format == output_format::header
            ? output::table_header(table, values["prefix"].as<std::string>())
            : output::table_csv(table));
  return 0;
}

}  // namespace beams::cli
