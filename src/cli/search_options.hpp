// Options and plumbing shared by the search subcommands: receiver limits, long runs.
#pragma once

#include "beams/search/candidates.hpp"
#include "beams/run_control.hpp"
#include "cli/options.hpp"

namespace beams::cli {

/// --t1-us, --t0-us, --tick-us, --burst-us, --gap-us, --max-zero-run.
void add_limit_options(po::options_description& options);
/// The limits given on the command line; durations must be whole ticks (input_error).
search::receiver_limits limits_from(const po::variables_map& values);
/// The limits as recorded in JSON outputs.
json limits_json(const search::receiver_limits& limits, const search::run_limits& runs);

/// The value of a --threads option, through the library's one check (checked_threads):
/// negative is an input_error, above the hardware threads it is capped with one note on
/// stderr. 0 means all cores.
int threads_option(long long requested);

/// Starts a long run: Ctrl-C requests a clean stop, progress shows on a terminal.
/// The thread count goes through threads_option.
run_control begin_long_run(long long requested_threads);
/// Ends it: restores Ctrl-C, clears the progress line, says when the result is partial.
void end_long_run();

}  // namespace beams::cli
