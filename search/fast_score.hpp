// Closed-form exact scores from a candidate's runs (fast_score.cpp), for the search's inner loop.
#pragma once

#include <cstdint>
#include <optional>

#include "beams/checked.hpp"
#include "beams/curve.hpp"
#include "beams/range.hpp"
#include "beams/search/candidates.hpp"

namespace beams::search::detail {

/// The closed forms of docs/model.md section 5 for every code of one length, one pair of
/// symbol durations and one window range (one period above each code's longest gap when
/// empty): the range is read once per pool, and scoring a code allocates nothing beyond its
/// two result rationals. Safe to call from several threads at once.
class closed_form_scorer {
 public:
  closed_form_scorer(int length, symbol_ticks durations, const std::optional<window_range>& window);

  /// The exact worst and mean of `bits` over the range, identical to the curve engine's, when
  /// the closed forms apply: every ON run at least as long as the longest gap, a range
  /// starting at or above the longest gap that reaches a width where no window starts and
  /// ends in gaps, and scaled positions within 128-bit arithmetic (checked, never wrapped).
  /// nullopt otherwise (the caller then uses the curve engine).
  std::optional<code_score> operator()(std::uint64_t bits) const;

 private:
  int length_;
  symbol_ticks durations_;
  bool windowed_ = false;         ///< a common range, not each code's own period
  bool usable_ = false;           ///< the range fits the closed forms' integer arithmetic
  int128 q_ = 1, a_ = 0, b_ = 0;  ///< the range is [a_ / q_, b_ / q_]
  // Per-pool factors of the mean (docs/model.md section 5), when they fit 128 bits:
  std::optional<int128> steps_factor_;         ///< 18 q^4
  std::optional<int128> mean_num_, mean_den_;  ///< 24 q^3 (b - a), 144 q^3 (b - a)
};

/// closed_form_scorer(length, durations, window)(bits), for one code.
std::optional<code_score> fast_score(std::uint64_t bits, int length, symbol_ticks durations,
                                     const std::optional<window_range>& window);

/// The closed forms as they were before issue 19 (a floor division and a walk over the
/// periods per gap pair and range end, the range re-read per code): kept only as the
/// baseline that the bench (src/bench/search_bench.cpp) and the tests compare with. Same
/// contract as fast_score.
std::optional<code_score> fast_score_baseline(std::uint64_t bits, int length,
                                              symbol_ticks durations,
                                              const std::optional<window_range>& window);

/// score as it was before issue 19: fast_score_baseline, else score_reference. For the bench
/// only.
code_score score_baseline(std::uint64_t bits, int length, symbol_ticks durations,
                          const std::optional<window_range>& window);

/// The same scores from the full exact curve, the path search::score took before the
/// closed forms (score_code over one period, compute_curve on a window range): the
/// reference the closed forms are tested and benchmarked against. Same errors as score.
code_score score_reference(std::uint64_t bits, int length, symbol_ticks durations,
                           const std::optional<window_range>& window);

}  // namespace beams::search::detail
