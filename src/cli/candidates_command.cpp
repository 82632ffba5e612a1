// beams-design candidates: list or count the necklaces allowed by the receiver limits.
#include <fmt/format.h>

#include "beams/search/candidates.hpp"
#include "cli/commands.hpp"
#include "cli/search_options.hpp"
#include "output/search_output.hpp"

namespace beams::cli {

int run_candidates(arguments args) {
  po::options_description options("candidates options");
  options.add_options()("length", po::value<long long>()->required(),
                        "code length in bits (1..64)")(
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
      print(json::make_object()
                .set("length", length)
                .set("limits", output::limits_json(limits, runs))
                .set("count", count)
                .dump() +
            "\n");
    else if (format == output_format::csv)
      print(fmt::format("length,count\n{},{}\n", length, count));
    else
      print(fmt::format("{}\n", count));
    return 0;
  }
  // Listing streams: at 64 bits there are far too many candidates to hold.
  std::string buffer;
  if (format == output_format::json) {
    json head = json::make_object()
                    .set("length", length)
                    .set("limits", output::limits_json(limits, runs))
                    .set("count", count);
    std::string text = head.dump(-1);
    text.pop_back();  // reopen the object to stream the codes
    buffer = text + ",\"codes\":[";
  } else if (format == output_format::csv) {
    buffer = "bits,mask,weight\n";
  }
  bool first = true;
  search::for_each_candidate(length, runs, [&](std::uint64_t bits) {
    const std::string text = search::to_bits(bits, length);
    if (format == output_format::json)
      buffer += fmt::format("{}\n\"{}\"", first ? "" : ",", text);
    else if (format == output_format::csv)
      buffer += fmt::format("{},0x{:X},{}\n", text, bits, search::weight(bits));
    else
      buffer += text + "\n";
    first = false;
    if (buffer.size() > (1u << 16)) {
      print(buffer);
      buffer.clear();
    }
    return true;
  });
  if (format == output_format::json) buffer += "]}\n";
  print(buffer);
  return 0;
}

}  // namespace beams::cli
