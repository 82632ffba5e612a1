// Options shared by identify, decode and plot identify: the family, symbol units, tolerance.
#pragma once

#include <vector>

#include "beams/code.hpp"
#include "beams/rational.hpp"
#include "beams/timing_model.hpp"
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
  std::optional<rational> turret_period_us;
  /// Degrees per tick, when a turret period is given.
  std::optional<rational> degrees_per_tick() const;
};

/// --family CODES..., the timing options of add_timing_options() (--t1-us/--t0-us/--tick-us,
/// BeAMS defaults, or --t1/--t0 in ticks; read by read_units(), so the conflicts between them
/// are refused as in every subcommand), the timing model (--tolerance-us, --tolerance-rel,
/// --mark-excess-us), --turret-period-us.
void add_identification_options(po::options_description& options);
/// REQUIRES: --family given. Durations must be whole ticks; the tolerances may be any
/// non-negative number of microseconds (input_error otherwise, naming the option). A family
/// file's own timing model applies unless a timing model option is given.
identification_setup identification_from(const po::variables_map& values);
/// The family and units as the output layer (output/identification_output) takes them.
output::identification_family output_family(const identification_setup& setup);

}  // namespace beams::cli
