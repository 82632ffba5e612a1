// Options shared by field, assign and plot field: the field file, the grid step, threads.
#pragma once

#include <string>
#include <vector>

#include "beams/field.hpp"
#include "beams/field_file.hpp"
#include "beams/run_control.hpp"
#include "cli/options.hpp"
#include "output/field_output.hpp"

namespace beams::cli {

/// --field FILE, --grid-mm G, --threads T.
void add_field_options(po::options_description& options);

/// A field file read from --field, its grid and the run control.
struct loaded_field {
  std::string path;
  field_file file;
  field_grid grid;
  run_control control;
};
/// Reads --field (input_error naming it when missing or unreadable; the file's own errors
/// name the file and the member) and builds the grid of --grid-mm or the file's grid_mm.
loaded_field read_field(const po::variables_map& values);

/// The exact window, P_id and sigma_id^2 of every beacon at the map's worst point.
std::vector<output::field_exact_beacon> worst_point_exact(const field_model& model,
                                                          const field_evaluation& map);

}  // namespace beams::cli
