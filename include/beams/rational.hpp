// Exact rational numbers (unbounded, so they never overflow), parsing and printing.
#pragma once

#include <boost/multiprecision/cpp_int.hpp>
#include <string>
#include <string_view>

#include "beams/checked.hpp"

namespace beams {

using big_int = boost::multiprecision::cpp_int;
using rational = boost::multiprecision::cpp_rational;

/// Parses "p/q", an integer, or a decimal ("2.5", "-0.125", "1e-3" is refused) exactly.
/// `what` names the input in the error message. Throws input_error on malformed text.
rational parse_rational(std::string_view text, std::string_view what);

/// Reduced "p/q", or "p" when the denominator is 1.
std::string to_string(const rational& value);

/// The exact value as a decimal when it has one within 12 places ("30.8", "523.6"), else
/// "p/q": how physical inputs (microseconds) read back, in messages and outputs.
std::string to_decimal(const rational& value);

/// For messages and text: "p unit", or "p/q unit (~x)" with the nearest 6 digits beside a
/// fraction (unit may be empty).
std::string to_readable(const rational& value, std::string_view unit = {});

/// Nearest double; for display only.
double to_double(const rational& value);

/// Exact conversions from 128-bit integers.
big_int to_big_int(int128 value);
rational to_rational(int128 value);

/// The largest integer <= value.
big_int floor(const rational& value);

}  // namespace beams
