// The one C-header writer: comment blocks, an include guard, defines and static tables.
#include "output/c_header.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "beams/error.hpp"

namespace beams::output {

bool is_c_identifier(std::string_view text) {
  if (text.empty() || std::isdigit(static_cast<unsigned char>(text[0]))) return false;
  return std::all_of(text.begin(), text.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_';
  });
}

std::string c_string(std::string_view text) {
  std::string out = "\"";
  for (char ch : text) {
    if (ch == '"' || ch == '\\') out += '\\';
    if (static_cast<unsigned char>(ch) < 0x20) {
      out += fmt::format("\\{:03o}", static_cast<unsigned char>(ch));
      continue;
    }
    out += ch;
  }
  return out + "\"";
}

std::string c_double(double value) {
  // fmt's default is the shortest text that reads back as the same double: 30.8, not
  // 30.800000000000001.
  std::string text = fmt::format("{}", value);
  // A whole number gets ".0" so that the literal is a double in C ("1" would be an int).
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

std::string comment_safe(std::string text) {
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  for (std::size_t at; (at = text.find("*/")) != std::string::npos;) text.replace(at, 2, "* /");
  return text;
}

c_header& c_header::comment(const std::vector<std::string>& lines) {
  if (lines.size() == 1) {
    out_ += "/* " + comment_safe(lines[0]) + " */\n";
    return *this;
  }
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const std::string line = comment_safe(lines[k]);
    const bool last = k + 1 == lines.size();
    if (k == 0)
      out_ += line.empty() ? "/*" : "/* " + line;
    else if (last && line.empty())
      out_ += " */";
    else
      out_ += " * " + line;
    out_ += last ? (line.empty() ? "\n" : " */\n") : "\n";
  }
  return *this;
}

c_header& c_header::open_guard(std::string_view guard) {
  if (!is_c_identifier(guard))
    throw input_error(fmt::format("invalid include guard '{}': expected a C identifier", guard));
  guard_ = guard;
  out_ += fmt::format("#ifndef {0}\n#define {0}\n\n", guard);
  return *this;
}

c_header& c_header::define(std::string_view name, std::string_view value) {
  out_ += fmt::format("#define {} {}\n", name, value);
  return *this;
}

c_header& c_header::code(std::string_view text) {
  out_ += text;
  return *this;
}

c_header& c_header::double_array(std::string_view name, std::string_view attribute,
                                 const std::vector<double>& values) {
  out_ += fmt::format("static const double {}[{}] {} = {{\n", name, values.size(), attribute);
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k % 4 == 0) out_ += "   ";
    out_ += " " + c_double(values[k]) + ",";
    if (k % 4 == 3 || k + 1 == values.size()) out_ += "\n";
  }
  out_ += "};\n";
  return *this;
}

std::string c_header::finish() {
  if (!guard_.empty()) {
    if (!out_.ends_with("\n\n")) out_ += "\n";
    out_ += fmt::format("#endif /* {} */\n", guard_);
    guard_.clear();
  }
  return std::move(out_);
}

}  // namespace beams::output
