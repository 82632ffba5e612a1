// beams-design candidates: list or count the necklaces allowed by the receiver limits.
#include <fmt/format.h>

#include "beams/error.hpp"
#include "beams/search/candidates.hpp"
#include "cli/commands.hpp"
#include "cli/search_options.hpp"
#include "output/candidates_output.hpp"

namespace beams::cli {

int run_candidates(arguments args) {
  po::options_description options("candidates options");
  options.add_options()("length", po::value<long long>()->required(),
                        "code length in bits (1..64); a listing takes at most 1000000 codes")(
      "count", po::bool_switch(), "print only how many there are (exact, by Burnside's lemma)")(
      "format", po::value<std::string>()->default_value("text"), "text|json|csv");
  add_limit_options(options);
  po::variables_map values;
  if (!parse("candidates",
             "--length L [--count] [limits] [--format text|json|csv]\n\nUnits: code length in "
             "bits; symbols and receiver limits in us (BeAMS defaults), or symbols\nin ticks "
             "(--t1/--t0).",
             options, args, values))
    return 0;
  const output_format format =
      parse_format(values["format"].as<std::string>(),
                   {output_format::text, output_format::json, output_format::csv});
  const int length = search::checked_length(values["length"].as<long long>(), "--length");
  const search::receiver_limits limits = limits_from(values);
  const search::run_limits runs = search::to_run_limits(limits);
  const std::uint64_t count = search::count_candidates(length, runs);

  if (values["count"].as<bool>()) {
    if (format == output_format::json)
      print(output::candidates_count_json(length, limits, runs, count).dump() + "\n");
    else if (format == output_format::csv)
      print(output::candidates_count_csv(length, count));
    else
      print(output::candidates_count_text(count));
    return 0;
  }
  // A listing is one line per candidate: refused, before the first, when it would not end.
  constexpr std::uint64_t max_listed = 1'000'000;
  if (count > max_listed)
    throw input_error(fmt::format(
        "invalid --length {}: {} candidates under these limits, more than the {} candidates "
        "lists; give --count, or narrow the limits",
        length, count, max_listed));
  using listing = output::candidate_listing;
  listing writer(format == output_format::json  ? listing::format::json
                 : format == output_format::csv ? listing::format::csv
                                                : listing::format::text,
                 length, limits, runs, count);
  // Listing streams: at 64 bits there are far too many candidates to hold.
  std::string buffer = writer.head();
  search::for_each_candidate(length, runs, [&](std::uint64_t bits) {
    writer.append_row(buffer, bits);
    if (buffer.size() > (1u << 16)) {
      print(buffer);
      buffer.clear();
    }
    return true;
  });
  print(buffer + writer.tail());
  return 0;
}

}  // namespace beams::cli
