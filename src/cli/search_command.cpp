// beams-design search: the best code families, ranked with exact scores, and the Pareto front.
#include <fmt/format.h>

#include <cstdio>

#include "beams/error.hpp"
#include "beams/search/search.hpp"
#include "cli/commands.hpp"
#include "cli/output_files.hpp"
#include "cli/family_options.hpp"
#include "cli/search_options.hpp"
#include "cli/unit_options.hpp"
#include "output/search_output.hpp"

namespace beams::cli {

namespace {

/// "--count-ties 100" means "--count-ties=100": the optional LIMIT may follow as its own word.
std::vector<std::string> join_count_ties(arguments args) {
  std::vector<std::string> out(args.begin(), args.end());
  for (std::size_t k = 0; k + 1 < out.size(); ++k)
    if (out[k] == "--count-ties" && !out[k + 1].empty() &&
        out[k + 1].find_first_not_of("0123456789") == std::string::npos) {
      out[k] += "=" + out[k + 1];
      out.erase(out.begin() + static_cast<std::ptrdiff_t>(k) + 1);
    }
  return out;
}

}  // namespace

int run_search(arguments raw_args) {
  const std::vector<std::string> joined = join_count_ties(raw_args);
  const arguments args(joined);
  po::options_description options("search options");
  options.add_options()("ncodes", po::value<int>()->required(), "codes per family (N >= 1)")(
      "length", po::value<long long>(),
      "code length in bits (default: a range, see --length-range)")(
      "length-range", po::value<std::string>(),
      "lengths A:B in bits (default: shortest length with N candidates to 2N+2; under "
      "identification, to the longest the clique search takes)")(
      "constant-weight", po::bool_switch(), "every code of a family has the same number of ones")(
      "min-distance", po::value<int>()->default_value(0),
      "least cyclic Hamming distance between two codes")(
      "count-ties", po::value<std::string>()->implicit_value("0"),
      "[LIMIT] count the families tied with each one shown exactly (stop at LIMIT; 0: no limit); "
      "under pairwise constraints the default shows only the ties the search saw (\">= k\")")(
      "top", po::value<int>()->default_value(10), "ranks to print")(
      "include-repeats", po::bool_switch(),
      "rank a family whose codes all repeat a family of a searched length (r^k) as a family of "
      "its own (default: its root family ranks in its place; the search covers both)")(
      "front-axis", po::value<std::string>()->default_value("wid"),
      "the Pareto front's third axis beside (worst, mean): wid (W_id, narrower is better) or "
      "margin (the timing margin from the narrowest window, larger is better)")(
      "save", po::value<std::string>(),
      "also write the family of rank --save-rank as a family file (JSON) for --family FILE")(
      "save-rank", po::value<int>()->default_value(1), "the rank --save writes");
  add_output_options(options, "table", "table|json|csv|md|header");
  add_limit_options(options);
  add_operating_range_options(options, "one period above each code's longest gap");
  add_long_run_options(options);
  po::variables_map values;
  if (!parse("search",
             "--ncodes N [--length L | --length-range A:B] [options]\n\nUnits: symbols and "
             "receiver limits in us (BeAMS defaults), or symbols in ticks (--t1/--t0);\nwindows "
             "in ticks, us or degrees; scores sigma^2 in ticks^2 with us^2 (deg^2 given a turret "
             "speed) beside.",
             options, args, values))
    return 0;
  const output_choice output =
      read_output(values, {output_format::text, output_format::json, output_format::csv,
                           output_format::md, output_format::header});
  const output_format format = output.format;
  search::search_settings settings;
  settings.limits = limits_from(values);
  settings.query.ncodes = values["ncodes"].as<int>();
  settings.query.constant_weight = values["constant-weight"].as<bool>();
  settings.query.min_distance = values["min-distance"].as<int>();
  settings.query.top = values["top"].as<int>();
  settings.include_repeats = values["include-repeats"].as<bool>();
  if (const std::string& axis = values["front-axis"].as<std::string>(); axis == "margin")
    settings.front = search::front_axis::margin;
  else if (axis != "wid")
    throw input_error(
        fmt::format("invalid --front-axis '{}': expected wid or margin", axis));
  if (values.count("count-ties")) {
    const std::string text = values["count-ties"].as<std::string>();
    settings.query.count_ties = true;
    if (text.empty() || text.size() > 19 ||
        text.find_first_not_of("0123456789") != std::string::npos)
      throw input_error(fmt::format(
          "invalid --count-ties '{}': expected a limit of families >= 0 (0: no limit)", text));
    settings.query.tie_limit = std::stoull(text);
  }
  if (values.count("length") && values.count("length-range"))
    throw input_error("give --length or --length-range, not both");
  if (values.count("length")) {
    const int length = search::checked_length(values["length"].as<long long>(), "--length");
    settings.lengths = search::length_range{length, length};
  }
  if (values.count("length-range"))
    settings.lengths = search::parse_length_range(values["length-range"].as<std::string>());
  const search::operating_range range = read_operating_range(values);
  settings.window = range.window;
  settings.identify_from = range.identify_from;
  settings.turret = range.turret;
  settings.turret_fast = range.turret_fast;
  if (range.timing) settings.timing = *range.timing;
  settings.min_margin = range.min_margin;
  // Everything the output needs is checked before the work starts.
  const int rank = values["save-rank"].as<int>();
  if (!values["save-rank"].defaulted() && !values.count("save"))
    throw input_error("--save-rank needs --save FILE");
  if (rank < 1) throw input_error(fmt::format("invalid --save-rank {}: must be >= 1", rank));
  if (rank > settings.query.top)
    throw input_error(fmt::format("invalid --save-rank {}: above --top {}, the ranks computed",
                                  rank, settings.query.top));
  if (values.count("save")) check_output_file("--save", values["save"].as<std::string>());
  const search::search_result result =
      long_run(values, [&](const run_control& control) { return search::run_search(settings, control); });
  if (values.count("save")) {
    const family_file saved = family_from_search(
        result, static_cast<std::size_t>(rank),
        provenance_of(
            "search", args,
            fmt::format("search rank {}{}", rank, result.partial ? " (partial run)" : "")));
    write_file_option(values["save"].as<std::string>(), family_json(saved).dump() + "\n", "--save");
  }
  switch (format) {
    case output_format::json:
      print(output::search_json(result).dump() + "\n");
      break;
    case output_format::csv:
      print(output::search_csv(result));
      break;
    case output_format::md:
      print(output::search_markdown(result));
      break;
    case output_format::header:
      print(output::search_c_header(result));
      break;
    default:
      print(output::search_text(result, output.style));
      break;
  }
  return result.partial ? 1 : 0;
}

}  // namespace beams::cli
