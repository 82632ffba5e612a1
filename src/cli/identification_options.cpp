// Options shared by identify, decode and plot identify: the family, symbol units, timing model.
#include "cli/identification_options.hpp"

#include <fmt/format.h>

#include "beams/error.hpp"
#include "beams/identification.hpp"
#include "beams/identification_size.hpp"
#include "beams/search/candidates.hpp"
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
  add_turret_speed_options(options, "for windows in degrees");
  add_timing_model_options(options);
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
  if (units.turret_fast)
    throw input_error("identify, decode and plot identify take one turret speed, not a range A:B "
                      "(a range is for search, verify and check)");
  setup.units = units.units;
  setup.tick_us = setup.units.tick_us();
  const symbol_timing& symbols = setup.units.timing();
  setup.bit_ticks = symbols.t1;
  if (auto timing = read_timing_model(values, setup.tick_us)) setup.timing = *timing;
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
    const auto timing = read_timing_model(values, setup.tick_us);
    setup.timing = timing ? *timing : file.design.timing;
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
    throw input_error(fmt::format("give either --window or --from/--to, not both (got {} and {})",
                                  quantity_flag(values, "window"),
                                  quantity_flag(values, w.from ? "from" : "to")));
  // A window is a width, > 0; a range starts at 0 at the least and ends above it. Messages
  // quote the option as typed, in its unit.
  auto refuse = [&](const char* name, const char* bound) {
    throw input_error(fmt::format("invalid {}: must be {} {}", quantity_flag(values, name), bound,
                                  unit_name(*quantity_unit(values, name))));
  };
  if (w.window && *w.window <= 0) refuse("window", "> 0");
  if (w.from && *w.from < 0) refuse("from", ">= 0");
  if (w.to && *w.to <= 0) refuse("to", "> 0");
  if (w.from && w.to && *w.to < *w.from)
    throw input_error(fmt::format("contradictory {} {}: A is above B", quantity_flag(values, "from"),
                                  quantity_flag(values, "to")));
  return w;
}

output::identification_family output_family(const identification_setup& s) {
  return output::identification_family{.codes = s.family,
                                       .specs = s.specs,
                                       .ids = s.ids,
                                       .tick_us = s.tick_us,
                                       .timing = s.timing,
                                       .bit_ticks = s.bit_ticks,
                                       .degrees_per_tick = s.degrees_per_tick()};
}

}  // namespace beams::cli
