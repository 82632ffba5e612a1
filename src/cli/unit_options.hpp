// The unit options every subcommand shares: symbol timing, turret speed, quantities with a unit.
#pragma once

#include <optional>
#include <string>
#include <utility>

#include "beams/plot.hpp"
#include "beams/timing_model.hpp"
#include "beams/units.hpp"
#include "cli/options.hpp"

namespace beams::cli {

/// Adds the symbol timing: --t1-us/--t0-us (default 30.8 us, t0 = t1) and --tick-us
/// (default 0.1 us), or --t1/--t0 in ticks (exclusive with the us forms; the missing one
/// of the pair defaults to the other, t1 to 30.8 us).
void add_timing_options(po::options_description& options);
/// Adds the turret speed: --turret-rps, --turret-period-us or --turret-period (ticks),
/// at most one, each a value or a range A:B (docs/design.md: a window range in degrees
/// over a speed range is the time range from its narrowest to its widest end). `use` says
/// what the subcommand does with it, for --help.
void add_turret_speed_options(po::options_description& options, const std::string& use);

/// Adds the receiver's timing model (docs/design.md section 7):
/// --tolerance-us (absolute), --tolerance-rel (a fraction of the duration) and
/// --mark-excess-us (bursts measured longer and gaps shorter by that much).
void add_timing_model_options(po::options_description& options);
/// The model those options give, in exact ticks of `tick_us` (an option not given is 0), or
/// nullopt when none of them was given. Throws input_error naming the flag for bad values.
std::optional<timing_model> read_timing_model(const po::variables_map& values,
                                              const rational& tick_us);

/// What the unit options say.
struct unit_choice {
  unit_system units;          ///< timing (BeAMS by default) and turret speed (if given)
  bool timing_given = false;  ///< at least one timing option was given explicitly
  bool turret_given = false;  ///< a turret speed was given
  /// A speed range (--turret-rps A:B, --turret-period-us A:B): units' turret is its slow end,
  /// this its fast end. nullopt for one speed.
  std::optional<turret_speed> turret_fast;
  /// The units at the fast end (the units themselves for one speed).
  unit_system fast_units() const;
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
/// The axes of a picture whose x axis is a window width (or a duration): in the unit the first
/// of the quantities `names` that was given is in (--from-deg: degrees, --window-us: us), else
/// in ticks. Every plot takes its units from here.
plot_units axis_units(const po::variables_map& values, std::initializer_list<const char*> names,
                      const unit_system& units);
/// Whether any form of the quantity was given.
bool has_quantity(const po::variables_map& values, const std::string& name);
/// The form of the quantity the user typed, for messages: "--window-us 'TEXT'"; nullopt when
/// none was given.
std::optional<std::string> quantity_as_typed(const po::variables_map& values,
                                             const std::string& name);
/// The form given, as messages quote it: "--window-us '-1'". REQUIRES: has_quantity.
std::string quantity_flag(const po::variables_map& values, const std::string& name);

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
