// The subcommands of beams-design; each parses its options, calls the library, prints.
#pragma once

#include "cli/options.hpp"

namespace beams::cli {

int run_analyze(arguments args);
int run_assign(arguments args);
int run_candidates(arguments args);
int run_check(arguments args);
int run_curve(arguments args);
int run_decode(arguments args);
int run_identify(arguments args);
int run_export(arguments args);
int run_field(arguments args);
int run_plot(arguments args);
int run_search(arguments args);
int run_simulate(arguments args);
int run_table(arguments args);
int run_turret(arguments args);
int run_verify(arguments args);

}  // namespace beams::cli
