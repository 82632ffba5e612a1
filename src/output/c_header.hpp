// The one C-header writer: comment blocks, an include guard, defines and static tables.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace beams::output {

/// True when `text` is a C identifier (letters, digits, '_'; not starting with a digit).
bool is_c_identifier(std::string_view text);

/// A C string literal holding `text`: quotes, backslashes and control characters escaped,
/// so user text (code names, labels) cannot end the literal.
std::string c_string(std::string_view text);

/// A double as a C double literal: the shortest text that reads back as the same double
/// ("30.8", not "30.800000000000001"; "1.0" for a whole number).
std::string c_double(double value);

/// Builds a C99 header piece by piece. Every comment line goes through comment_safe
/// ("*/" cannot close a comment early) and every string through c_string, so text from
/// the user cannot break the header.
class c_header {
 public:
  /// A comment: one line gives "/* line */"; several give "/* first\n * next ... */", an
  /// empty first line opens with "/*" alone and an empty last line closes with " */" alone.
  c_header& comment(const std::vector<std::string>& lines);
  /// "#ifndef guard / #define guard" and a blank line; finish() closes it.
  /// REQUIRES: guard is a C identifier (input_error otherwise).
  c_header& open_guard(std::string_view guard);
  c_header& define(std::string_view name, std::string_view value);
  /// C source written by the caller (typedefs, initialisers); strings in it must come
  /// from c_string().
  c_header& code(std::string_view text);
  /// "static const double name[n] attribute = { ... };", four values a line.
  c_header& double_array(std::string_view name, std::string_view attribute,
                         const std::vector<double>& values);
  /// The header text, the guard closed after a blank line.
  std::string finish();

 private:
  std::string out_, guard_;
};

/// `text` safe inside a C comment: control characters become spaces and every "*/" is broken up.
std::string comment_safe(std::string text);

}  // namespace beams::output
