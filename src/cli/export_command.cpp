// beams-design export: a family file as a firmware C header (or as normalised JSON).
#include <fmt/format.h>

#include "beams/error.hpp"
#include "beams/family_file.hpp"
#include "cli/commands.hpp"
#include "cli/family_options.hpp"
#include "output/family_output.hpp"

namespace beams::cli {

int run_export(arguments args) {
  po::options_description options("export options");
  options.add_options()("family", po::value<std::string>()->required(),
                        "the family file (search --save, verify --save, or your own)")(
      "format", po::value<std::string>()->default_value("header"),
      "header (C99, one static const table per beacon) | json (the family file, normalised)")(
      "prefix", po::value<std::string>()->default_value("beams"),
      "identifier prefix of the header (a C identifier; --format header only)")(
      "output,o", po::value<std::string>(), "write to this file (default: stdout)");
  po::variables_map values;
  if (!parse("export",
             "--family FILE [--format header|json] [--prefix NAME] [--output FILE]\n\nUnits: run "
             "durations in ticks and in us (the file's timing); sigma^2 in ticks^2.",
             options, args, values))
    return 0;
  const output_format format = parse_format(values["format"].as<std::string>(),
                                            {output_format::header, output_format::json});
  if (format != output_format::header && !values["prefix"].defaulted())
    throw input_error(fmt::format(
        "--prefix '{}' names the C header's identifiers: it does not apply to --format json",
        values["prefix"].as<std::string>()));
  const family_file family = load_family(values["family"].as<std::string>());
  std::string text;
  if (format == output_format::header) {
    const std::string prefix = values["prefix"].as<std::string>();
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
