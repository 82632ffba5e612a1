// Options shared by identify, decode and plot identify: the family, symbol units, tolerance.
#pragma once

#include <vector>

#include "beams/code.hpp"
#include "beams/rational.hpp"
#include "beams/units.hpp"
#include "cli/options.hpp"
#include "output/identification_output.hpp"

namespace beams::cli {

/// A family and its time units, as given on the command line.
struct identification_setup {
  std::vector<code> family;
  std::vector<std::string> specs;  ///< the --family words as given
  rational tick_us;                ///< microseconds per tick
  rational tolerance;              ///< ticks
  ticks bit_ticks = 1;             ///< duration of a 1 symbol: the unit of "bits"
  /// The beacons' IDs: a family file's, else the codes' positions 1, 2, ... on the command line.
  std::vector<int> ids;
  /// The symbol timing (the family file's, when one is given) and the turret speed, if any:
  /// what windows in us and degrees are converted with.
  unit_system units;
  /// Degrees per tick, when a turret speed is given.
  std::optional<rational> degrees_per_tick() const;
};

/// --family CODES..., the shared timing options (add_timing_options: --t1-us/--t0-us/--tick-us,
/// BeAMS defaults, or --t1/--t0 in ticks), --tolerance-us, and the turret speed
/// (add_turret_speed_options: --turret-rps, --turret-period-us, --turret-period).
void add_identification_options(po::options_description& options);
/// REQUIRES: --family given. Durations must be whole ticks; the tolerance may be any
/// non-negative number of microseconds (input_error otherwise, naming the option).
identification_setup identification_from(const po::variables_map& values);

/// The windows of identify and plot identify, in the user's units (add_quantity_option):
/// with `single`, one width --window/--window-us/--window-deg; always a range
/// --from/--to (each also -us and -deg). Degrees need the turret speed.
void add_window_options(po::options_description& options, bool single);
/// What they say, in ticks (exact): at most one of the width and the range.
struct window_choice {
  std::optional<rational> window, from, to;
};
/// input_error naming the flag as typed: a negative width or start, an end below the start,
/// a width together with a range, degrees without a turret speed.
window_choice read_windows(const po::variables_map& values, const unit_system& units);
/// The family and units as the output layer (output/identification_output) takes them.
output::identification_family output_family(const identification_setup& setup);

}  // namespace beams::cli
