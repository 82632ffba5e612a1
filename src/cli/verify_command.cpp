// beams-design verify: settle the report's optimality claim under named constraint sets.
#include <fmt/format.h>

#include "beams/error.hpp"
#include "beams/search/verify.hpp"
#include "cli/commands.hpp"
#include "cli/output_files.hpp"
#include "cli/family_options.hpp"
#include "cli/search_options.hpp"
#include "output/search_output.hpp"

namespace beams::cli {

int run_verify(arguments args) {
  po::options_description options("verify options");
  options.add_options()("ncodes", po::value<int>()->default_value(5),
                        "the report's family size NC (codes of 2NC+2 bits)")(
      "save", po::value<std::string>(),
      "also write the report's family C_1..C_NC, scored, as a family file (JSON)");
  add_output_options(options, "text", "text|json|md");
  add_limit_options(options);
  add_operating_range_options(options, "one period above each code's longest gap");
  add_long_run_options(options);
  po::variables_map values;
  if (!parse("verify",
             "[--ncodes NC] [limits] [--window-range A:B] [--format text|json|md] [--exact]\n\n"
             "Units: symbols and receiver limits in us (the report's: 30.8 us bits of 0.1 us "
             "ticks), or symbols\nin ticks (--t1/--t0); windows in ticks, us or degrees; scores "
             "sigma^2 in ticks^2.\nThe identified sets require identification from the report "
             "family's own W_id, or from\nthe start of --window-range (or --identify-from), under "
             "the timing model (--tolerance-us,\n--tolerance-rel, --mark-excess-us; "
             "--min-margin-us to require a margin). A speed range A:B\ntakes the window range's "
             "narrow end at the fast speed (docs/design.md section 7).",
             options, args, values))
    return 0;
  const output_choice output =
      read_output(values, {output_format::text, output_format::json, output_format::md});
  const output_format format = output.format;
  const search::operating_range range = read_operating_range(values);
  if (values.count("save")) check_output_file("--save", values["save"].as<std::string>());
  const search::verify_result result =
      long_run(values, [&](const run_control& control) {
        return search::verify_report(values["ncodes"].as<int>(), control, limits_from(values),
                                     range);
      });
  if (values.count("save"))
    write_file_option(
        values["save"].as<std::string>(),
        family_json(
            family_from_verify(
                result, provenance_of("verify", args,
                                      fmt::format("the report's family, NC = {}", result.ncodes))))
                .dump() +
            "\n",
        "--save");
  if (format == output_format::json)
    print(output::verify_json(result).dump() + "\n");
  else if (format == output_format::md)
    print(output::verify_markdown(result));
  else
    print(output::verify_text(result, output.style));
  return result.partial ? 1 : 0;
}

}  // namespace beams::cli
