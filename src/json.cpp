// JSON writing and strict parsing for exports and tests.
#include "beams/json.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <cstdint>
#include <set>
#include <stdexcept>

namespace beams {

json::json(double v) {
  if (!std::isfinite(v)) return;  // JSON has no NaN/Inf: null
  value_ = number{fmt::format("{}", v)};
}

json json::raw_number(std::string text) {
  json value;
  value.value_ = number{std::move(text)};
  return value;
}

json& json::set(std::string key, json value) {
  std::get<object>(value_).emplace_back(std::move(key), std::move(value));
  return *this;
}

json& json::push(json value) {
  std::get<array>(value_).push_back(std::move(value));
  return *this;
}

namespace {
[[noreturn]] void type_error(const char* wanted) {
  throw std::runtime_error(fmt::format("json: value is not {}", wanted));
}
}  // namespace

const json& json::at(std::string_view key) const {
  if (!is_object()) type_error("an object");
  for (const auto& [k, v] : std::get<object>(value_))
    if (k == key) return v;
  throw std::runtime_error(fmt::format("json: no key '{}'", key));
}

const json& json::at(std::size_t index) const {
  if (!is_array()) type_error("an array");
  return std::get<array>(value_).at(index);
}

bool json::contains(std::string_view key) const {
  if (!is_object()) return false;
  for (const auto& member : std::get<object>(value_))
    if (member.first == key) return true;
  return false;
}

std::size_t json::size() const {
  if (is_array()) return std::get<array>(value_).size();
  if (is_object()) return std::get<object>(value_).size();
  type_error("an array or object");
}

const std::string& json::as_string() const {
  if (!is_string()) type_error("a string");
  return std::get<std::string>(value_);
}

const std::string& json::number_text() const {
  if (!is_number()) type_error("a number");
  return std::get<number>(value_).text;
}

double json::as_double() const {
  return std::stod(number_text());
}

bool json::as_bool() const {
  if (!is_bool()) type_error("a boolean");
  return std::get<bool>(value_);
}

const json::array& json::items() const {
  if (!is_array()) type_error("an array");
  return std::get<array>(value_);
}

const json::object& json::members() const {
  if (!is_object()) type_error("an object");
  return std::get<object>(value_);
}

namespace {

/// The length of the well-formed UTF-8 sequence at the start of `s` (RFC 3629: no overlong
/// forms, no surrogates U+D800..U+DFFF, nothing above U+10FFFF), or 0 when it is not one.
std::size_t utf8_sequence(std::string_view s) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char lead = byte(0);
  if (lead < 0x80) return 1;
  std::size_t length;
  unsigned char low = 0x80, high = 0xBF;  // allowed range of the second byte
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;   // overlong below U+0800
    if (lead == 0xED) high = 0x9F;  // U+D800..U+DFFF: surrogates (CESU-8)
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;   // overlong below U+10000
    if (lead == 0xF4) high = 0x8F;  // above U+10FFFF
  } else {
    return 0;
  }
  if (s.size() < length || byte(1) < low || byte(1) > high) return 0;
  for (std::size_t k = 2; k < length; ++k)
    if (byte(k) < 0x80 || byte(k) > 0xBF) return 0;
  return length;
}

void append_utf8(std::string& out, std::uint32_t code) {
  if (code < 0x80) {
    out += static_cast<char>(code);
  } else if (code < 0x800) {
    out += static_cast<char>(0xC0 | (code >> 6));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else if (code < 0x10000) {
    out += static_cast<char>(0xE0 | (code >> 12));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (code >> 18));
    out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  }
}

