// beams-design verify: settle the report's optimality claim under named constraint sets.
#include <fmt/format.h>

#include "beams/search/verify.hpp"
#include "cli/commands.hpp"
#include "cli/search_options.hpp"
#include "output/search_output.hpp"

namespace beams::cli {

int run_verify(arguments args) {
  po::options_description options("verify options");
  options.add_options()("ncodes", po::value<int>()->default_value(5),
                        "the report's family size NC (codes of 2NC+2 bits)")(
      "threads", po::value<int>()->default_value(0),
      "worker threads (0: all cores); results do not depend on it")(
      "format", po::value<std::string>()->default_value("text"), "text|json|md");
  po::variables_map values;
  if (!parse("verify", "[--ncodes NC] [--format text|json|md]", options, args, values)) return 0;
  const output_format format =
      parse_format(values["format"].as<std::string>(),
                   {output_format::text, output_format::json, output_format::md});
  const search::verify_result result =
      long_run(values["threads"].as<int>(), [&](const run_control& control) {
        return search::verify_report(values["ncodes"].as<int>(), control);
      });
  if (format == output_format::json)
    print(output::verify_json(result).dump() + "\n");
  else if (format == output_format::md)
    print(output::verify_markdown(result));
  else
    print(output::verify_text(result));
  return result.partial ? 1 : 0;
}

}  // namespace beams::cli
