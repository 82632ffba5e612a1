// A small JSON document model: built by the exporters, written, and parsed back in tests.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace beams {

/// A JSON value. Numbers keep their text, so exact values travel as strings ("p/q") and
/// display floats as numbers without a round trip through double.
class json {
 public:
  struct number {
    std::string text;
  };
  using array = std::vector<json>;
  using object = std::vector<std::pair<std::string, json>>;  // keeps insertion order

  json() = default;  // null
  json(std::nullptr_t) {}
  json(bool b) : value_(b) {}
  json(int v) : value_(number{std::to_string(v)}) {}
  json(long v) : value_(number{std::to_string(v)}) {}
  json(long long v) : value_(number{std::to_string(v)}) {}
  json(unsigned long v) : value_(number{std::to_string(v)}) {}
  json(unsigned long long v) : value_(number{std::to_string(v)}) {}
  json(double v);
  json(const char* s) : value_(std::string(s)) {}
  json(std::string s) : value_(std::move(s)) {}
  json(std::string_view s) : value_(std::string(s)) {}
  json(array a) : value_(std::move(a)) {}
  json(object o) : value_(std::move(o)) {}

  static json make_object() { return json(object{}); }
  static json make_array() { return json(array{}); }
  /// A number given by its JSON text (REQUIRES: valid JSON number syntax).
  static json raw_number(std::string text);

  /// Adds a member to an object (REQUIRES: is_object()); returns *this for chaining.
  json& set(std::string key, json value);
  /// Appends to an array (REQUIRES: is_array()).
  json& push(json value);

  bool is_null() const { return std::holds_alternative<std::monostate>(value_); }
  bool is_object() const { return std::holds_alternative<object>(value_); }
  bool is_array() const { return std::holds_alternative<array>(value_); }
  bool is_string() const { return std::holds_alternative<std::string>(value_); }
  bool is_number() const { return std::holds_alternative<number>(value_); }
  bool is_bool() const { return std::holds_alternative<bool>(value_); }

  /// Accessors; each throws std::runtime_error when the value has another type or the key
  /// is missing (used by tests and importers, not on hot paths).
  const json& at(std::string_view key) const;
  const json& at(std::size_t index) const;
  bool contains(std::string_view key) const;
  std::size_t size() const;
  const std::string& as_string() const;
  const std::string& number_text() const;
  double as_double() const;
  bool as_bool() const;
  const array& items() const;
  const object& members() const;

  /// Pretty-printed with two-space indentation (indent < 0: one line). Always well-formed
  /// UTF-8: bytes of a string that are not (a command line can hold any bytes) are written as
  /// U+FFFD; code points above U+FFFF are written as their 4-byte UTF-8 form, never as
  /// surrogates (CESU-8).
  std::string dump(int indent = 2) const;
  /// Deepest nesting of arrays and objects json::parse accepts (the parser recurses, so a
  /// deeper document would exhaust the stack; no document this tool writes comes close).
  static constexpr int max_parse_depth = 256;
  /// Strict RFC 8259 parser. Throws std::runtime_error naming the offset on bad text, on
  /// nesting deeper than max_parse_depth, on a key that appears twice in one object (naming
  /// the key), on strings that are not well-formed UTF-8 (RFC 3629: overlong forms and encoded
  /// surrogates refused) and on \u escapes that leave a surrogate unpaired; a \u pair
  /// becomes the one code point it encodes.
  static json parse(std::string_view text);

 private:
  void dump_to(std::string& out, int indent, int depth) const;
  std::variant<std::monostate, bool, number, std::string, array, object> value_;
};

}  // namespace beams