/// A JSON string; bytes that are not well-formed UTF-8 (a command line can hold any bytes)
/// become U+FFFD, so the output is always valid UTF-8 and valid JSON.
void write_string(std::string& out, const std::string& s) {
  out += '"';
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (c < 0x20) {
          out += fmt::format("\\u{:04x}", c);
        } else if (c >= 0x80) {
          const std::size_t length = utf8_sequence(std::string_view(s).substr(i));
          if (length == 0) {
            out += "\xEF\xBF\xBD";  // U+FFFD REPLACEMENT CHARACTER
            ++i;
          } else {
            out.append(s, i, length);
            i += length;
          }
          continue;
        } else {
          out += static_cast<char>(c);
        }
    }
    ++i;
  }
  out += '"';
}

}  // namespace

void json::dump_to(std::string& out, int indent, int depth) const {
  auto newline = [&](int d) {
    if (indent < 0) return;
    out += '\n';
    out.append(static_cast<std::size_t>(indent * d), ' ');
  };
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::monostate>) {
          out += "null";
        } else if constexpr (std::is_same_v<T, bool>) {
          out += v ? "true" : "false";
        } else if constexpr (std::is_same_v<T, number>) {
          out += v.text;
        } else if constexpr (std::is_same_v<T, std::string>) {
          write_string(out, v);
        } else if constexpr (std::is_same_v<T, array>) {
          if (v.empty()) {
            out += "[]";
            return;
          }
          out += '[';
          for (std::size_t i = 0; i < v.size(); ++i) {
            if (i) out += ',';
            newline(depth + 1);
            v[i].dump_to(out, indent, depth + 1);
          }
          newline(depth);
          out += ']';
        } else {
          if (v.empty()) {
            out += "{}";
            return;
          }
          out += '{';
          for (std::size_t i = 0; i < v.size(); ++i) {
            if (i) out += ',';
            newline(depth + 1);
            write_string(out, v[i].first);
            out += indent < 0 ? ":" : ": ";
            v[i].second.dump_to(out, indent, depth + 1);
          }
          newline(depth);
          out += '}';
        }
      },
      value_);
}

std::string json::dump(int indent) const {
  std::string out;
  dump_to(out, indent, 0);
  return out;
}

namespace {

class parser {
 public:
  explicit parser(std::string_view text) : text_(text) {}

  json parse_document() {
    json value = parse_value();
    skip_space();
    if (pos_ != text_.size()) fail("trailing characters");
    return value;
  }

