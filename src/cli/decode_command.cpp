// beams-design decode: which codes of a family are consistent with measured burst and gap
// durations (the receiver's identification, docs/design.md section 4).
#include <fmt/format.h>

#include "beams/error.hpp"
#include "beams/identification.hpp"
#include "cli/commands.hpp"
#include "cli/identification_options.hpp"

namespace beams::cli {

namespace {

/// decode's exit statuses beside 0 (identified), 1 (failure) and 2 (bad input).
constexpr int decode_ambiguous_status = 3, decode_none_status = 4;

}  // namespace

int run_decode(arguments args) {
  po::options_description options("decode options");
  add_identification_options(options);
  options.add_options()("observed", po::value<std::string>(),
                        "what the window showed, us: \"b 12.1, g 30.8, b 61.6, g 30.8, b 5\" "
                        "(first and last bursts may be cut)")(
      "format", po::value<std::string>()->default_value("text"), "text|json");
  po::variables_map values;
  if (!parse("decode",
             "--family CODES... --observed \"b US, g US, ..., b US\" [options]\n\nPrints the "
             "beacon's ID (a family file's, else the code's position in --family, from 1).\nExit "
             "status: 0 identified, 3 ambiguous (several codes fit, or no gap is seen), 4 none of "
             "the family fits;\n1 failure, 2 bad input.",
             options, args, values))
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
  switch (output::verdict_of(d)) {
    case output::decoding_verdict::identified:
      return 0;
    case output::decoding_verdict::ambiguous:
      return decode_ambiguous_status;
    default:
      return decode_none_status;
  }
}

}  // namespace beams::cli
