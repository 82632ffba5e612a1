// Options shared by identify, decode and plot identify: the family, symbol units, tolerance.
#include "cli/identification_options.hpp"

#include <fmt/format.h>

#include "beams/error.hpp"
#include "beams/identification.hpp"
#include "beams/identification_size.hpp"
#include "beams/search/candidates.hpp"
#include "cli/family_options.hpp"

namespace beams::cli {

std::optional<rational> identification_setup::degrees_per_tick() const {
  if (!turret_period_us) return std::nullopt;
  return 360 * tick_us / *turret_period_us;
}

void add_identification_options(po::options_description& options) {
  options.add_options()(
      "family", po::value<std::vector<std::string>>()->multitoken(),
      "the codes: bit strings or paper:I (one word each), or one family file (search --save)")(
      "t1-us", po::value<std::string>()->default_value("30.8"), "duration of a 1 symbol, us")(
      "t0-us", po::value<std::string>(), "duration of a 0 symbol, us (default: --t1-us)")(
      "tick-us", po::value<std::string>()->default_value("0.1"), "duration of one tick, us")(
      "t1", po::value<long long>(), "duration of a 1 symbol in ticks (instead of --t1-us)")(
      "t0", po::value<long long>(), "duration of a 0 symbol in ticks (default: --t1)")(
      "tolerance-us", po::value<std::string>()->default_value("0"),
      "timing tolerance delta of the receiver, us")("turret-period-us", po::value<std::string>(),
                                                    "turret period, us (for degrees)");
}

namespace {

/// Whether `text` is a code (bits, paper:I, paper:I/NC) rather than the path of a file.
bool is_code_spec(std::string_view text) {
  if (text.starts_with("paper:")) return true;
  return !text.empty() && text.find_first_not_of("01") == std::string_view::npos;
}

}  // namespace

identification_setup identification_from(const po::variables_map& values) {
  identification_setup setup;
  if (!values.count("family"))
    throw input_error("missing --family: give the codes, e.g. --family paper:1 paper:2");
  setup.tick_us = parse_rational(values["tick-us"].as<std::string>(), "--tick-us");
  if (setup.tick_us <= 0)
    throw input_error(
        fmt::format("invalid --tick-us '{}': must be > 0", values["tick-us"].as<std::string>()));
  search::symbol_ticks symbols;
  if (values.count("t1")) {
    symbols.t1 = checked_symbol_ticks(values["t1"].as<long long>(), "--t1");
    symbols.t0 = values.count("t0") ? checked_symbol_ticks(values["t0"].as<long long>(), "--t0")
                                    : symbols.t1;
  } else {
    if (values.count("t0")) throw input_error("--t0 (ticks) needs --t1 (ticks)");
    search::receiver_limits limits;
    limits.tick_us = setup.tick_us;
    limits.t1_us = parse_rational(values["t1-us"].as<std::string>(), "--t1-us");
    limits.t0_us = values.count("t0-us")
                       ? parse_rational(values["t0-us"].as<std::string>(), "--t0-us")
                       : limits.t1_us;
    symbols = search::to_ticks(limits);
  }
  setup.bit_ticks = symbols.t1;
  const std::string tolerance = values["tolerance-us"].as<std::string>();
  const rational tolerance_us = parse_rational(tolerance, "--tolerance-us");
  if (tolerance_us < 0)
    throw input_error(fmt::format("invalid --tolerance-us '{}': must be >= 0", tolerance));
  setup.tolerance = tolerance_us / setup.tick_us;
  if (values.count("turret-period-us")) {
    const std::string text = values["turret-period-us"].as<std::string>();
    setup.turret_period_us = parse_rational(text, "--turret-period-us");
    if (*setup.turret_period_us <= 0)
      throw input_error(fmt::format("invalid --turret-period-us '{}': must be > 0", text));
  }
  setup.specs = values["family"].as<std::vector<std::string>>();
  // One word that is not a code is a family file (search --save, verify --save): its codes
  // come with its own timing, which the timing options must not contradict.
  if (setup.specs.size() == 1 && !is_code_spec(setup.specs.front())) {
    if (!values["t1-us"].defaulted() || values.count("t0-us") || values.count("t1") ||
        values.count("t0") || !values["tick-us"].defaulted())
      throw input_error(fmt::format(
          "--family '{}' is a family file with its own timing: drop --t1/--t0/--t1-us/--t0-us/"
          "--tick-us",
          setup.specs.front()));
    const family_file file = load_family(setup.specs.front());
    setup.tick_us = file.timing.tick_us;
    setup.tolerance = tolerance_us / setup.tick_us;
    setup.bit_ticks = file.timing.t1;
    setup.family = file.codes();
    setup.specs.clear();
    for (const family_beacon& b : file.beacons) setup.specs.push_back(b.bits);
    return setup;
  }
  for (const std::string& spec : setup.specs)
    setup.family.push_back(code::parse(spec, symbols.t1, symbols.t0));
  return setup;
}

void check_identification_family(const identification_setup& setup, std::string_view command) {
  const std::size_t n = setup.family.size();
  if (n > max_identification_codes)
    throw input_error(fmt::format("invalid --family: {} codes, more than the {} {} takes", n,
                                  max_identification_codes, command));
  std::size_t bursts = 0;
  for (const code& c : setup.family) bursts += burst_profile(c).size();
  if (bursts > max_identification_bursts)
    throw input_error(fmt::format(
        "invalid --family: its codes have {} bursts in all, more than the {} {} takes (W_id "
        "compares every burst of every pair); use fewer or shorter codes",
        bursts, max_identification_bursts, command));
}

double check_identification_work(const identification_setup& setup, std::size_t i,
                                 const std::optional<rational>& from, const rational& to,
                                 std::string_view command, const std::string& given,
                                 std::string_view advice) {
  const double work = identification_work(setup.family, i, from, to);
  if (work <= max_identification_work) return work;
  const code& c = setup.family[i];
  throw input_error(fmt::format(
      "{}: {} for code {} ({} bits, period {} ticks) needs about {:.2g} piece evaluations, more "
      "than the {:.0e} {} takes; {}",
      command, given, i + 1, c.bits().size(), c.period(), work, max_identification_work, command,
      advice));
}

void check_identification_total(double total, const identification_setup& setup,
                                std::string_view command, const std::string& given) {
  if (total <= max_identification_work) return;
  throw input_error(fmt::format(
      "{}: {} for the {} codes of --family needs about {:.2g} piece evaluations in all, more "
      "than the {:.0e} {} takes; use fewer codes or a narrower range",
      command, given, setup.family.size(), total, max_identification_work, command));
}

output::identification_family output_family(const identification_setup& s) {
  return output::identification_family{.codes = s.family,
                                       .specs = s.specs,
                                       .tick_us = s.tick_us,
                                       .tolerance = s.tolerance,
                                       .bit_ticks = s.bit_ticks,
                                       .degrees_per_tick = s.degrees_per_tick()};
}

}  // namespace beams::cli