 private:
  [[noreturn]] void fail(std::string_view why) {
    throw std::runtime_error(fmt::format("json: {} at offset {}", why, pos_));
  }
  void skip_space() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\n' ||
                                   text_[pos_] == '\t' || text_[pos_] == '\r'))
      ++pos_;
  }
  bool consume(std::string_view word) {
    if (text_.substr(pos_, word.size()) != word) return false;
    pos_ += word.size();
    return true;
  }
  json parse_value() {
    skip_space();
    if (pos_ >= text_.size()) fail("unexpected end");
    char c = text_[pos_];
    if (c == '{') return parse_object();
    if (c == '[') return parse_array();
    if (c == '"') return json(parse_string());
    if (consume("true")) return json(true);
    if (consume("false")) return json(false);
    if (consume("null")) return json();
    return parse_number();
  }
  /// Counts one level of nesting for the lifetime of a container being parsed.
  struct nesting {
    explicit nesting(parser& p) : p_(p) {
      if (++p_.depth_ > json::max_parse_depth)
        throw std::runtime_error(fmt::format("json: nesting deeper than {} levels at offset {}",
                                             json::max_parse_depth, p_.pos_));
    }
    ~nesting() { --p_.depth_; }
    parser& p_;
  };
  json parse_object() {
    const nesting level(*this);
    ++pos_;
    json result = json::make_object();
    std::set<std::string> keys;
    skip_space();
    if (consume("}")) return result;
    while (true) {
      skip_space();
      if (pos_ >= text_.size() || text_[pos_] != '"') fail("expected a key");
      const std::size_t key_start = pos_;
      std::string key = parse_string();
      if (!keys.insert(key).second) {
        pos_ = key_start;
        std::string printable;
        write_string(printable, key);
        fail(fmt::format("duplicate key {}", printable));
      }
      skip_space();
      if (!consume(":")) fail("expected ':'");
      result.set(std::move(key), parse_value());
      skip_space();
      if (consume("}")) return result;
      if (!consume(",")) fail("expected ',' or '}'");
    }
  }
  json parse_array() {
    const nesting level(*this);
    ++pos_;
    json result = json::make_array();
    skip_space();
    if (consume("]")) return result;
    while (true) {
      result.push(parse_value());
      skip_space();
      if (consume("]")) return result;
      if (!consume(",")) fail("expected ',' or ']'");
    }
  }
  std::string parse_string() {
    ++pos_;
    std::string out;
    while (pos_ < text_.size() && text_[pos_] != '"') {
      const char c = text_[pos_];
      if (static_cast<unsigned char>(c) < 0x20) fail("control character in string");
      if (static_cast<unsigned char>(c) >= 0x80) {
        const std::size_t length = utf8_sequence(text_.substr(pos_));
        if (length == 0) fail("invalid UTF-8 in string");
        out.append(text_.substr(pos_, length));
        pos_ += length;
        continue;
      }
      ++pos_;
      if (c != '\\') {
        out += c;
        continue;
      }
      if (pos_ >= text_.size()) fail("unterminated escape");
      char e = text_[pos_++];
      switch (e) {
        case '"':
          out += '"';
          break;
        case '\\':
          out += '\\';
          break;
        case '/':
          out += '/';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          std::uint32_t code = hex4();
          if (code >= 0xDC00 && code <= 0xDFFF) fail("lone low surrogate in \\u escape");
          if (code >= 0xD800 && code <= 0xDBFF) {
            // A high surrogate must be followed by a low one: together one code point.
            if (!consume("\\u")) fail("lone high surrogate in \\u escape");
            const std::uint32_t low = hex4();
            if (low < 0xDC00 || low > 0xDFFF) fail("lone high surrogate in \\u escape");
            code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
          }
          append_utf8(out, code);
          break;
        }
        default:
          fail("bad escape");
      }
    }
    if (pos_ >= text_.size()) fail("unterminated string");
    ++pos_;
    return out;
  }
  /// The four hex digits of a \\u escape at pos_.
  std::uint32_t hex4() {
    if (pos_ + 4 > text_.size()) fail("short \\u escape");
    std::uint32_t code = 0;
    for (std::size_t k = pos_; k < pos_ + 4; ++k) {
      const char h = text_[k];
      if (!std::isxdigit(static_cast<unsigned char>(h))) fail("bad \\u escape");
      code = code * 16 + static_cast<std::uint32_t>(h <= '9' ? h - '0' : (h | 0x20) - 'a' + 10);
    }
    pos_ += 4;
    return code;
  }
  json parse_number() {
    std::size_t start = pos_;
    if (pos_ < text_.size() && text_[pos_] == '-') ++pos_;
    auto digits = [&] {
      std::size_t before = pos_;
      while (pos_ < text_.size() && text_[pos_] >= '0' && text_[pos_] <= '9') ++pos_;
      return pos_ > before;
    };
    const std::size_t integer_start = pos_;
    if (!digits()) fail("expected a value");
    if (pos_ - integer_start > 1 && text_[integer_start] == '0') fail("leading zero in a number");
    if (pos_ < text_.size() && text_[pos_] == '.') {
      ++pos_;
      if (!digits()) fail("expected digits after '.'");
    }
    if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
      ++pos_;
      if (pos_ < text_.size() && (text_[pos_] == '+' || text_[pos_] == '-')) ++pos_;
      if (!digits()) fail("expected exponent digits");
    }
    return json::raw_number(std::string(text_.substr(start, pos_ - start)));
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  int depth_ = 0;  // arrays and objects open around pos_
};

}  // namespace

json json::parse(std::string_view text) {
  return parser(text).parse_document();
}

}  // namespace beams
