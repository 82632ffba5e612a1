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

/// How text tables show exact values: decimals lead (6 significant digits); with `exact`
/// (--exact) the exact "p/q" stands in a column of its own beside. JSON and CSV always carry
/// both.
struct text_style {
  bool exact = false;
};

/// A number for a table cell: an integer as it is; otherwise 6 significant digits, or the
/// exact "p/q" under style.exact.
std::string table_number(const rational& value, const text_style& style);

/// A number in running text (a verdict line, a summary): an integer as it is; otherwise 6
/// significant digits, followed by the exact value, "2662.1 (= 8050848481849/3024161280)",
/// under style.exact.
std::string text_number(const rational& value, const text_style& style);
std::string text_number(const exact_real& value, const text_style& style);

/// A column of text_table: its header, right-aligned (numbers) or left, and whether it is
/// dropped when every cell is empty (a column that says nothing, e.g. ties all 1).
struct text_column {
  std::string header;
  bool right = true;
  bool drop_if_empty = false;
};

/// Rows under headers, each column as wide as its widest cell, two spaces apart, each line
/// after `indent`, the last column not padded: no cell pushes another out of line.
std::string text_table(std::vector<text_column> columns, std::vector<std::vector<std::string>> rows,
                       std::string_view indent = "");

/// A bit string shown as its repeat when it is one: "011101110111" is "(0111)^3"; a code that
/// is not periodic is shown as it is.
std::string repeat_text(std::string_view bits);

/// The parts joined with `separator`.
std::string join(const std::vector<std::string>& parts, std::string_view separator);

}  // namespace beams::output
