// The unit options every subcommand shares: symbol timing, turret speed, quantities with a unit.
#include "cli/unit_options.hpp"

#include <fmt/format.h>

#include "beams/error.hpp"

namespace beams::cli {

namespace {

bool given(const po::variables_map& values, const std::string& name) {
  return values.count(name) && !values[name].defaulted();
}

std::optional<rational> rational_flag(const po::variables_map& values, const std::string& name) {
  if (!values.count(name)) return std::nullopt;
  return parse_rational(values[name].as<std::string>(), "--" + name);
}

/// "--window-deg '3'": how a quantity's errors (degrees without a turret speed) name it.
std::string quoted_flag(const std::string& flag, const std::string& text) {
  return fmt::format("--{} '{}'", flag, text);
}

/// The flags of one quantity that were given, in the order ticks, us, deg.
std::vector<std::pair<std::string, unit>> quantity_forms(const po::variables_map& values,
                                                         const std::string& name) {
  std::vector<std::pair<std::string, unit>> forms;
  for (auto [suffix, u] :
       {std::pair<const char*, unit>{"", unit::tick}, {"-us", unit::us}, {"-deg", unit::deg}})
    if (values.count(name + suffix)) forms.emplace_back(name + suffix, u);
  if (forms.size() > 1)
    throw input_error(fmt::format("give only one of --{} and --{}: they set the same quantity",
                                  forms[0].first, forms[1].first));
  return forms;
}

}  // namespace

void add_timing_options(po::options_description& options) {
  options.add_options()("t1-us", po::value<std::string>(),
                        "duration of a 1 symbol, us (default 30.8, BeAMS)")(
      "t0-us", po::value<std::string>(), "duration of a 0 symbol, us (default: the 1 symbol's)")(
      "tick-us", po::value<std::string>()->default_value("0.1"),
      "duration of one tick, us (BeAMS: 0.1); durations are whole ticks")(
      "t1", po::value<long long>(),
      "duration of a 1 symbol in ticks (instead of --t1-us; the report's unit bits: --t1 1 --t0 "
      "1)")("t0", po::value<long long>(),
            "duration of a 0 symbol in ticks (default: the 1 symbol's)");
}

void add_turret_speed_options(po::options_description& options, const std::string& use) {
  options.add_options()(
      "turret-rps", po::value<std::string>(),
      ("turret speed, revolutions per second, or a range A:B (" + use + ")").c_str())(
      "turret-period-us", po::value<std::string>(),
      "turret revolution time, us (BeAMS: 99840), or a range A:B; instead of --turret-rps")(
      "turret-period", po::value<std::string>(),
      "turret revolution time in ticks (BeAMS: 998400), or a range A:B; instead of --turret-rps");
}

void add_timing_model_options(po::options_description& options) {
  options.add_options()("tolerance-us", po::value<std::string>(),
                        "receiver timing tolerance: every burst and gap is measured within "
                        "max(this, --tolerance-rel x duration) of its true length, us (default 0)")(
      "tolerance-rel", po::value<std::string>(),
      "relative timing tolerance, a fraction of the duration in [0, 1) (default 0)")(
      "mark-excess-us", po::value<std::string>(),
      "bursts are measured longer, gaps shorter, by this much, us (default 0)");
}

std::optional<timing_model> read_timing_model(const po::variables_map& values,
                                              const rational& tick_us) {
  auto given = [&](const char* name) { return values.count(name) > 0; };
  if (!given("tolerance-us") && !given("tolerance-rel") && !given("mark-excess-us"))
    return std::nullopt;
  auto value = [&](const char* name) {
    return given(name) ? parse_rational(values[name].as<std::string>(), std::string("--") + name)
                       : rational(0);
  };
  return make_timing_model(value("tolerance-us"), value("tolerance-rel"), value("mark-excess-us"),
                           tick_us);
}

unit_choice read_units(const po::variables_map& values) {
  unit_choice choice;
  const rational tick_us = rational_flag(values, "tick-us").value_or(beams_tick_us);
  if (tick_us <= 0)
    throw input_error(
        fmt::format("invalid --tick-us '{}': must be > 0", values["tick-us"].as<std::string>()));
  const bool in_ticks = values.count("t1") || values.count("t0");
  const bool in_us = values.count("t1-us") || values.count("t0-us");
  if (in_ticks && in_us)
    throw input_error(fmt::format(
        "give the symbol durations in ticks (--t1/--t0) or in us (--t1-us/--t0-us), not both (got "
        "--{} and --{})",
        values.count("t1") ? "t1" : "t0", values.count("t1-us") ? "t1-us" : "t0-us"));
  choice.timing_given = in_ticks || in_us || given(values, "tick-us");
  symbol_timing timing;
  if (in_ticks) {
    const rational default_t1 = beams_symbol_us / tick_us;
    std::optional<long long> t1, t0;
    if (values.count("t1")) t1 = values["t1"].as<long long>();
    if (values.count("t0")) t0 = values["t0"].as<long long>();
    if (!t1 && denominator(default_t1) != 1)
      throw input_error(
          fmt::format("--t0 alone: the default 1 symbol (30.8 us) is not whole ticks of --tick-us "
                      "{}; give --t1",
                      to_string(tick_us)));
    const ticks one =
        t1 ? checked_symbol_ticks(*t1, "--t1") : static_cast<ticks>(numerator(default_t1));
    const ticks zero = t0 ? checked_symbol_ticks(*t0, "--t0") : one;
    timing = timing_in_ticks(one, zero, tick_us);
  } else {
    const rational t1_us = rational_flag(values, "t1-us").value_or(beams_symbol_us);
    const rational t0_us = rational_flag(values, "t0-us").value_or(t1_us);
    timing = timing_in_us(t1_us, t0_us, tick_us);
  }
  std::optional<turret_speed> turret;
  std::vector<std::string> speeds;
  for (const char* name : {"turret-rps", "turret-period-us", "turret-period"})
    if (values.count(name)) speeds.emplace_back(name);
  if (speeds.size() > 1)
    throw input_error(
        fmt::format("give one turret speed: --{} and --{} both set it", speeds[0], speeds[1]));
  if (!speeds.empty()) {
    const std::string& name = speeds.front();
    const std::string& text = values[name].as<std::string>();
    auto speed = [&](std::string_view part) {
      const rational value = parse_rational(part, "--" + name);
      if (name == "turret-rps") return turret_from_rps(value);
      if (name == "turret-period-us") return turret_from_period_us(value);
      return turret_from_period_ticks(value, tick_us);
    };
    const std::size_t colon = text.find(':');
    if (colon == std::string::npos) {
      turret = speed(text);
    } else {
      turret_speed a = speed(std::string_view(text).substr(0, colon));
      turret_speed b = speed(std::string_view(text).substr(colon + 1));
      if (name == "turret-rps" ? a.period_us < b.period_us : a.period_us > b.period_us)
        throw input_error(fmt::format("invalid --{} '{}': expected A:B with A <= B", name, text));
      if (a.period_us < b.period_us) std::swap(a, b);  // a: the slow end
      turret = a;
      if (b != a) choice.turret_fast = b;
    }
    choice.turret_given = true;
  }
  choice.units = unit_system(timing, turret);
  return choice;
}

unit_system unit_choice::fast_units() const {
  return turret_fast ? unit_system(units.timing(), turret_fast) : units;
}

void add_quantity_option(po::options_description& options, const std::string& name,
                         const std::string& meaning, bool degrees) {
  options.add_options()(name.c_str(), po::value<std::string>(),
                        (meaning + ", in ticks: integer, p/q or decimal").c_str())(
      (name + "-us").c_str(), po::value<std::string>(), (meaning + ", in us").c_str());
  if (degrees)
    options.add_options()(
        (name + "-deg").c_str(), po::value<std::string>(),
        (meaning + ", in degrees of turret rotation (needs a turret speed)").c_str());
}

std::optional<unit> quantity_unit(const po::variables_map& values, const std::string& name) {
  const auto forms = quantity_forms(values, name);
  if (forms.empty()) return std::nullopt;
  return forms.front().second;
}

plot_units axis_units(const po::variables_map& values, std::initializer_list<const char*> names,
                      const unit_system& units) {
  for (const char* name : names)
    if (const std::optional<unit> given = quantity_unit(values, name))
      return plot_units_in(*given, units);
  return plot_units{};
}

bool has_quantity(const po::variables_map& values, const std::string& name) {
  return !quantity_forms(values, name).empty();
}

std::optional<std::string> quantity_as_typed(const po::variables_map& values,
                                             const std::string& name) {
  const auto forms = quantity_forms(values, name);
  if (forms.empty()) return std::nullopt;
  return quoted_flag(forms.front().first, values[forms.front().first].as<std::string>());
}

std::string quantity_flag(const po::variables_map& values, const std::string& name) {
  return quantity_as_typed(values, name).value();
}

std::optional<rational> read_quantity(const po::variables_map& values, const std::string& name,
                                      const unit_system& units) {
  const auto forms = quantity_forms(values, name);
  if (forms.empty()) return std::nullopt;
  const auto& [flag, u] = forms.front();
  const std::string& text = values[flag].as<std::string>();
  return units.to_ticks(parse_rational(text, "--" + flag), u, quoted_flag(flag, text));
}

void add_quantity_range_option(po::options_description& options, const std::string& name,
                               const std::string& meaning) {
  options.add_options()(name.c_str(), po::value<std::string>(),
                        (meaning + " A:B, in ticks (integers, p/q or decimals)").c_str())(
      (name + "-us").c_str(), po::value<std::string>(), (meaning + " A:B, in us").c_str())(
      (name + "-deg").c_str(), po::value<std::string>(),
      (meaning + " A:B, in degrees of turret rotation (needs a turret speed)").c_str());
}

std::optional<quantity_range> read_quantity_range(const po::variables_map& values,
                                                  const std::string& name,
                                                  const unit_system& units) {
  const auto forms = quantity_forms(values, name);
  if (forms.empty()) return std::nullopt;
  const auto& [flag, u] = forms.front();
  const std::string text = values[flag].as<std::string>();
  const auto colon = text.find(':');
  if (colon == std::string::npos || text.find(':', colon + 1) != std::string::npos)
    throw input_error(
        fmt::format("invalid --{} '{}': expected A:B in {}", flag, text, unit_name(u)));
  auto end = [&](const std::string& part) -> std::optional<rational> {
    if (part.empty()) return std::nullopt;
    return units.to_ticks(parse_rational(part, "--" + flag), u, quoted_flag(flag, text));
  };
  quantity_range range{end(text.substr(0, colon)), end(text.substr(colon + 1))};
  if (range.from && range.to && *range.from > *range.to)
    throw input_error(fmt::format("contradictory --{} '{}': A is above B", flag, text));
  return range;
}

}  // namespace beams::cli
