// beams-design candidates: list or count the necklaces allowed by the receiver limits.
#include <fmt/format.h>

#include "beams_search/candidates.hpp"
#include "cli/commands.hpp"

namespace beams::cli {

// The receiver-limit options, shared with search_command.cpp (declared there too: the
// shared option helpers in cli/options.hpp belong to another owner).
void add_limit_options(po::options_description& options);
search::receiver_limits limits_from(const po::variables_map& values);
json limits_json(const search::receiver_limits& limits, const search::run_limits& runs);

void add_limit_options(po::options_description& options) {
  options.add_options()("t1-us", po::value<std::string>()->default_value("30.8"),
                        "duration of a 1 symbol, us")(
      "t0-us", po::value<std::string>(), "duration of a 0 symbol, us (default: --t1-us)")(
      "tick-us", po::value<std::string>()->default_value("0.1"), "duration of one tick, us")(
      "burst-us", po::value<std::string>()->default_value("22:500"),
      "ON run duration MIN:MAX in us; an empty end is no limit (22: lifts the maximum)")(
      "gap-us", po::value<std::string>()->default_value("26:"), "OFF run duration MIN:MAX in us")(
      "max-zero-run", po::value<std::string>()->default_value("1"),
      "most zeros in a row (bits), or none");
}

search::receiver_limits limits_from(const po::variables_map& values) {
  search::receiver_limits limits;
  limits.t1_us = parse_rational(values["t1-us"].as<std::string>(), "--t1-us");
  limits.t0_us = values.count("t0-us")
                     ? parse_rational(values["t0-us"].as<std::string>(), "--t0-us")
                     : limits.t1_us;
  limits.tick_us = parse_rational(values["tick-us"].as<std::string>(), "--tick-us");
  limits.burst_us = search::parse_us_range(values["burst-us"].as<std::string>(), "--burst-us");
  limits.gap_us = search::parse_us_range(values["gap-us"].as<std::string>(), "--gap-us");
  limits.max_zero_run = search::parse_max_zero_run(values["max-zero-run"].as<std::string>());
  search::to_ticks(limits);  // refuse durations that are not whole ticks
  return limits;
}

json limits_json(const search::receiver_limits& limits, const search::run_limits& runs) {
  auto range = [](const search::us_range& r) {
    return fmt::format("{}:{}", r.min ? search::to_decimal(*r.min) : "",
                       r.max ? search::to_decimal(*r.max) : "");
  };
  auto bits = [](int hi) { return hi >= search::max_length ? json(nullptr) : json(hi); };
  return json::make_object()
      .set("t1_us", search::to_decimal(limits.t1_us))
      .set("t0_us", search::to_decimal(limits.t0_us))
      .set("tick_us", search::to_decimal(limits.tick_us))
      .set("burst_us", range(limits.burst_us))
      .set("gap_us", range(limits.gap_us))
      .set("max_zero_run", limits.max_zero_run ? json(*limits.max_zero_run) : json(nullptr))
      .set("on_run_bits", json::make_array().push(runs.min_on).push(bits(runs.max_on)))
      .set("off_run_bits", json::make_array().push(runs.min_off).push(bits(runs.max_off)));
}

int run_candidates(arguments args) {
  po::options_description options("candidates options");
  options.add_options()("length", po::value<long long>()->required(),
                        "code length in bits (1..64)")(
      "count", po::bool_switch(), "print only how many there are (exact, by Burnside's lemma)")(
      "format", po::value<std::string>()->default_value("text"), "text|json|csv");
  add_limit_options(options);
  po::variables_map values;
  if (!parse("candidates", "--length L [--count] [limits] [--format text|json|csv]", options, args,
             values))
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
                .set("limits", limits_json(limits, runs))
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
                    .set("limits", limits_json(limits, runs))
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
