// The checked reader of the versioned JSON files (family files, field files): members looked
// up with messages that name the file and the member, and values of the expected kind.
#pragma once

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <string_view>

#include "beams/error.hpp"
#include "beams/json.hpp"
#include "beams/rational.hpp"

namespace beams::detail {

class json_reader {
 public:
  /// `kind` names the file type in messages ("family file"), `source` the file.
  json_reader(std::string_view kind, std::string_view source) : kind_(kind), source_(source) {}

  [[noreturn]] void fail(std::string_view member, std::string_view problem) const {
    throw input_error(fmt::format("invalid {} '{}': {}: {}", kind_, source_, member, problem));
  }
  const json& member(const json& object, std::string_view key, std::string_view where) const {
    if (!object.is_object()) fail(where, "expected an object");
    if (!object.contains(key)) fail(fmt::format("{}.{}", where, key), "missing");
    return object.at(key);
  }
  /// The member `key` of `object` (which `where` names), or nullptr when absent or null.
  const json* optional_member(const json& object, std::string_view key,
                              std::string_view where) const {
    if (!object.is_object()) fail(where, fmt::format("expected an object, got {}", kind(object)));
    if (!object.contains(key) || object.at(key).is_null()) return nullptr;
    return &object.at(key);
  }
  /// An optional member that must be an object when present: nullptr when absent or null.
  const json* optional_object(const json& object, std::string_view key,
                              std::string_view where) const {
    const json* value = optional_member(object, key, where);
    if (value && !value->is_object())
      fail(key, fmt::format("expected an object or null, got {}", kind(*value)));
    return value;
  }
  /// What a JSON value is, for messages ("a string", "an array", ...).
  static std::string kind(const json& value) {
    if (value.is_object()) return "an object";
    if (value.is_array()) return "an array";
    if (value.is_string()) return "a string";
    if (value.is_number()) return fmt::format("the number {}", value.number_text());
    if (value.is_bool()) return value.as_bool() ? "true" : "false";
    return "null";
  }
  std::string string(const json& value, std::string_view where) const {
    if (!value.is_string()) fail(where, fmt::format("expected a string, got {}", kind(value)));
    return value.as_string();
  }
  long long integer(const json& value, std::string_view where) const {
    if (!value.is_number()) fail(where, fmt::format("expected an integer, got {}", kind(value)));
    const std::string& text = value.number_text();
    if (text.find_first_not_of("-0123456789") != std::string::npos || text.size() > 18)
      fail(where, fmt::format("expected an integer, got {}", text));
    return std::stoll(text);
  }
  /// A finite number (a measurement in mm or degrees: doubles).
  double real(const json& value, std::string_view where) const {
    if (!value.is_number()) fail(where, fmt::format("expected a number (mm or deg), got {}", kind(value)));
    const double v = value.as_double();
    if (!std::isfinite(v)) fail(where, fmt::format("{} is not finite", value.number_text()));
    return v;
  }
  /// An exact value: an integer JSON number or a string "p/q" (or a decimal).
  rational exact_rational(const json& value, std::string_view where) const {
    if (value.is_number()) {
      integer(value, where);  // an exact value as a JSON number must be an integer
      return rational(big_int(value.number_text()));
    }
    try {
      return parse_rational(string(value, where), where);
    } catch (const input_error& e) {
      fail(where, e.what());
    }
  }
  /// Runs `f`, turning a library input_error into one naming the member.
  template <class F>
  auto checked(std::string_view where, F&& f) const {
    try {
      return f();
    } catch (const input_error& e) {
      fail(where, e.what());
    }
  }

 private:
  std::string kind_, source_;
};

}  // namespace beams::detail
