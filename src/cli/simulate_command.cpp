// beams-design simulate: what a turret of fixed period observes (lattice), and Monte Carlo.
#include <fmt/format.h>

#include <numeric>
#include <optional>

#include "beams/curve.hpp"
#include "beams/error.hpp"
#include "beams/simulation.hpp"
#include "cli/commands.hpp"
#include "output/simulate_output.hpp"

namespace beams::cli {

namespace {

}

}  // namespace

int run_simulate(arguments args) {
  po::options_description options("simulate options");
  add_code_options(options);
  options.add_options()("turret-period", po::value<long long>(),
                        "turret period T in ticks (lattice mode)")(
      "offset", po::value<long long>()->default_value(0), "start phase tau0 in ticks, in [0, P)")(
      "turns", po::value<long long>(),
      "number of turns n (default P/gcd(P, T), a full cycle, eq. 116)")(
      "window", po::value<std::string>(), "one window width W in ticks: integer, p/q or decimal")(
      "from", po::value<std::string>(), "sweep: first W in ticks")(
      "to", po::value<std::string>(), "sweep: last W in ticks (default longest gap + period)")(
      "step", po::value<std::string>(), "sweep: step of W in ticks (default 1)")(
      "random", po::value<long long>(), "Monte Carlo: N continuous uniform phases")(
      "seed", po::value<std::string>(), "Monte Carlo: generator seed 0..2^64-1 (default 1)")(
      "format", po::value<std::string>()->default_value("text"), "text|json|csv")(
      "plot", po::value<std::string>(),
      "sweep: also write an SVG of the exact curve with the simulated points")(
      "title", po::value<std::string>(), "title of the --plot picture");
  po::variables_map values;
  if (!parse("simulate",
             "--code BITS (--turret-period T [--offset TAU0] [--turns N] | --random N [--seed S]) "
             "(--window W | --from A [--to B] [--step S]) [options]",
             options, args, values))
    return 0;
  output_format format =
      parse_format(values["format"].as<std::string>(),
                   {output_format::text, output_format::json, output_format::csv});
  const code c = code_from(values);
  std::optional<turret_lattice> lattice;
  std::optional<random_phases> random;
  if (values.count("turret-period")) {
    turret_lattice l;
    l.turret_period = values["turret-period"].as<long long>();
    l.offset = values["offset"].as<long long>();
    if (values.count("turns")) l.turns = values["turns"].as<long long>();
    lattice = l;
  } else if (values.count("turns") || !values["offset"].defaulted()) {
    throw input_error("--turns and --offset need --turret-period T");
  }
  if (values.count("random"))
    random = random_phases{values["random"].as<long long>(),
                           values.count("seed") ? unsigned_option(values, "seed") : 1};
  else if (values.count("seed"))
    throw input_error("--seed needs --random N (it seeds the Monte Carlo phases)");
  if (values.count("title") && !values.count("plot"))
    throw input_error("--title needs --plot FILE (it titles the picture)");
  if (values.count("plot") && values["plot"].as<std::string>() == "-")
    throw input_error("invalid --plot '-': the table goes to standard output; name a file");
  if (!lattice && !random)
    throw input_error("simulate needs --turret-period T (lattice) or --random N (Monte Carlo)");

  bool has_range = values.count("from") || values.count("to") || values.count("step");
  if (values.count("window") && has_range)
    throw input_error("give either --window W or --from/--to/--step, not both");
  window_sweep sweep;
  bool is_sweep = false;
  if (values.count("window")) {
    rational w = rational_option(values, "window");
    sweep = {{w, w}, rational(1)};
  } else if (has_range) {
    if (!values.count("from")) throw input_error("a sweep needs --from A");
    sweep.from = rational_option(values, "from");
    sweep.to = optional_rational(values, "to").value_or(rational(c.longest_gap() + c.period()));
    sweep.step = optional_rational(values, "step").value_or(rational(1));
    is_sweep = true;
  } else {
    throw input_error("simulate needs --window W or --from A [--to B] [--step S]");
  }
  if (!is_sweep && sweep.from < 0)
    throw input_error(fmt::format("invalid --window '{}': must be >= 0", to_string(sweep.from)));

  const simulation_report report = simulate(c, lattice, random, sweep, is_sweep);
  if (values.count("plot")) {
    if (!is_sweep) throw input_error("--plot needs a sweep (--from/--to/--step)");
    if (report.rows.back().window == 0)
      throw input_error("--plot needs a sweep reaching above W = 0");
    const variance_curve curve =
        compute_curve(c, report.rows.front().window, report.rows.back().window);
    write_output_file("--plot", values["plot"].as<std::string>(),
                      output::simulate_svg(report, curve,
                                           values.count("title")
                                               ? values["title"].as<std::string>()
                                               : std::string()));
  }
  switch (format) {
    case output_format::json:
      print(output::simulate_json(report).dump() + "\n");
      break;
    case output_format::csv:
      print(output::simulate_csv(report));
      break;
    default:
      print(output::simulate_text(report));
  }
  return 0;
}

}  // namespace beams::cli
