// beams-design decode: which codes of a family are consistent with measured burst and gap
// durations (the receiver's identification, docs/design.md section 4).
#include <fmt/format.h>

#include "beams/error.hpp"
#include "beams/identification.hpp"
#include "cli/commands.hpp"
#include "cli/identification_options.hpp"

namespace beams::cli {

namespace {

std::string_view trimmed(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

/// "b 12.1, g 30.8, b 61.6" (microseconds) into an observation in ticks.
observed_durations parse_observed(std::string_view text, const rational& tick_us) {
  observed_durations o;
  std::string_view rest = text;
  std::size_t index = 0;
  while (true) {
    const std::size_t comma = rest.find(',');
    const std::string_view item = trimmed(rest.substr(0, comma));
    const bool want_burst = index % 2 == 0;
    if (item.size() < 2 || (item[0] != 'b' && item[0] != 'g') ||
        (item[1] != ' ' && item[1] != '\t'))
      throw input_error(fmt::format(
          "invalid --observed '{}': item {} '{}' is not 'b DURATION' or 'g DURATION' (us)", text,
          index + 1, item));
    if ((item[0] == 'b') != want_burst)
      throw input_error(fmt::format(
          "invalid --observed '{}': item {} should be a {} (bursts and gaps alternate, starting "
          "and ending with a burst)",
          text, index + 1, want_burst ? "burst 'b'" : "gap 'g'"));
    const std::string number(trimmed(item.substr(2)));
    const rational us = parse_rational(number, "--observed");
    if (us <= 0)
      throw input_error(
          fmt::format("invalid --observed '{}': duration '{}' must be > 0 us", text, number));
    (want_burst ? o.bursts : o.gaps).push_back(us / tick_us);
    ++index;
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  if (index % 2 == 0)
    throw input_error(
        fmt::format("invalid --observed '{}': it must end with a burst 'b DURATION'", text));
  return o;
}

}  // namespace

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
  const decoding d = decode(s.family, o, s.tolerance);
  const output::identification_family f = output_family(s);
  print(format == output_format::json ? output::decoding_json(f, o, d).dump() + "\n"
                                      : output::decoding_text(f, o, d));
  return 0;
}

}  // namespace beams::cli
