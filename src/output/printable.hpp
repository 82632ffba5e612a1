// Text that is safe to print on one terminal line: escaped control bytes, cut quoted inputs.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace beams::output {

/// Longest quoted input kept whole by printable_line, in characters.
inline constexpr std::size_t max_quoted_chars = 80;
/// Longest line printable_line returns, in bytes (about; an escape is never split).
inline constexpr std::size_t max_line_bytes = 600;

/// `text` escaped so that printing it shows every byte and cannot move the cursor or change the
/// terminal: backslash becomes \\, newline \n, tab \t, carriage return \r, other C0 controls,
/// DEL and bytes that are not valid UTF-8 \xNN, C1 controls and the Unicode line separators and
/// bidirectional overrides \u{NNNN}. Valid printable UTF-8 passes unchanged. Never contains a
/// newline.
std::string escaped(std::string_view text);

/// One error message made printable on one line (the CLI's `beams-design: error: ...`): the whole
/// message is escaped (see escaped()); every quoted part ('...', an opening quote not preceded
/// by a letter or digit, a closing one not followed by one) longer than max_quoted_chars is cut
/// to its first characters followed by "..." and, after the closing quote, its length
/// "(N characters)"; a line still longer than max_line_bytes is cut with its length shown.
/// Messages quote user input, and user input may be anything: this is the one place that makes
/// it safe, whatever threw the message (the library, the CLI or Boost.Program_options).
std::string printable_line(std::string_view message);

}  // namespace beams::output
