// Options shared by field, assign, plot field and search --field: the field file, the grid step.
#pragma once

#include <string>
#include <vector>

#include "beams/field.hpp"
#include "beams/field_file.hpp"
#include "beams/run_control.hpp"
#include "cli/options.hpp"
#include "output/field_output.hpp"

namespace beams::cli {

/// --field FILE (described as `field_help`) and --grid-mm G. The commands that evaluate a map
/// take the long-run control beside (add_long_run_options: --threads, --time-limit, Ctrl-C).
void add_field_options(po::options_description& options,
                       const char* field_help = "the field file (JSON, required)");

/// A field file read from --field and its grid.
struct loaded_field {
  std::string path;
  field_file file;
  field_grid grid;
};
/// Reads --field (input_error naming it when missing or unreadable; the file's own errors
/// name the file and the member) and builds the grid of --grid-mm or the file's grid_mm.
loaded_field read_field(const po::variables_map& values);

/// The exact window, P_id and sigma_id^2 of every beacon at the map's worst point.
std::vector<output::field_exact_beacon> worst_point_exact(const field_model& model,
                                                          const field_evaluation& map);

}  // namespace beams::cli
