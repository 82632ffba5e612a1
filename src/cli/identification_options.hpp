// Options shared by identify, decode and plot identify: the family, symbol units, tolerance.
#pragma once

#include <vector>

#include "beams/code.hpp"
#include "beams/rational.hpp"
#include "beams/timing_model.hpp"
#include "beams/units.hpp"
#include "cli/options.hpp"
#include "output/identification_output.hpp"

namespace beams::cli {

/// A family and its time units, as given on the command line.
struct identification_setup {
  std::vector<code> family;
  std::vector<std::string> specs;  ///< the --family words as given
  rational tick_us;                ///< microseconds per tick
  timing_model timing;             ///< the options', else the family file's, else ideal
  ticks bit_ticks = 1;             ///< duration of a 1 symbol: the unit of "bits"
  /// The beacons' IDs: a family file's, else the codes' positions 1, 2, ... on the command line.
  std::vector<int> ids;
  /// The symbol timing (the family file's, when one is given) and the turret speed, if any:
  /// what windows in us and degrees are converted with.
  unit_system units;
  /// Degrees per tick, when a turret speed is given.
  std::optional<rational> degrees_per_tick() const;
};

/// --family CODES..., the timing options of add_timing_options() (--t1-us/--t0-us/--tick-us,
/// BeAMS defaults, or --t1/--t0 in ticks; read by read_units(), so the conflicts between them
/// are refused as in every subcommand), the timing model (--tolerance-us, --tolerance-rel,
/// --mark-excess-us), and the turret speed (add_turret_speed_options: --turret-rps,
/// --turret-period-us, --turret-period).
void add_identification_options(po::options_description& options);
/// REQUIRES: --family given. Durations must be whole ticks; the tolerances may be any
/// non-negative number of microseconds (input_error otherwise, naming the option). A family
/// file's own timing model applies unless a timing model option is given.
identification_setup identification_from(const po::variables_map& values);
/// Refuses, naming --family and the limit, a family too large for `command` (identify, plot
/// identify): more than max_identification_codes codes or max_identification_bursts bursts.
void check_identification_family(const identification_setup& setup, std::string_view command);
/// Refuses, before any analysis, a window (`from` nullopt: one window `to`) or range [from, to]
/// of family code `i` whose identification work (identification_work) is above
/// max_identification_work. `given` names what the user typed ("--window 5", "--from 0 --to
/// 9", or the default range in words), `advice` what to change. Returns the work.
double check_identification_work(const identification_setup& setup, std::size_t i,
                               const std::optional<rational>& from, const rational& to,
                               std::string_view command, const std::string& given,
                               std::string_view advice);

/// The same for the sum of every code's work (`total`), naming --family.
void check_identification_total(double total, const identification_setup& setup,
                                std::string_view command, const std::string& given);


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
