// beams-design decode: which codes of a family are consistent with measured burst and gap
// durations (the receiver's identification, DESIGN.md section 6).
#include <fmt/format.h>

#include "beams/error.hpp"
#include "beams/identification.hpp"
#include "cli/commands.hpp"
#include "cli/identification_options.hpp"

namespace beams::cli {

int run_decode(arguments args) {
  po::options_description options("decode options");
  add_identification_options(options);
  options.add_options()("observed", po::value<std::string>(),
                        "what the window showed, us: \"b 12.1, g 30.8, b 61.6, g 30.8, b 5\" "
                        "(first and last bursts may be cut)")(
      "format", po::value<std::string>()->default_value("text"), "text|json");
  po::variables_map values;
  if (!parse("decode", "--family CODES... --observed \"b US, g US, ..., b US\" [options]", options,
             args, values))
    return 0;
  const output_format format =
      parse_format(values["format"].as<std::string>(), {output_format::text, output_format::json});
  const identification_setup s = identification_from(values);
  if (!values.count("observed"))
    throw input_error(
        "missing --observed: give the durations, e.g. --observed \"b 20, g 30.8, b 5\"");
  const observed_durations o = parse_observed(values["observed"].as<std::string>(), s.tick_us);
  const decoding d = decode(s.family, o, s.timing);
  const output::identification_family f = output_family(s);
  print(format == output_format::json ? output::decoding_json(f, o, d).dump() + "\n"
                                      : output::decoding_text(f, o, d));
  return 0;
}

}  // namespace beams::cli
