// Output files named on the command line, checked before a long run starts.
#pragma once

#include <string>

namespace beams::cli {

/// Checks, before any work, that write_output_file(what, path, ...) can create its file:
/// "-", or a path that is not a folder, in a folder that exists and is writable. Throws
/// std::runtime_error naming `what` and the path otherwise (input_error for an empty path).
void check_output_file(const std::string& what, const std::string& path);

}  // namespace beams::cli
