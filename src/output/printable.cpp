// Escaping and cutting of messages that echo user input (see printable.hpp).
#include "output/printable.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <vector>

namespace beams::output {

namespace {

/// One unit of the input: a valid UTF-8 character, or one byte that is not part of one.
struct unit {
  std::size_t size;     ///< bytes in the input
  bool valid;           ///< a well-formed UTF-8 sequence
  char32_t code_point;  ///< when valid
};

unit next_unit(std::string_view text, std::size_t at) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(at);
  if (lead < 0x80) return {1, true, lead};
  std::size_t length;
  char32_t value, least;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2, value = lead & 0x1F, least = 0x80;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3, value = lead & 0x0F, least = 0x800;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4, value = lead & 0x07, least = 0x10000;
  } else {
    return {1, false, 0};
  }
  if (at + length > text.size()) return {1, false, 0};
  for (std::size_t i = 1; i < length; ++i) {
    if ((byte(at + i) & 0xC0) != 0x80) return {1, false, 0};
    value = (value << 6) | (byte(at + i) & 0x3F);
  }
  // Overlong forms, UTF-16 surrogates and values past U+10FFFF are not UTF-8.
  if (value < least || (value >= 0xD800 && value <= 0xDFFF) || value > 0x10FFFF)
    return {1, false, 0};
  return {length, true, value};
}

/// Characters a terminal may act on: C1 controls, line/paragraph separators, bidi controls.
bool unsafe_code_point(char32_t c) {
  return (c >= 0x80 && c <= 0x9F) || c == 0x2028 || c == 0x2029 || (c >= 0x202A && c <= 0x202E) ||
         (c >= 0x2066 && c <= 0x2069) || c == 0x200E || c == 0x200F || c == 0x061C || c == 0xFEFF;
}

/// Appends the escaped form of one unit.
void append_unit(std::string& out, std::string_view text, std::size_t at, const unit& u) {
  if (!u.valid) {
    out += fmt::format("\\x{:02X}", static_cast<unsigned char>(text[at]));
    return;
  }
  const char32_t c = u.code_point;
  if (c == '\\') {
    out += "\\\\";
  } else if (c == '\n') {
    out += "\\n";
  } else if (c == '\t') {
    out += "\\t";
  } else if (c == '\r') {
    out += "\\r";
  } else if (c < 0x20 || c == 0x7F) {
    out += fmt::format("\\x{:02X}", static_cast<unsigned>(c));
  } else if (unsafe_code_point(c)) {
    out += fmt::format("\\u{{{:04X}}}", static_cast<std::uint32_t>(c));
  } else {
    out.append(text.substr(at, u.size));
  }
}

bool word_byte(char c) {
  return (c >= '0' && c <= '9') || (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
}

/// Appends the escaped `text`, keeping about `keep` output bytes; returns the units seen.
std::size_t append_escaped(std::string& out, std::string_view text, std::size_t keep,
                           bool& was_cut) {
  std::size_t units = 0;
  const std::size_t start = out.size();
  was_cut = false;
  for (std::size_t at = 0; at < text.size(); ++units) {
    const unit u = next_unit(text, at);
    if (!was_cut) {
      std::string piece;
      append_unit(piece, text, at, u);
      if (out.size() - start + piece.size() > keep)
        was_cut = true;
      else
        out += piece;
    }
    at += u.size;
  }
  return units;
}

}  // namespace

std::string escaped(std::string_view text) {
  std::string out;
  bool cut = false;
  append_escaped(out, text, static_cast<std::size_t>(-1), cut);
  return out;
}

std::string printable_line(std::string_view message) {
  // Split into plain and quoted parts; a quote opens only where a word does not go on before it
  // (so "the code's" is prose) and closes only where no word follows.
  std::string out;
  std::size_t at = 0;
  while (at < message.size()) {
    std::size_t open = std::string_view::npos;
    for (std::size_t i = at; i < message.size(); ++i)
      if (message[i] == '\'' && (i == 0 || !word_byte(message[i - 1]))) {
        open = i;
        break;
      }
    std::size_t close = std::string_view::npos;
    if (open != std::string_view::npos)
      for (std::size_t i = open + 1; i < message.size(); ++i)
        if (message[i] == '\'' && (i + 1 == message.size() || !word_byte(message[i + 1]))) {
          close = i;
          break;
        }
    if (close == std::string_view::npos) {
      out += escaped(message.substr(at));
      break;
    }
    out += escaped(message.substr(at, open + 1 - at));
    const std::string_view quoted = message.substr(open + 1, close - open - 1);
    std::string inner;
    bool cut = false;
    const std::size_t units = append_escaped(inner, quoted, max_quoted_chars, cut);
    if (cut) {
      // Cut again shorter so that the marker fits in about max_quoted_chars.
      inner.clear();
      append_escaped(inner, quoted, max_quoted_chars - 8, cut);
      out += fmt::format("{}...' ({} characters)", inner, units);
    } else {
      out += inner + "'";
    }
    at = close + 1;
  }
  if (out.size() > max_line_bytes) {
    const std::size_t total = out.size();
    std::size_t keep = max_line_bytes - 40;
    // Never split an escape sequence or a UTF-8 character.
    const std::size_t backslash = out.rfind('\\', keep);
    if (backslash != std::string::npos && keep - backslash < 12) keep = backslash;
    std::size_t run = 0;  // an odd run of backslashes before the cut would end in half a "\\"
    while (run < keep && out[keep - 1 - run] == '\\') ++run;
    if (run % 2 == 1) --keep;
    while (keep > 0 && (static_cast<unsigned char>(out[keep]) & 0xC0) == 0x80) --keep;
    out = fmt::format("{}... (message of {} bytes cut)", out.substr(0, keep), total);
  }
  return out;
}

}  // namespace beams::output
