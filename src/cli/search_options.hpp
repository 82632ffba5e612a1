// Options and plumbing shared by the search subcommands: receiver limits, long runs.
#pragma once

#include <optional>
#include <string>

#include "beams/run_control.hpp"
#include "beams/search/candidates.hpp"
#include "beams/search/search.hpp"
#include "beams/units.hpp"
#include "cli/options.hpp"

namespace beams::cli {

/// The timing options (add_timing_options: --t1-us/--t0-us/--tick-us or --t1/--t0), then
/// --burst-us, --gap-us, --max-zero-run.
/// Without `timing`, only the receiver limits (a family file gives the timing).
void add_limit_options(po::options_description& options, bool timing = true);
/// The limits given on the command line; durations must be whole ticks (input_error).
/// With `timing`, the symbol durations are those instead of the timing options.
search::receiver_limits limits_from(const po::variables_map& values,
                                    const std::optional<symbol_timing>& timing = std::nullopt);

/// The operating range options of search and verify (docs/design.md section 5):
/// --window-range[-us|-deg] A:B, --identify-from[-us|-deg] W, --no-identify and the turret
/// speed (--turret-rps, --turret-period[-us]) that --window-range-deg needs. `scored` says
/// what is scored without a range.
void add_operating_range_options(po::options_description& options, const std::string& scored);

/// What they say: the scored window range, the identification requirement (by default the
/// range's start; none with --no-identify or without a range), and the turret speed.
/// input_error naming the option: a range without both ends, one wider than the engine
/// takes, --identify-from with --no-identify.
search::operating_range read_operating_range(const po::variables_map& values);

/// --min-margin-us in ticks of `units` (input_error when negative); nullopt when not given.
std::optional<rational> read_min_margin(const po::variables_map& values, const unit_system& units);

/// The value of a --threads option, through the library's one check (checked_threads):
/// negative is an input_error, above the hardware threads it is capped with one note on
/// stderr. 0 means all cores.
int threads_option(long long requested);

/// Adds the options of every long run: --threads (0: all cores; results never depend on
/// it) and --time-limit SECONDS (0: none), which stops the run as Ctrl-C does.
void add_long_run_options(po::options_description& options);

/// Starts a long run with the options above: Ctrl-C (or the time limit) requests a clean
/// stop, progress shows on a terminal. The thread count goes through threads_option.
run_control begin_long_run(const po::variables_map& values);
/// Ends it: restores Ctrl-C, stops the timer, clears the progress line, and, when the
/// result is `partial`, says why (the time limit or an interrupt). A stop that came after
/// the work was done (`partial` false) prints nothing.
void end_long_run(bool partial = true);

/// Runs work(control) as a long run: between begin_long_run and end_long_run, also when
/// it throws. Returns what work returns; a result with a `partial` member says through it
/// whether the stop notice is due.
template <class Work>
auto long_run(const po::variables_map& values, Work&& work) {
  const run_control control = begin_long_run(values);
  try {
    auto result = work(control);
    if constexpr (requires { bool(result.partial); })
      end_long_run(result.partial);
    else
      end_long_run();
    return result;
  } catch (...) {
    end_long_run();
    throw;
  }
}

}  // namespace beams::cli
