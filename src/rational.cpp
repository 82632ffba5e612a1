// Exact rational parsing and formatting.
#include "beams/rational.hpp"

#include <fmt/format.h>

#include <cctype>

#include "beams/checked.hpp"
#include "beams/error.hpp"

namespace beams {

namespace detail {
void throw_overflow(std::string_view what) {
  throw overflow_error(
      fmt::format("arithmetic overflow in exact integer {} (inputs too large)", what));
}
}  // namespace detail

namespace {

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

constexpr std::size_t max_digits = 60;

/// The integer written by decimal digits. Leading zeros are dropped first: big_int's string
/// constructor reads "0125" as octal and refuses "08".
big_int decimal_integer(std::string_view digits) {
  auto first = digits.find_first_not_of('0');
  return first == std::string_view::npos ? big_int(0) : big_int(std::string(digits.substr(first)));
}

}  // namespace

rational parse_rational(std::string_view text, std::string_view what) {
  auto bad = [&](std::string_view why) {
    return input_error(fmt::format("invalid {} '{}': {}", what, text, why));
  };
  std::string_view body = text;
  bool negative = false;
  if (!body.empty() && (body.front() == '-' || body.front() == '+')) {
    negative = body.front() == '-';
    body.remove_prefix(1);
  }
  if (body.size() > max_digits) throw bad("too many digits");
  rational value;
  if (auto slash = body.find('/'); slash != std::string_view::npos) {
    auto num = body.substr(0, slash), den = body.substr(slash + 1);
    if (!all_digits(num) || !all_digits(den)) throw bad("expected p/q with integers p and q");
    big_int q = decimal_integer(den);
    if (q == 0) throw bad("zero denominator");
    value = rational(decimal_integer(num), q);
  } else if (auto dot = body.find('.'); dot != std::string_view::npos) {
    auto whole = body.substr(0, dot), frac = body.substr(dot + 1);
    if ((!whole.empty() && !all_digits(whole)) || (!frac.empty() && !all_digits(frac)) ||
        (whole.empty() && frac.empty()))
      throw bad("expected a decimal number such as 2.5");
    big_int scale = pow(big_int(10), static_cast<unsigned>(frac.size()));
    big_int digits = decimal_integer(std::string(whole) + std::string(frac));
    value = rational(digits, scale);
  } else {
    if (!all_digits(body)) throw bad("expected a number such as 5, 5/2 or 2.5");
    value = rational(decimal_integer(body));
  }
  return negative ? rational(-value) : value;
}

std::string to_string(const rational& value) {
  if (denominator(value) == 1) return numerator(value).str();
  return numerator(value).str() + "/" + denominator(value).str();
}

double to_double(const rational& value) {
  return value.convert_to<double>();
}

big_int to_big_int(int128 value) {
  bool negative = value < 0;
  unsigned __int128 magnitude =
      negative ? -static_cast<unsigned __int128>(value) : static_cast<unsigned __int128>(value);
  big_int r = static_cast<std::uint64_t>(magnitude >> 64);
  r <<= 64;
  r += static_cast<std::uint64_t>(magnitude);
  return negative ? big_int(-r) : r;
}

rational to_rational(int128 value) {
  return rational(to_big_int(value));
}

big_int floor(const rational& value) {
  big_int q = numerator(value) / denominator(value);  // truncates toward zero
  if (value < 0 && q * denominator(value) != numerator(value)) --q;
  return q;
}

std::string to_decimal(const rational& value) {
  rational scaled = value;
  for (int places = 0; places <= 12; ++places, scaled *= 10) {
    if (denominator(scaled) != 1) continue;
    const big_int n = numerator(scaled);
    std::string digits = (n < 0 ? big_int(-n) : n).str();
    if (places > 0) {
      const std::size_t p = static_cast<std::size_t>(places);
      if (digits.size() <= p) digits.insert(0, p - digits.size() + 1, '0');
      digits.insert(digits.size() - p, ".");
    }
    return (n < 0 ? "-" : "") + digits;
  }
  return to_string(value);
}

std::string to_readable(const rational& value, std::string_view unit) {
  const std::string exact = unit.empty() ? to_string(value) : fmt::format("{} {}", to_string(value), unit);
  if (denominator(value) == 1) return exact;
  return fmt::format("{} (~{:.6g})", exact, to_double(value));
}

}  // namespace beams
