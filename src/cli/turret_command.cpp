// beams-design turret: rank turret periods by the worst excess of the variance over the bound.
#include <fmt/format.h>

#include <limits>
#include <sstream>

#include "beams/error.hpp"
#include "beams/turret.hpp"
#include "cli/commands.hpp"
#include "cli/flag_names.hpp"
#include "cli/search_options.hpp"
#include "output/turret_output.hpp"

namespace beams::cli {

namespace {

/// Splits list options given as several tokens and/or comma-separated.
std::vector<std::string> split_list(const std::vector<std::string>& tokens) {
  std::vector<std::string> items;
  for (const std::string& token : tokens) {
    std::stringstream stream(token);
    std::string item;
    while (std::getline(stream, item, ','))
      if (!item.empty()) items.push_back(item);
  }
  return items;
}

ticks parse_ticks(const std::string& text, std::string_view what) {
  rational value = parse_rational(text, what);
  constexpr ticks most = std::numeric_limits<ticks>::max() / 2;
  if (denominator(value) != 1)
    throw input_error(fmt::format("invalid {} '{}': not a whole number of ticks", what, text));
  if (value < 1) throw input_error(fmt::format("invalid {} '{}': must be >= 1 tick", what, text));
  if (value > rational(most))
    throw input_error(fmt::format("invalid {} '{}': at most {} ticks", what, text, most));
  return static_cast<ticks>(numerator(value));
}

}  // namespace

int run_turret(arguments args) {
  po::options_description options("turret options");
  options.add_options()(
      "codes", po::value<std::vector<std::string>>()->multitoken(),
      "codes: bits or paper:I, space or comma separated (default the report's paper:1..paper:5)")(
      "t1", po::value<long long>()->default_value(308),
      "duration of a 1 symbol, ticks (BeAMS: 308)")("t0",
                                                    po::value<long long>()->default_value(308),
                                                    "duration of a 0 symbol, ticks (BeAMS: 308)")(
      "period-from", po::value<std::string>(), "first turret period T, ticks")(
      "period-to", po::value<std::string>(), "last turret period T, ticks")(
      "periods", po::value<std::vector<std::string>>()->multitoken(),
      "turret periods, a list (instead of a range)")(
      "window-from", po::value<std::string>(),
      "first window W (default per code: its longest gap G)")(
      "window-to", po::value<std::string>(), "last window W (default per code: G + P)")(
      "window-step", po::value<std::string>(), "window step (default 1)")(
      "threshold", po::value<std::string>()->default_value("0.05"),
      "a period passes when its excess is below this")(
      "metric", po::value<std::string>()->default_value("variance"), "variance|mse")(
      "top", po::value<long long>()->default_value(10),
      "how many ranked periods to show (text, json)")(
      "threads", po::value<long long>()->default_value(0), "worker threads (0: all cores)")(
      "format", po::value<std::string>()->default_value("text"), "text|json|csv");
  po::variables_map values;
  if (!parse("turret", "(--period-from A --period-to B | --periods T...) [--codes C...] [options]",
             options, args, values))
    return 0;
  output_format format =
      parse_format(values["format"].as<std::string>(),
                   {output_format::text, output_format::json, output_format::csv});
  const ticks t1 = checked_symbol_ticks(values["t1"].as<long long>(), "--t1");
  const ticks t0 = checked_symbol_ticks(values["t0"].as<long long>(), "--t0");

  turret_options o;
  std::vector<std::string> specs =
      values.count("codes")
          ? split_list(values["codes"].as<std::vector<std::string>>())
          : std::vector<std::string>{"paper:1", "paper:2", "paper:3", "paper:4", "paper:5"};
  if (specs.empty()) throw input_error("invalid --codes: empty list");
  for (const std::string& s : specs) o.codes.push_back(code::parse(s, t1, t0));

  bool has_range = values.count("period-from") || values.count("period-to");
  if (has_range && values.count("periods"))
    throw input_error("give either --period-from/--period-to or --periods");
  if (values.count("periods")) {
    for (const std::string& s : split_list(values["periods"].as<std::vector<std::string>>()))
      o.turret_periods.push_back(parse_ticks(s, "--periods"));
    if (o.turret_periods.empty()) throw input_error("invalid --periods: empty list");
  } else if (values.count("period-from") && values.count("period-to")) {
    ticks from = parse_ticks(values["period-from"].as<std::string>(), "--period-from");
    ticks to = parse_ticks(values["period-to"].as<std::string>(), "--period-to");
    if (to < from)
      throw input_error(fmt::format("invalid --period-to '{}': below --period-from {}", to, from));
    if (to - from >= max_turret_periods)
      throw input_error(fmt::format("invalid period range {}..{}: more than {} periods", from, to,
                                    max_turret_periods));
    for (ticks t = from; t <= to; ++t) o.turret_periods.push_back(t);
  } else {
    throw input_error("turret needs --period-from A --period-to B, or --periods T...");
  }

  spell_parameters({{"from", "--window-from"}, {"to", "--window-to"}, {"step", "--window-step"}});
  if (values.count("window-from") || values.count("window-to") || values.count("window-step")) {
    if (!values.count("window-from") || !values.count("window-to"))
      throw input_error("a window range needs both --window-from and --window-to");
    o.windows =
        window_sweep{{rational_option(values, "window-from"), rational_option(values, "window-to")},
                     optional_rational(values, "window-step").value_or(rational(1))};
    if (o.windows->to <= 0)
      throw input_error(
          fmt::format("invalid --window-to '{}': must be > 0 (a window of width 0 detects nothing)",
                      values["window-to"].as<std::string>()));
  }
  o.threshold = rational_option(values, "threshold");
  if (o.threshold <= -1)
    throw input_error(fmt::format(
        "invalid --threshold '{}': must be > -1 (the excess is at least -1, nothing could pass)",
        values["threshold"].as<std::string>()));
  const std::string metric = values["metric"].as<std::string>();
  if (metric == "variance")
    o.metric = turret_metric::variance;
  else if (metric == "mse")
    o.metric = turret_metric::mean_square;
  else
    throw input_error(fmt::format("invalid --metric '{}': expected variance|mse", metric));
  const long long top = values["top"].as<long long>();
  if (top < 0) throw input_error(fmt::format("invalid --top '{}': must be >= 0", top));
  if (!values["top"].defaulted() && format == output_format::csv)
    throw input_error("--top has no effect with --format csv (every period is a row): drop it");
  const int threads = threads_option(values["threads"].as<long long>());

  const turret_ranking ranking = long_run(
      threads, [&](const run_control& control) { return rank_turret_periods(o, control); });
  switch (format) {
    case output_format::json:
      print(output::turret_json(o, ranking, static_cast<std::size_t>(top)).dump() + "\n");
      break;
    case output_format::csv:
      print(output::turret_csv(o, ranking));
      break;
    default:
      print(output::turret_text(o, ranking, static_cast<std::size_t>(top)));
  }
  return ranking.partial ? 1 : 0;
}

}  // namespace beams::cli
