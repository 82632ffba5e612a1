// beams-design simulate: what a turret of fixed period observes (lattice), and Monte Carlo.
#include <fmt/format.h>

#include <numeric>
#include <optional>

#include "beams/curve.hpp"
#include "beams/error.hpp"
#include "beams/simulation.hpp"
#include "cli/commands.hpp"
#include "cli/family_options.hpp"
#include "cli/output_files.hpp"
#include "cli/unit_options.hpp"
#include "output/simulate_output.hpp"

namespace beams::cli {

int run_simulate(arguments args) {
  po::options_description options("simulate options");
  add_code_list_options(options, false);
  add_turret_speed_options(options, "lattice mode: the turret period must be whole ticks");
  options.add_options()("offset", po::value<long long>()->default_value(0),
                        "start phase tau0 in ticks, in [0, P)")(
      "turns", po::value<long long>(),
      "number of turns n (default P/gcd(P, T), a full cycle, eq. 116)");
  add_quantity_option(options, "window", "one window width W");
  add_quantity_option(options, "from", "sweep: first W");
  add_quantity_option(options, "to", "sweep: last W (default longest gap + period)");
  add_quantity_option(options, "step", "sweep: step of W (default 1 tick)");
  options.add_options()("random", po::value<long long>(),
                        "Monte Carlo: N continuous uniform phases")(
      "seed", po::value<std::string>(), "Monte Carlo: generator seed 0..2^64-1 (default 1)")(
      "plot", po::value<std::string>(),
      "sweep: also write an SVG of the exact curve with the simulated points")(
      "title", po::value<std::string>(), "title of the --plot picture");
  add_output_options(options, "text", "text|json|csv");
  po::variables_map values;
  if (!parse("simulate",
             "(--code BITS | --family FILE [--id K]) (--turret-period T | --turret-period-us T | "
             "--turret-rps R) [--offset TAU0] [--turns N] | --random N [--seed S]) (--window W | "
             "--from A [--to B] [--step S]) [options]\n\nUnits: symbols default to BeAMS (30.8 us "
             "= 308 ticks of 0.1 us). Windows in ticks, us (--window-us) or degrees\n"
             "(--window-deg); results in ticks and ticks^2 with us and degrees beside.",
             options, args, values))
    return 0;
  const output_choice output =
      read_output(values, {output_format::text, output_format::json, output_format::csv});
  output_format format = output.format;
  const code_list codes = read_code_list(values, true);
  const code& c = codes.codes.front();
  const unit_system& u = codes.units;
  std::optional<turret_lattice> lattice;
  std::optional<random_phases> random;
  if (u.has_degrees()) {
    turret_lattice l;
    l.turret_period = u.whole_turret_period_ticks();
    l.offset = values["offset"].as<long long>();
    if (values.count("turns")) l.turns = values["turns"].as<long long>();
    lattice = l;
  } else if (values.count("turns") || !values["offset"].defaulted()) {
    throw input_error("--turns and --offset need a turret speed (--turret-period T and the like)");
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
  if (values.count("plot")) check_output_file("--plot", values["plot"].as<std::string>());
  if (!lattice && !random)
    throw input_error("simulate needs --turret-period T (lattice) or --random N (Monte Carlo)");

  bool has_range =
      has_quantity(values, "from") || has_quantity(values, "to") || has_quantity(values, "step");
  if (has_quantity(values, "window") && has_range)
    throw input_error("give either --window W or --from/--to/--step, not both");
  window_sweep sweep;
  bool is_sweep = false;
  if (has_quantity(values, "window")) {
    rational w = *read_quantity(values, "window", u);
    sweep = {{w, w}, rational(1)};
  } else if (has_range) {
    if (!has_quantity(values, "from")) throw input_error("a sweep needs --from A");
    sweep.from = *read_quantity(values, "from", u);
    sweep.to = read_quantity(values, "to", u).value_or(rational(c.longest_gap() + c.period()));
    sweep.step = read_quantity(values, "step", u).value_or(rational(1));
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
                      output::simulate_svg(
                          report, curve,
                          values.count("title") ? values["title"].as<std::string>() : std::string(),
                          axis_units(values, {"from", "to", "step"}, u)));
  }
  switch (format) {
    case output_format::json:
      print(output::simulate_json(report, u).dump() + "\n");
      break;
    case output_format::csv:
      print(output::simulate_csv(report));
      break;
    default:
      print(output::simulate_text(report, u, output.style));
  }
  return 0;
}

}  // namespace beams::cli
