// Options shared by identify, decode and plot identify: the family, symbol units, tolerance.
#include "cli/identification_options.hpp"

#include <fmt/format.h>

#include "beams/error.hpp"
#include "cli/family_options.hpp"
#include "cli/unit_options.hpp"

namespace beams::cli {

std::optional<rational> identification_setup::degrees_per_tick() const {
  if (!units.has_degrees()) return std::nullopt;
  return units.degrees_per_tick();
}

void add_identification_options(po::options_description& options) {
  options.add_options()(
      "family", po::value<std::vector<std::string>>()->multitoken(),
      "the codes: bit strings or paper:I (one word each), or one family file (search --save)");
  add_timing_options(options);
  options.add_options()("tolerance-us", po::value<std::string>()->default_value("0"),
                        "timing tolerance delta of the receiver, us");
  add_turret_speed_options(options, "for windows in degrees");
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
  const unit_choice units = read_units(values);
  setup.units = units.units;
  setup.tick_us = setup.units.tick_us();
  const symbol_timing& symbols = setup.units.timing();
  setup.bit_ticks = symbols.t1;
  const std::string tolerance = values["tolerance-us"].as<std::string>();
  const rational tolerance_us = parse_rational(tolerance, "--tolerance-us");
  if (tolerance_us < 0)
    throw input_error(fmt::format("invalid --tolerance-us '{}': must be >= 0", tolerance));
  setup.tolerance = tolerance_us / setup.tick_us;
  setup.specs = values["family"].as<std::vector<std::string>>();
  // One word that is not a code is a family file (search --save, verify --save): its codes
  // come with its own timing, which the timing options must not contradict.
  if (setup.specs.size() == 1 && !is_code_spec(setup.specs.front())) {
    if (units.timing_given)
      throw input_error(fmt::format(
          "--family '{}' is a family file with its own timing: drop --t1/--t0/--t1-us/--t0-us/"
          "--tick-us",
          setup.specs.front()));
    const family_file file = load_family(setup.specs.front());
    // A turret period in ticks counts the file's ticks.
    std::optional<turret_speed> turret = setup.units.turret();
    if (values.count("turret-period"))
      turret = turret_from_period_ticks(
          parse_rational(values["turret-period"].as<std::string>(), "--turret-period"),
          file.timing.tick_us);
    setup.units = unit_system(file.timing, turret);
    setup.tick_us = file.timing.tick_us;
    setup.tolerance = tolerance_us / setup.tick_us;
    setup.bit_ticks = file.timing.t1;
    setup.family = file.codes();
    setup.specs.clear();
    for (const family_beacon& b : file.beacons) {
      setup.specs.push_back(b.bits);
      setup.ids.push_back(b.id);
    }
    return setup;
  }
  for (const std::string& spec : setup.specs) {
    setup.family.push_back(code::parse(spec, symbols.t1, symbols.t0));
    setup.ids.push_back(static_cast<int>(setup.ids.size()) + 1);
  }
  return setup;
}

void add_window_options(po::options_description& options, bool single) {
  if (single) add_quantity_option(options, "window", "one window width W");
  add_quantity_option(options, "from", "start of a W range (default 0)");
  add_quantity_option(options, "to", "end of a W range (default: W_id + period)");
}

window_choice read_windows(const po::variables_map& values, const unit_system& units) {
  window_choice w;
  w.window = read_quantity(values, "window", units);
  w.from = read_quantity(values, "from", units);
  w.to = read_quantity(values, "to", units);
  if (w.window && (w.from || w.to))
    throw input_error(fmt::format("give either a window ({}) or a range ({}), not both",
                                  quantity_flag(values, "window"),
                                  quantity_flag(values, w.from ? "from" : "to")));
  for (const char* name : {"window", "from", "to"}) {
    const std::optional<rational>& v = name[0] == 'w' ? w.window : name[0] == 'f' ? w.from : w.to;
    if (v && *v < 0)
      throw input_error(fmt::format("invalid {}: must be >= 0", quantity_flag(values, name)));
  }
  if (w.from && w.to && *w.to < *w.from)
    throw input_error(fmt::format("contradictory {}: below the start {}", quantity_flag(values, "to"),
                                  quantity_flag(values, "from")));
  return w;
}

output::identification_family output_family(const identification_setup& s) {
  return output::identification_family{.codes = s.family,
                                       .specs = s.specs,
                                       .ids = s.ids,
                                       .tick_us = s.tick_us,
                                       .tolerance = s.tolerance,
                                       .bit_ticks = s.bit_ticks,
                                       .degrees_per_tick = s.degrees_per_tick()};
}

}  // namespace beams::cli
