// Physical units: symbol timing in ticks and microseconds, turret speed, exact conversions.
#pragma once

#include <optional>
#include <string_view>

#include "beams/code.hpp"
#include "beams/rational.hpp"

namespace beams {

/// The BeAMS timing (report section 1.2): ticks of 0.1 us, symbols of 30.8 us = 308 ticks.
inline const rational beams_tick_us{1, 10};
inline const rational beams_symbol_us{154, 5};

/// How long the symbols last: a 1 lasts t1 ticks, a 0 lasts t0 ticks, one tick lasts
/// tick_us microseconds. Invariants (kept by the make_* functions): tick_us > 0 and
/// 1 <= t1, t0 <= max_symbol_ticks. The default is BeAMS.
struct symbol_timing {
  rational tick_us = beams_tick_us;
  ticks t1 = 308, t0 = 308;
  rational t1_us() const { return t1 * tick_us; }
  rational t0_us() const { return t0 * tick_us; }
  friend bool operator==(const symbol_timing&, const symbol_timing&) = default;
};

/// Timing from symbol durations in ticks. Throws input_error naming param("tick_us"),
/// param("t1") or param("t0") when tick_us <= 0 or a duration is outside 1..max_symbol_ticks.
/// (Every error of this header names its parameters through param(), see beams/error.hpp:
/// what() spells the key, a front end its own name for it.)
symbol_timing timing_in_ticks(ticks t1, ticks t0, const rational& tick_us = beams_tick_us);
/// Timing from symbol durations in microseconds, exactly: t1_us / tick_us must be a whole
/// number of ticks (30.8 us with 0.1 us ticks is 308). Throws input_error naming
/// param("t1_us"), param("t0_us") and/or param("tick_us") otherwise.
symbol_timing timing_in_us(const rational& t1_us, const rational& t0_us,
                           const rational& tick_us = beams_tick_us);

/// A turret speed, held as the duration of one revolution in microseconds (exact).
/// Invariant: period_us > 0.
struct turret_speed {
  rational period_us;
  /// Revolutions per second, 10^6 / period_us (exact).
  rational revolutions_per_second() const { return rational(1000000) / period_us; }
  friend bool operator==(const turret_speed&, const turret_speed&) = default;
};
/// From revolutions per second (> 0, else input_error naming param("turret_rps")).
turret_speed turret_from_rps(const rational& rps);
/// From the revolution time in microseconds (> 0, else input_error naming
/// param("turret_period_us")).
turret_speed turret_from_period_us(const rational& period_us);
/// From the revolution time in ticks of `tick_us` (both > 0, else input_error naming
/// param("turret_period") or param("tick_us")).
turret_speed turret_from_period_ticks(const rational& period_ticks, const rational& tick_us);

/// The three units a window, a time or an angle can be given in.
enum class unit { tick, us, deg };
/// "ticks", "us", "deg".
const char* unit_name(unit u);

/// Exact conversions between ticks, microseconds and degrees, for one symbol timing and,
/// when known, one turret speed (degrees need it: the turret turns 360 degrees per period).
class unit_system {
 public:
  unit_system() = default;
  explicit unit_system(symbol_timing timing, std::optional<turret_speed> turret = std::nullopt)
      : timing_(std::move(timing)), turret_(std::move(turret)) {}

  const symbol_timing& timing() const { return timing_; }
  const std::optional<turret_speed>& turret() const { return turret_; }
  const rational& tick_us() const { return timing_.tick_us; }
  bool has_degrees() const { return turret_.has_value(); }

  /// ticks * tick_us; exact.
  rational us_from_ticks(const rational& duration) const;
  /// us / tick_us; exact (not necessarily a whole number of ticks).
  rational ticks_from_us(const rational& us) const;
  /// 360 * tick_us / turret period in us; exact. Throws input_error when no turret speed is
  /// known (degrees need one): the message starts with `quantity`, the caller's text for what
  /// was asked in degrees, and names param("turret_rps"), param("turret_period_us") and
  /// param("turret_period") as the ways to give the speed.
  rational degrees_per_tick(std::string_view quantity = "an angle") const;
  rational degrees_from_ticks(const rational& duration) const;
  rational ticks_from_degrees(const rational& degrees,
                              std::string_view quantity = "an angle") const;
  /// The turret revolution in ticks, exact (REQUIRES: has_degrees(), else input_error).
  rational turret_period_ticks() const;
  /// The same as a whole number of ticks, which the turret lattice needs; input_error
  /// naming param("turret_period") and param("tick_us") when it is not one or does not fit.
  ticks whole_turret_period_ticks() const;

  /// `value` in unit `u` converted to ticks (exact); `quantity` names it in errors.
  rational to_ticks(const rational& value, unit u, std::string_view quantity) const;
  /// `ticks` in unit `u` (exact).
  rational from_ticks(const rational& duration, unit u) const;

  friend bool operator==(const unit_system&, const unit_system&) = default;

 private:
  symbol_timing timing_;
  std::optional<turret_speed> turret_;
};

}  // namespace beams
