// Exact numbers as text: p/q with a float beside it, decimals, ranges, JSON values.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "beams/exact_real.hpp"
#include "beams/json.hpp"
#include "beams/rational.hpp"

namespace beams::output {

/// The exact value: "p/q" or an integer (rational), "a + b*sqrt(m)" (exact_real).
std::string exact(const rational& value);
std::string exact(const exact_real& value);

/// The nearest double, for reading beside the exact value.
double approx(const rational& value);
double approx(const exact_real& value);

/// The exact value with a float beside it when it is not an integer: "7/2 (~3.5)".
std::string exact_text(const rational& value);
std::string exact_text(const exact_real& value);

/// The exact value as a decimal when it has one within 12 places ("30.8"), else "p/q":
/// the way physical inputs (microseconds) are written back.
std::string decimal_text(const rational& value);

/// "A:B" as the range options take it, each end as decimal_text; a missing end is empty.
std::string range_text(const std::optional<rational>& from, const std::optional<rational>& to);

/// "A..B bits", or "A.. bits" when the upper end is lifted (hi >= `lifted`).
std::string bits_range(int lo, int hi, int lifted);

/// The shortest text that reads back to the same double ("0.1", "3.3333333333333335").
std::string float_text(double value);
std::string float_text(const rational& value);

/// A float with `digits` significant digits ("{:.<digits>g}").
std::string rounded(double value, int digits);
std::string rounded(const rational& value, int digits);

/// A relative excess ratio - 1 as a signed percentage with 3 decimals: "+1.250%"; "n/a"
/// when absent.
std::string percent_excess(const rational& excess);
std::string percent_of(const std::optional<rational>& ratio);

/// An exact value as a JSON string ("p/q", "a + b*sqrt(m)"); null when absent.
json exact_json(const rational& value);
json exact_json(const exact_real& value);
json exact_or_null(const std::optional<rational>& value);
/// The nearest double as a JSON number; null when absent.
json approx_or_null(const std::optional<rational>& value);

/// A CSV field (RFC 4180): quoted, with quotes doubled, when it holds , " or a line break.
std::string csv_field(std::string_view text);

/// A Markdown table row "| a | b |" and the header with its "|---|" rule.
std::string markdown_row(const std::vector<std::string>& cells);
std::string markdown_header(const std::vector<std::string>& cells);

/// The parts joined with `separator`.
std::string join(const std::vector<std::string>& parts, std::string_view separator);

}  // namespace beams::output
