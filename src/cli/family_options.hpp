// Where the codes of a subcommand come from: --code specs or a family file (--family FILE).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "beams/code.hpp"
#include "beams/family_file.hpp"
#include "beams/robot.hpp"
#include "beams/search/search.hpp"
#include "beams/search/verify.hpp"
#include "cli/options.hpp"
#include "cli/unit_options.hpp"

namespace beams::cli {

/// Adds --code (once, or repeatable and comma-separable when `many`), --family FILE (a
/// family file written by `search --save`, `verify --save` or a user) and, for a single
/// code, --id K (the beacon of the family to use). Also the timing options of
/// add_timing_options(): a family file carries its own timing, so giving both is an error.
void add_code_list_options(po::options_description& options, bool many);

/// The codes a subcommand works on, with the timing they were built with.
struct code_list {
  std::vector<std::string> names;     ///< as the user gave them ("paper:2") or "id K" of a family
  std::vector<code> codes;            ///< built with units.timing()
  std::vector<int> ids;               ///< beacon IDs (a family's, else 0, 1, ...)
  std::optional<family_file> family;  ///< the family file, when --family was given
  unit_system units;                  ///< the timing of the codes and the turret speed
};

/// Reads --code / --family (exactly one; with neither, `fallback` specs when given, else
/// input_error). A family's timing replaces the timing options (input_error if some were
/// given too); the turret speed comes from the options. Codes are bit strings, `paper:I` or
/// `paper:I/NC`. With `single`, exactly one code results (--id picks it from a family).
code_list read_code_list(const po::variables_map& values, bool single,
                         const std::vector<std::string>& fallback = {});

/// Reads and parses the family file of a --family option: beams::read_family_file, whose
/// messages name --family (input_error on any problem).
family_file load_family(const std::string& path);

/// The provenance of a file written now: this tool's version and the command line
/// `beams-design COMMAND ARGS...` (arguments quoted for a POSIX shell where needed).
family_provenance provenance_of(std::string_view command, arguments args, std::string source);
/// The receiver limits as a family file records them.
family_limits family_limits_of(const search::receiver_limits& limits);
/// Rank `rank` (1-based) of a search as a family file: its codes as bit strings (canonical
/// rotations), IDs 1..N, the search's timing, limits and window, exact scores. input_error
/// when the search has no family of that rank.
family_file family_from_search(const search::search_result& result, std::size_t rank,
                               family_provenance provenance);
/// The report's family C_1..C_NC as verify scored it (codes as the report writes them).
family_file family_from_verify(const search::verify_result& result, family_provenance provenance);

/// Writes a file that an option (`option`, for messages) names, through write_output_file()
/// (atomically; "-" is standard output).
void write_file_option(const std::string& path, const std::string& text, std::string_view option);

}  // namespace beams::cli
