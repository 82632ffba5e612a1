// Options shared by field, assign, plot field and search --field: the field file, the grid step.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "beams/field.hpp"
#include "beams/field_file.hpp"
#include "beams/field_plot.hpp"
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

/// --monte-carlo N and --seed S (field, search --field).
void add_monte_carlo_options(po::options_description& options);
/// What --monte-carlo asks for: N draws per beacon and point, the generator's seed.
struct monte_carlo_request {
  std::size_t draws = 0;
  std::uint64_t seed = 1;
};
/// nullopt without --monte-carlo; input_error for a bad N or S, or --seed without N.
std::optional<monte_carlo_request> read_monte_carlo(const po::variables_map& values);

/// How plot field draws a map of `file` (read from `path`): its title, partial or not, and
/// the beacons' labels with their ids.
field_plot_options field_plot_look(const field_file& file, const std::string& path,
                                   const field_evaluation& map);

/// The exact window, P_id and sigma_id^2 of every beacon at the map's worst point.
std::vector<output::field_exact_beacon> worst_point_exact(const field_model& model,
                                                          const field_evaluation& map);

}  // namespace beams::cli
