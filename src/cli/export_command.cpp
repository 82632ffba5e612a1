// beams-design export: a family file as a firmware C header, a receiver decoder, or JSON.
#include <fmt/format.h>

#include "beams/error.hpp"
#include "beams/search/check.hpp"
#include "beams/family_file.hpp"
#include "beams/robot.hpp"
#include "cli/commands.hpp"
#include "cli/family_options.hpp"
#include "cli/unit_options.hpp"
#include "output/c_header.hpp"
#include "output/decoder_output.hpp"
#include "output/family_output.hpp"

namespace beams::cli {

namespace {

/// The decoder pair: --output names the .c file, the header goes beside it as .h.
void export_decoder(const po::variables_map& values, const family_file& family,
                    const std::string& prefix) {
  if (!values.count("output"))
    throw input_error("--format decoder writes two files: give --output FILE.c (FILE.h beside it)");
  const std::string source_path = values["output"].as<std::string>();
  if (source_path.size() < 3 || !source_path.ends_with(".c"))
    throw input_error(
        fmt::format("invalid --output '{}': the decoder's source must end in .c", source_path));
  const std::string header_path = source_path.substr(0, source_path.size() - 2) + ".h";
  const std::string header_name = header_path.substr(header_path.find_last_of('/') + 1);
  if (!output::is_c_identifier(prefix))  // before the sigma^2 table, which takes a while
    throw input_error(fmt::format("invalid --prefix '{}': expected a C identifier", prefix));
  const std::optional<turret_speed> turret = read_units(values).units.turret();
  const unit_system units(family.timing, turret);
  const long long cells = values["span-cells"].as<long long>();
  if (cells < 1 || cells > 4096)
    throw input_error(fmt::format("invalid --span-cells {}: expected 1..4096", cells));
  rational from = family.window_from.value_or(rational(0));
  rational to = family.window_to.value_or(rational(0));
  if (!family.window_to) {
    for (const code& c : family.codes()) to = std::max(to, rational(2 * c.period()));
  }
  if (const auto range = read_quantity_range(values, "span-range", units)) {
    if (range->from) from = *range->from;
    if (range->to) to = *range->to;
  }
  if (from < 0 || to < from) throw input_error("invalid --span-range: need 0 <= A <= B");
  const rational limit(2147483647);
  if (to > limit) throw input_error("invalid --span-range: B beyond 2^31 - 1 ticks");
  const span_variance_table table = span_variance_table_of(
      family, static_cast<ticks>(floor(from)), static_cast<ticks>(big_int(-floor(rational(-to)))),
      static_cast<std::size_t>(cells));
  // The receiver's timing model: the one the family was designed under, unless given.
  const timing_model timing =
      read_timing_model(values, family.timing.tick_us).value_or(family.design.timing);
  output::decoder_files files;
  try {
    files = output::family_decoder(family, prefix, header_name, timing, table,
                                   turret);
  } catch (const overflow_error&) {
    throw;
  } catch (const input_error& e) {
    throw input_error(fmt::format("--prefix/--family: {}", e.what()));
  }
  write_file_option(header_path, files.header, "--output");
  write_file_option(source_path, files.source, "--output");
}

}  // namespace

int run_export(arguments args) {
  po::options_description options("export options");
  options.add_options()("family", po::value<std::string>()->required(),
                        "the family file (search --save, verify --save, or your own)")(
      "format", po::value<std::string>()->default_value("header"),
      "header (C99, one static const table per beacon for the beacons' firmware) | decoder "
      "(C99 source and header for the receiver: the library's decode in whole ticks, and the "
      "sigma_id^2 lookup by measured span) | json (the family file, normalised)")(
      "prefix", po::value<std::string>()->default_value("beams"),
      "identifier prefix of the header or decoder (a C identifier; not for --format json)")(
      "output,o", po::value<std::string>(),
      "write to this file (default: stdout); for --format decoder the .c file, required, the .h "
      "is written beside it")("span-cells", po::value<long long>()->default_value(64),
                              "decoder: cells of the sigma_id^2 table over the measured span");
  add_quantity_range_option(
      options, "span-range",
      "decoder: the measured spans the sigma_id^2 table covers (default: "
      "the family's window range, else 0 to two periods of its longest code)");
  add_turret_speed_options(options, "decoder: for the sigma_id^2 table in deg^2");
  add_timing_model_options(options);
  po::variables_map values;
  if (!parse("export",
             "--family FILE [--format header|decoder|json] [--prefix NAME] [--output FILE]\n\n"
             "Units: run durations in ticks and in us (the file's timing); sigma^2 in ticks^2 "
             "(and deg^2 in the decoder with a turret speed).",
             options, args, values))
    return 0;
  const output_format format =
      parse_format(values["format"].as<std::string>(),
                   {output_format::header, output_format::decoder, output_format::json});
  if (format == output_format::json && !values["prefix"].defaulted())
    throw input_error(fmt::format(
        "--prefix '{}' names the C header's identifiers: it does not apply to --format json",
        values["prefix"].as<std::string>()));
  // Every number written is computed here from the codes and the design, never copied.
  const family_file family =
      search::recomputed_family(load_family(values["family"].as<std::string>()));
  const std::string prefix = values["prefix"].as<std::string>();
  if (format == output_format::decoder) {
    export_decoder(values, family, prefix);
    return 0;
  }
  std::string text;
  if (format == output_format::header) {
    try {
      text = output::family_c_header(family, prefix);
    } catch (const overflow_error&) {
      throw;
    } catch (const input_error& e) {
      throw input_error(fmt::format("--prefix/--family: {}", e.what()));
    }
  } else {
    text = family_json(family).dump() + "\n";
  }
  if (values.count("output"))
    write_file_option(values["output"].as<std::string>(), text, "--output");
  else
    print(text);
  return 0;
}

}  // namespace beams::cli
