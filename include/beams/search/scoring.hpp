// Exact scores of candidate codes, computed in parallel with oneTBB.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "beams/code.hpp"
#include "beams/curve.hpp"
#include "beams/run_control.hpp"
#include "beams/search/candidates.hpp"

namespace beams::search {

/// A candidate with its exact scores over the window range, in ticks^2.
struct scored_code {
  std::uint64_t bits = 0;  ///< canonical rotation, MSB first
  int length = 0;
  exact_real worst;  ///< max of sigma^2(W) over the range
  rational mean;     ///< average of sigma^2(W) over the range
  int weight() const { return search::weight(bits); }
};

/// A window range common to every candidate, in ticks (beams::window_range). Without one,
/// each code is scored on its default range, one period of W above its longest gap.
/// (The old name, kept for branches in flight; new code says window_range.)
using window_option = window_range;

/// The code with durations t1/t0 for its ones and zeros.
code to_code(std::uint64_t bits, int length, symbol_ticks durations);

/// Exact scores of one code. With a window option the range must start at or above the
/// code's longest gap (below it sigma^2 has a logarithmic mean): input_error otherwise.
code_score score(std::uint64_t bits, int length, symbol_ticks durations,
                 const std::optional<window_option>& window);

/// Scores every candidate with tbb::parallel_for into a preallocated vector, so the result
/// is the same for any thread count. When control.stop rises, the remaining candidates are
/// skipped: `complete` becomes false and only the scored ones are returned (in input order).
/// `meter`, when given, counts scored candidates.
std::vector<scored_code> score_candidates(const std::vector<std::uint64_t>& candidates, int length,
                                          symbol_ticks durations,
                                          const std::optional<window_option>& window,
                                          const run_control& control, progress_meter* meter,
                                          bool& complete);

}  // namespace beams::search
