// Physical units beside ticks: the timing and turret speed, durations and variances in us and degrees.
#include "output/units_output.hpp"

#include <fmt/format.h>

#include <cmath>

#include "output/text.hpp"

namespace beams::output {

json units_json(const unit_system& units) {
  const symbol_timing& t = units.timing();
  json out = json::make_object()
                 .set("tick_us", exact_json(t.tick_us))
                 .set("t1_ticks", t.t1)
                 .set("t0_ticks", t.t0)
                 .set("t1_us", exact_json(t.t1_us()))
                 .set("t0_us", exact_json(t.t0_us()));
  if (units.has_degrees()) {
    out.set("turret_period_us", exact_json(units.turret()->period_us))
        .set("turret_period_ticks", exact_json(units.turret_period_ticks()))
        .set("turret_rps", exact_json(units.turret()->revolutions_per_second()))
        .set("degrees_per_tick", exact_json(units.degrees_per_tick()))
        .set("degrees_per_tick_approx", approx(units.degrees_per_tick()));
  } else {
    out.set("turret_period_us", nullptr);
  }
  return out;
}

std::string timing_model_text(const timing_model& timing, const rational& tick_us) {
  if (timing.ideal()) return "exact (no timing distortion)";
  std::string out = fmt::format("+-{} us", to_decimal(timing.tolerance * tick_us));
  if (timing.relative != 0)
    out += fmt::format(" (or {} % of the duration, the larger)", to_decimal(100 * timing.relative));
  if (timing.mark_excess != 0)
    out += fmt::format(", mark excess {} us", to_decimal(timing.mark_excess * tick_us));
  return out;
}

std::string units_text(const unit_system& units) {
  const symbol_timing& t = units.timing();
  std::string out = fmt::format("1 tick = {} us; t1 = {} ticks = {} us, t0 = {} ticks = {} us",
                                decimal_text(t.tick_us), t.t1, decimal_text(t.t1_us()), t.t0,
                                decimal_text(t.t0_us()));
  if (units.has_degrees())
    out += fmt::format("; turret {} rev/s, period {} us = {} ticks, 1 tick = {} deg",
                       exact_text(units.turret()->revolutions_per_second()),
                       decimal_text(units.turret()->period_us),
                       exact_text(units.turret_period_ticks()),
                       exact_text(units.degrees_per_tick()));
  else
    out += "; no turret speed (no degrees)";
  return out;
}

json quantity_json(const rational& ticks, const unit_system& units) {
  json out = json::make_object()
                 .set("ticks", exact_json(ticks))
                 .set("us", exact_json(units.us_from_ticks(ticks)));
  if (units.has_degrees()) {
    const rational deg = units.degrees_from_ticks(ticks);
    out.set("deg", exact_json(deg)).set("deg_approx", approx(deg));
  }
  return out;
}

std::string quantity_text(const rational& ticks, const unit_system& units) {
  std::string out =
      fmt::format("{} ticks = {} us", exact_text(ticks), decimal_text(units.us_from_ticks(ticks)));
  if (units.has_degrees())
    out += fmt::format(" = {:.6g} deg", approx(units.degrees_from_ticks(ticks)));
  return out;
}

json& set_variance_units(json& out, const rational& ticks2, const unit_system& units) {
  const rational us2 = units.tick_us() * units.tick_us();
  out.set("variance_us2", exact_json(ticks2 * us2))
      .set("sigma_us_approx", std::sqrt(approx(ticks2 * us2)));
  if (units.has_degrees()) {
    const rational deg = units.degrees_per_tick(), deg2 = deg * deg;
    out.set("variance_deg2", exact_json(ticks2 * deg2))
        .set("sigma_deg_approx", std::sqrt(approx(ticks2 * deg2)));
  }
  return out;
}

json variance_units_json(const rational& ticks2, const unit_system& units) {
  json out = json::make_object();
  return set_variance_units(out, ticks2, units);
}

std::string sigma_text(const rational& ticks2, const unit_system& units) {
  const rational us = units.tick_us();
  std::string out = fmt::format("sigma ~ {:.4g} us", std::sqrt(approx(ticks2 * us * us)));
  if (units.has_degrees()) {
    const rational deg = units.degrees_per_tick();
    out += fmt::format(" = {:.4g} deg", std::sqrt(approx(ticks2 * deg * deg)));
  }
  return out;
}

}  // namespace beams::output
