// Physical units beside ticks: the timing and turret speed, durations and variances in us and degrees.
#pragma once

#include <string>

#include "beams/json.hpp"
#include "beams/rational.hpp"
#include "beams/timing_model.hpp"
#include "beams/units.hpp"

namespace beams::output {

/// The units as JSON: tick_us, t1/t0 in ticks and us, and the turret (period in us and in
/// ticks, rev/s, degrees per tick) when known, else `turret_period_us` null. Exact values as
/// "p/q" strings.
json units_json(const unit_system& units);
/// The same as one text line ("1 tick = 0.1 us; t1 = 308 ticks = 30.8 us, ...").
std::string units_text(const unit_system& units);

/// (A timing model as JSON: beams::timing_model_json of family_file.hpp, the one writer.)
/// One phrase: "exact" or "+-3 us (or 25 % of the duration, the larger), mark excess 20 us".
std::string timing_model_text(const timing_model& timing, const rational& tick_us);

/// A duration or window given in ticks, with its value in us (and degrees when known):
/// {"ticks": "336", "us": "168/5", "deg": "...", "deg_approx": ...}.
json quantity_json(const rational& ticks, const unit_system& units);
/// "336 ticks = 33.6 us = 0.121154 deg" (us as an exact decimal or p/q, degrees rounded).
std::string quantity_text(const rational& ticks, const unit_system& units);

/// Sets a variance given in ticks^2 in us^2 (and deg^2 when degrees are known), with sigma
/// beside, as members of `out`: `variance_us2` ("p/q"), `sigma_us_approx`, `variance_deg2`,
/// `sigma_deg_approx`. Returns `out`.
json& set_variance_units(json& out, const rational& ticks2, const unit_system& units);
/// The same members in an object of their own.
json variance_units_json(const rational& ticks2, const unit_system& units);
/// "sigma ~ 1.23 us = 0.00443 deg" for a variance in ticks^2 (floats, for reading).
std::string sigma_text(const rational& ticks2, const unit_system& units);

}  // namespace beams::output
