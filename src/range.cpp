// Ranges written "A:B" (lengths, durations, windows) and the one window-range type.
#include "beams/range.hpp"

#include <fmt/format.h>

#include "beams/error.hpp"

namespace beams {

range_ends split_range(std::string_view text, std::string_view name, std::string_view expected) {
  const std::size_t colon = text.find(':');
  if (colon == std::string_view::npos || text.find(':', colon + 1) != std::string_view::npos)
    throw input_error(fmt::format("invalid {} '{}': expected {}", name, text, expected));
  return {text.substr(0, colon), text.substr(colon + 1)};
}

window_range parse_window_range(std::string_view text, std::string_view name) {
  const range_ends ends = split_range(text, name, "A:B in ticks");
  window_range range{parse_rational(ends.from, name), parse_rational(ends.to, name)};
  if (range.from > range.to)
    throw input_error(fmt::format("contradictory {} '{}': A is above B", name, text));
  return range;
}

}  // namespace beams
