// Exact numbers as text: p/q with a float beside it, decimals, ranges, JSON values.
#include "output/text.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace beams::output {

std::string exact(const rational& value) {
  return to_string(value);
}
std::string exact(const exact_real& value) {
  return value.to_string();
}

double approx(const rational& value) {
  return to_double(value);
}
double approx(const exact_real& value) {
  return value.to_double();
}

std::string exact_text(const rational& value) {
  return to_readable(value);
}

std::string exact_text(const exact_real& value) {
  if (value.is_rational()) return exact_text(value.rational_part());
  return fmt::format("{} (~{:.6g})", exact(value), approx(value));
}

std::string decimal_text(const rational& value) {
  return to_decimal(value);
}

std::string range_text(const std::optional<rational>& from, const std::optional<rational>& to) {
  return fmt::format("{}:{}", from ? decimal_text(*from) : "", to ? decimal_text(*to) : "");
}

std::string bits_range(int lo, int hi, int lifted) {
  return hi >= lifted ? fmt::format("{}.. bits", lo) : fmt::format("{}..{} bits", lo, hi);
}

std::string float_text(double value) {
  return fmt::format("{}", value);
}
std::string float_text(const rational& value) {
  return float_text(approx(value));
}

std::string rounded(double value, int digits) {
  return fmt::format("{:.{}g}", value, digits);
}
std::string rounded(const rational& value, int digits) {
  return rounded(approx(value), digits);
}

std::string percent_excess(const rational& excess) {
  return fmt::format("{:+.3f}%", 100 * approx(excess));
}

std::string percent_of(const std::optional<rational>& ratio) {
  if (!ratio) return "n/a";
  return fmt::format("{:+.3f}%", 100 * (approx(*ratio) - 1));
}

json exact_json(const rational& value) {
  return json(exact(value));
}
json exact_json(const exact_real& value) {
  return json(exact(value));
}
json exact_or_null(const std::optional<rational>& value) {
  return value ? exact_json(*value) : json();
}
json approx_or_null(const std::optional<rational>& value) {
  return value ? json(approx(*value)) : json();
}

std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (char ch : text) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

std::string markdown_row(const std::vector<std::string>& cells) {
  return "| " + join(cells, " | ") + " |\n";
}

std::string markdown_header(const std::vector<std::string>& cells) {
  std::string rule = "|";
  for (std::size_t k = 0; k < cells.size(); ++k) rule += "---|";
  return markdown_row(cells) + rule + "\n";
}

std::string table_number(const rational& value, const text_style& style) {
  if (style.exact || boost::multiprecision::denominator(value) == 1) return exact(value);
  return rounded(value, 6);
}

std::string text_number(const rational& value, const text_style& style) {
  if (boost::multiprecision::denominator(value) == 1) return exact(value);
  const std::string decimal = rounded(value, 6);
  return style.exact ? fmt::format("{} (= {})", decimal, exact(value)) : decimal;
}

std::string text_number(const exact_real& value, const text_style& style) {
  if (value.is_rational()) return text_number(value.rational_part(), style);
  const std::string decimal = rounded(value.to_double(), 6);
  return style.exact ? fmt::format("{} (= {})", decimal, exact(value)) : decimal;
}

std::string text_table(std::vector<text_column> columns, std::vector<std::vector<std::string>> rows,
                       std::string_view indent) {
  for (std::vector<std::string>& row : rows) row.resize(columns.size());
  std::vector<std::size_t> width(columns.size(), 0);
  std::vector<bool> shown(columns.size(), false);
  for (std::size_t k = 0; k < columns.size(); ++k) {
    shown[k] = !columns[k].drop_if_empty;
    width[k] = columns[k].header.size();
    for (const std::vector<std::string>& row : rows) {
      width[k] = std::max(width[k], row[k].size());
      shown[k] = shown[k] || !row[k].empty();
    }
  }
  std::size_t last = 0;
  for (std::size_t k = 0; k < columns.size(); ++k)
    if (shown[k]) last = k;
  auto line = [&](auto cell) {
    std::string out(indent);
    bool first = true;
    for (std::size_t k = 0; k < columns.size(); ++k) {
      if (!shown[k]) continue;
      if (!first) out += "  ";
      first = false;
      const std::string& text = cell(k);
      const std::string pad(width[k] - std::min(width[k], text.size()), ' ');
      if (columns[k].right)
        out += pad + text;
      else
        out += k == last ? text : text + pad;
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out + "\n";
  };
  std::string out = line([&](std::size_t k) -> const std::string& { return columns[k].header; });
  for (const std::vector<std::string>& row : rows)
    out += line([&](std::size_t k) -> const std::string& { return row[k]; });
  return out;
}

std::string repeat_text(std::string_view bits) {
  const std::size_t n = bits.size();
  for (std::size_t p = 1; p < n; ++p) {
    if (n % p != 0) continue;
    bool periodic = true;
    for (std::size_t k = p; k < n && periodic; ++k) periodic = bits[k] == bits[k - p];
    if (periodic) return fmt::format("({})^{}", bits.substr(0, p), n / p);
  }
  return std::string(bits);
}

std::string join(const std::vector<std::string>& parts, std::string_view separator) {
  std::string out;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    if (k > 0) out += separator;
    out += parts[k];
  }
  return out;
}

}  // namespace beams::output
