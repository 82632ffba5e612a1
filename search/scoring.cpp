// Parallel exact scoring: closed forms on the runs (fast_score.cpp), else the curve engine.
#include "beams/search/scoring.hpp"

#include <fmt/format.h>
#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>

#include <algorithm>

#include "beams/error.hpp"
#include "fast_score.hpp"
#include "parallel.hpp"

namespace beams::search {

code to_code(std::uint64_t bits, int length, symbol_ticks durations) {
  return code::from_bits(to_bits(bits, length), durations.t1, durations.t0);
}

namespace detail {

code_score score_reference(std::uint64_t bits, int length, symbol_ticks durations,
                           const std::optional<window_option>& window) {
  const code c = to_code(bits, length, durations);
  if (!window) return score_code(c);
  if (window->from < c.longest_gap())
    throw input_error(
        fmt::format("invalid {} {}:{}: candidate {} has a {}-tick gap, and below the longest gap "
                    "sigma^2 has no exact mean; start the range at {} or above",
                    param("window_range"), to_string(window->from), to_string(window->to),
                    to_bits(bits, length), c.longest_gap(), c.longest_gap()));
  variance_curve curve = compute_curve(c, window->from, window->to);
  return {curve.worst.value, curve.mean.value};
}

code_score score_baseline(std::uint64_t bits, int length, symbol_ticks durations,
                          const std::optional<window_option>& window) {
  if (std::optional<code_score> fast = fast_score_baseline(bits, length, durations, window))
    return std::move(*fast);
  return score_reference(bits, length, durations, window);
}

}  // namespace detail

namespace {

/// The closed forms of docs/model.md section 5 where they apply, else the exact curve;
/// identical rationals either way (tests/search/scoring_test.cpp).
code_score score_with(const detail::closed_form_scorer& closed_forms, std::uint64_t bits,
                      int length, symbol_ticks durations,
                      const std::optional<window_option>& window) {
  if (std::optional<code_score> fast = closed_forms(bits)) return std::move(*fast);
  return detail::score_reference(bits, length, durations, window);
}

}  // namespace

code_score score(std::uint64_t bits, int length, symbol_ticks durations,
                 const std::optional<window_option>& window) {
  return score_with(detail::closed_form_scorer(length, durations, window), bits, length, durations,
                    window);
}

std::vector<scored_code> score_candidates(const std::vector<std::uint64_t>& candidates, int length,
                                          symbol_ticks durations,
                                          const std::optional<window_option>& window,
                                          const run_control& control, progress_meter* meter,
                                          bool& complete) {
  std::vector<scored_code> scored(candidates.size());
  std::vector<char> done(candidates.size(), 0);
  const detail::closed_form_scorer closed_forms(length, durations, window);  // once per pool
  auto body = [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t k = range.begin(); k != range.end(); ++k) {
      if (control.stopped()) return;
      code_score s = score_with(closed_forms, candidates[k], length, durations, window);
      scored[k] = {candidates[k], length, std::move(s.worst), std::move(s.mean)};
      done[k] = 1;
      if (meter) meter->add();
    }
  };
  const tbb::blocked_range<std::size_t> all(0, candidates.size(), 16);
  beams::detail::with_worker_limit(control, [&] { tbb::parallel_for(all, body); });
  complete = std::find(done.begin(), done.end(), 0) == done.end();
  if (complete) return scored;
  std::vector<scored_code> out;
  out.reserve(scored.size());
  for (std::size_t k = 0; k < scored.size(); ++k)
    if (done[k]) out.push_back(std::move(scored[k]));
  return out;
}

}  // namespace beams::search
