// The unit options every subcommand shares: symbol timing, turret speed, quantities with a unit.
#pragma once

#include <optional>
#include <string>
#include <utility>

#include "beams/units.hpp"
#include "cli/options.hpp"

namespace beams::cli {

/// Adds the symbol timing: --t1-us/--t0-us (default 30.8 us, t0 = t1) and --tick-us
/// (default 0.1 us), or --t1/--t0 in ticks (exclusive with the us forms; the missing one
/// of the pair defaults to the other, t1 to 30.8 us).
void add_timing_options(po::options_description& options);
/// Adds the turret speed: --turret-rps, --turret-period-us or --turret-period (ticks),
/// at most one. `use` says what the subcommand does with it, for --help.
void add_turret_speed_options(po::options_description& options, const std::string& use);

/// What the unit options say.
struct unit_choice {
  unit_system units;          ///< timing (BeAMS by default) and turret speed (if given)
  bool timing_given = false;  ///< at least one timing option was given explicitly
  bool turret_given = false;  ///< a turret speed was given
};
/// Reads the options added above; options a subcommand did not add are skipped.
/// Throws input_error naming the flags on conflicts and bad values.
unit_choice read_units(const po::variables_map& values);

/// Adds one quantity that can be given in ticks (--NAME), microseconds (--NAME-us) or,
/// with `degrees`, degrees (--NAME-deg): at most one of them. `meaning` is for --help.
void add_quantity_option(po::options_description& options, const std::string& name,
                         const std::string& meaning, bool degrees = true);
/// The quantity in ticks (exact), or nullopt when none of its forms is given.
/// Degrees need a turret speed in `units` (input_error naming the flag otherwise).
std::optional<rational> read_quantity(const po::variables_map& values, const std::string& name,
                                      const unit_system& units);
/// The unit the quantity was given in (ticks, us or deg), or nullopt when it was not given:
/// pictures draw their axes in it.
std::optional<unit> quantity_unit(const po::variables_map& values, const std::string& name);
/// Whether any form of the quantity was given.
bool has_quantity(const po::variables_map& values, const std::string& name);

/// The same for a range A:B (either end may be empty when `open_ends`): --NAME A:B in
/// ticks, --NAME-us, --NAME-deg. Returns ticks; an empty end is nullopt.
struct quantity_range {
  std::optional<rational> from, to;
};
void add_quantity_range_option(po::options_description& options, const std::string& name,
                               const std::string& meaning);
std::optional<quantity_range> read_quantity_range(const po::variables_map& values,
                                                  const std::string& name,
                                                  const unit_system& units);

}  // namespace beams::cli
