// Physical units: exact conversions between ticks, microseconds and degrees.
#include "beams/units.hpp"

#include <fmt/format.h>

#include <limits>

#include "beams/error.hpp"

namespace beams {

namespace {

// Every message names its parameters through param(), so the command line can say the flag
// (--t1-us) and the library's what() says the key (t1_us); values are quoted as decimals.

void require_positive(const rational& value, std::string_view key) {
  if (value <= 0)
    throw input_error(
        fmt::format("invalid {} '{}': must be > 0", param(key), to_decimal(value)));
}

ticks symbol_ticks(const rational& value, std::string_view key) {
  if (denominator(value) != 1 || value < 1 || value > max_symbol_ticks)
    throw input_error(fmt::format("invalid {} '{}' ticks: expected a whole number in 1..{}",
                                  param(key), to_decimal(value), max_symbol_ticks));
  return static_cast<ticks>(numerator(value));
}

ticks whole_symbol(const rational& us, const rational& tick_us, std::string_view key) {
  require_positive(us, key);
  const rational n = us / tick_us;
  if (denominator(n) != 1)
    throw input_error(fmt::format(
        "invalid {} '{}' us: not a whole number of ticks of {} = {} us ({} ticks)", param(key),
        to_decimal(us), param("tick_us"), to_decimal(tick_us), to_string(n)));
  if (n > max_symbol_ticks)
    throw input_error(fmt::format("invalid {} '{}' us: {} ticks of {} = {} us, at most {}",
                                  param(key), to_decimal(us), to_string(n), param("tick_us"),
                                  to_decimal(tick_us), max_symbol_ticks));
  return static_cast<ticks>(numerator(n));
}

}  // namespace

symbol_timing timing_in_ticks(ticks t1, ticks t0, const rational& tick_us) {
  require_positive(tick_us, "tick_us");
  symbol_timing timing;
  timing.tick_us = tick_us;
  timing.t1 = symbol_ticks(rational(t1), "t1");
  timing.t0 = symbol_ticks(rational(t0), "t0");
  return timing;
}

symbol_timing timing_in_us(const rational& t1_us, const rational& t0_us, const rational& tick_us) {
  require_positive(tick_us, "tick_us");
  symbol_timing timing;
  timing.tick_us = tick_us;
  timing.t1 = whole_symbol(t1_us, tick_us, "t1_us");
  timing.t0 = whole_symbol(t0_us, tick_us, "t0_us");
  return timing;
}

turret_speed turret_from_rps(const rational& rps) {
  require_positive(rps, "turret_rps");
  return {rational(1000000) / rps};
}

turret_speed turret_from_period_us(const rational& period_us) {
  require_positive(period_us, "turret_period_us");
  return {period_us};
}

turret_speed turret_from_period_ticks(const rational& period_ticks, const rational& tick_us) {
  require_positive(period_ticks, "turret_period");
  require_positive(tick_us, "tick_us");
  return {period_ticks * tick_us};
}

const char* unit_name(unit u) {
  switch (u) {
    case unit::tick:
      return "ticks";
    case unit::us:
      return "us";
    case unit::deg:
      return "deg";
  }
  return "?";
}

rational unit_system::us_from_ticks(const rational& duration) const {
  return duration * timing_.tick_us;
}

rational unit_system::ticks_from_us(const rational& us) const {
  return us / timing_.tick_us;
}

rational unit_system::degrees_per_tick(std::string_view quantity) const {
  if (!turret_)
    throw input_error(fmt::format(
        "{} in degrees needs a turret speed ({}, {} or {})", quantity, param("turret_rps"),
        param("turret_period_us"), param("turret_period")));
  return 360 * timing_.tick_us / turret_->period_us;
}

rational unit_system::degrees_from_ticks(const rational& duration) const {
  return duration * degrees_per_tick();
}

rational unit_system::ticks_from_degrees(const rational& degrees, std::string_view quantity) const {
  return degrees / degrees_per_tick(quantity);
}

rational unit_system::turret_period_ticks() const {
  return 360 / degrees_per_tick("the turret period");
}

ticks unit_system::whole_turret_period_ticks() const {
  const rational t = turret_period_ticks();
  if (denominator(t) != 1 || t > rational(std::numeric_limits<ticks>::max() / 2))
    throw input_error(fmt::format(
        "invalid {} '{}' ticks ({} us with {} = {} us): the turret lattice needs a whole "
        "number of ticks",
        param("turret_period"), to_decimal(t), to_decimal(turret_->period_us), param("tick_us"),
        to_decimal(timing_.tick_us)));
  return static_cast<ticks>(numerator(t));
}

rational unit_system::to_ticks(const rational& value, unit u, std::string_view quantity) const {
  switch (u) {
    case unit::us:
      return ticks_from_us(value);
    case unit::deg:
      return ticks_from_degrees(value, quantity);
    case unit::tick:
      break;
  }
  return value;
}

rational unit_system::from_ticks(const rational& duration, unit u) const {
  switch (u) {
    case unit::us:
      return us_from_ticks(duration);
    case unit::deg:
      return degrees_from_ticks(duration);
    case unit::tick:
      break;
  }
  return duration;
}

}  // namespace beams
