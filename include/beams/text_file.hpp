// Reading a text input file (a family file, a field file) in bounded memory.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace beams {

/// The contents of the file at `path`, read in memory bounded by `max_bytes`: a regular file
/// is refused by its size before any byte is read, anything else (a pipe, /dev/stdin,
/// /dev/zero) stops being read one byte past the limit. Throws input_error naming `what` (the
/// option the user typed, e.g. "--family") and the path, on one line: the file cannot be
/// opened or read, it is a directory, or it holds more than `max_bytes` bytes.
std::string read_text_file(const std::string& path, std::size_t max_bytes, std::string_view what);

}  // namespace beams
