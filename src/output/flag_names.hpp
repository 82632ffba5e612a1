// The library names parameters by key (beams::param); the command line names them by flag.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>

#include "beams/error.hpp"

namespace beams::output {

/// The flag of a library parameter key: "--" + the key with '_' as '-' ("min_distance" is
/// --min-distance), unless the running subcommand spells it otherwise (spell_parameters).
std::string flag_name(std::string_view key);

/// Declares how the running subcommand spells some keys, e.g. turret's window sweep:
/// {{"from", "--window-from"}, ...}. Replaces any earlier declaration.
void spell_parameters(std::initializer_list<std::pair<std::string_view, std::string_view>> names);

/// The one line main prints for `e`: its message with every parameter named by its flag.
std::string error_text(const input_error& e);

/// A library text that names parameters by key (beams::param; a search's proof-reach
/// reason), every parameter named by its flag: the command line's spelling in its outputs.
std::string with_flags(std::string_view text);

}  // namespace beams::output
