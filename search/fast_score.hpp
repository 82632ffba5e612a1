// Closed-form exact scores from a candidate's runs (fast_score.cpp), for the search's inner loop.
#pragma once

#include <cstdint>
#include <optional>

#include "beams/curve.hpp"
#include "beams/range.hpp"
#include "beams/search/candidates.hpp"

namespace beams::search::detail {

/// The exact worst and mean of the code over `window` (one period above its longest gap
/// when empty), identical to the curve engine's, when the closed forms apply: every ON run
/// at least as long as the longest gap, a range starting at or above the longest gap that
/// reaches a width where no window starts and ends in gaps, and scaled positions within
/// 128-bit arithmetic. nullopt otherwise (the caller then uses the curve engine).
std::optional<code_score> fast_score(std::uint64_t bits, int length, symbol_ticks durations,
                                     const std::optional<window_range>& window);

/// The same scores from the full exact curve, the path search::score took before the
/// closed forms (score_code over one period, compute_curve on a window range): the
/// reference the closed forms are tested and benchmarked against. Same errors as score.
code_score score_reference(std::uint64_t bits, int length, symbol_ticks durations,
                           const std::optional<window_range>& window);

}  // namespace beams::search::detail
