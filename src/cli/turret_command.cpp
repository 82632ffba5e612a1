// beams-design turret: rank turret periods by the worst excess of the variance over the bound.
#include <fmt/format.h>

#include <limits>
#include <sstream>

#include "beams/error.hpp"
#include "beams/turret.hpp"
#include "cli/commands.hpp"
#include "cli/family_options.hpp"
#include "cli/search_options.hpp"
#include "output/flag_names.hpp"
#include "output/turret_output.hpp"

namespace beams::cli {

namespace {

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

ticks whole_ticks(const rational& value, std::string_view what) {
  if (denominator(value) != 1 || value < 1 ||
      value > rational(std::numeric_limits<ticks>::max() / 2))
    throw input_error(fmt::format("invalid {} '{}' (ticks): expected a whole number of ticks >= 1",
                                  what, to_string(value)));
  return static_cast<ticks>(numerator(value));
}

}  // namespace

int run_turret(arguments args) {
  po::options_description options("turret options");
  add_code_list_options(options, true);
  add_turret_speed_options(options, "nominal, only to give windows in degrees");
  add_quantity_option(options, "period-from", "first turret period T (whole ticks)", false);
  add_quantity_option(options, "period-to", "last turret period T (whole ticks)", false);
  options.add_options()("periods", po::value<std::vector<std::string>>()->multitoken(),
                        "turret periods in ticks, a list (instead of a range)");
  add_quantity_option(options, "window-from",
                      "first window W (default per code: its longest gap G)");
  add_quantity_option(options, "window-to", "last window W (default per code: G + P)");
  add_quantity_option(options, "window-step", "window step (default 1 tick)");
  options.add_options()("threshold", po::value<std::string>()->default_value("0.05"),
                        "a period passes when its excess is below this")(
      "metric", po::value<std::string>()->default_value("variance"), "variance|mse")(
      "top", po::value<long long>()->default_value(10),
      "how many ranked periods to show (text, json)")(
      "format", po::value<std::string>()->default_value("text"), "text|json|csv");
  add_long_run_options(options);
  po::variables_map values;
  if (!parse("turret",
             "(--period-from A --period-to B | --periods T...) [--code C... | --family FILE] "
             "[options]\n\nUnits: symbols default to BeAMS (30.8 us = 308 ticks of 0.1 us); turret "
             "periods in ticks (or\n--period-from-us); windows in ticks, us or degrees; excess is "
             "a ratio. Codes default to the report's paper:1..paper:5.",
             options, args, values))
    return 0;
  output_format format =
      parse_format(values["format"].as<std::string>(),
                   {output_format::text, output_format::json, output_format::csv});
  const code_list list =
      read_code_list(values, false, {"paper:1", "paper:2", "paper:3", "paper:4", "paper:5"});
  const unit_system& u = list.units;
  turret_options o;
  o.codes = list.codes;

  bool has_range = has_quantity(values, "period-from") || has_quantity(values, "period-to");
  if (has_range && values.count("periods"))
    throw input_error("give either --period-from/--period-to or --periods");
  if (values.count("periods")) {
    for (const std::string& s : split_list(values["periods"].as<std::vector<std::string>>()))
      o.turret_periods.push_back(parse_ticks(s, "--periods"));
    if (o.turret_periods.empty()) throw input_error("invalid --periods: empty list");
  } else if (has_quantity(values, "period-from") && has_quantity(values, "period-to")) {
    ticks from = whole_ticks(*read_quantity(values, "period-from", u), "--period-from");
    ticks to = whole_ticks(*read_quantity(values, "period-to", u), "--period-to");
    if (to < from)
      throw input_error(fmt::format("invalid --period-to '{}': below --period-from {}", to, from));
    if (to - from >= max_turret_periods)
      throw input_error(fmt::format("invalid period range {}..{}: more than {} periods", from, to,
                                    max_turret_periods));
    for (ticks t = from; t <= to; ++t) o.turret_periods.push_back(t);
  } else {
    throw input_error("turret needs --period-from A --period-to B, or --periods T...");
  }

  output::spell_parameters(
      {{"from", "--window-from"}, {"to", "--window-to"}, {"step", "--window-step"}});
  if (has_quantity(values, "window-from") || has_quantity(values, "window-to") ||
      has_quantity(values, "window-step")) {
    if (!has_quantity(values, "window-from") || !has_quantity(values, "window-to"))
      throw input_error("a window range needs both --window-from and --window-to");
    o.windows = window_sweep{
        {*read_quantity(values, "window-from", u), *read_quantity(values, "window-to", u)},
        read_quantity(values, "window-step", u).value_or(rational(1))};
    if (o.windows->to <= 0)
      throw input_error(
          fmt::format("invalid --window-to '{}': must be > 0 (a window of width 0 detects nothing)",
                      to_string(o.windows->to)));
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
  const turret_ranking ranking = long_run(
      values, [&](const run_control& control) { return rank_turret_periods(o, control); });
  switch (format) {
    case output_format::json:
      print(output::turret_json(o, ranking, static_cast<std::size_t>(top), u).dump() + "\n");
      break;
    case output_format::csv:
      print(output::turret_csv(o, ranking));
      break;
    default:
      print(output::turret_text(o, ranking, static_cast<std::size_t>(top), u));
  }
  return ranking.partial ? 1 : 0;
}

}  // namespace beams::cli
