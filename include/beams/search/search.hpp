// The whole search: candidates per length, exact scores in parallel, ranked families, front.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "beams/search/candidates.hpp"
#include "beams/run_control.hpp"
#include "beams/search/family.hpp"
#include "beams/search/scoring.hpp"

namespace beams::search {

/// Most candidates one search scores (over all its lengths), as counted before enumerating.
inline constexpr std::uint64_t max_search_candidates = 5'000'000;
/// Most ranks a search prints (--top); more would only list ties of ties.
inline constexpr int max_top = 1'000'000;

/// An inclusive range of code lengths in bits.
struct length_range {
  int from = 0, to = 0;
};

/// Parses "A:B" for --length-range (input_error on bad text, A > B, or lengths outside 1..64).
length_range parse_length_range(std::string_view text);

struct search_settings {
  receiver_limits limits;
  family_query query;
  /// Lengths to search; default: from the shortest length with ncodes candidates (in one
  /// weight class under constant weight) up to the report's 2 * ncodes + 2.
  std::optional<length_range> lengths;
  std::optional<window_option> window;
};

struct length_summary {
  int length = 0;
  std::uint64_t candidates = 0;  ///< exact count (Burnside)
  std::uint64_t scored = 0;      ///< candidates scored (all of them unless interrupted)
  bool searched = false;         ///< false: fewer than ncodes usable candidates
};

struct search_result {
  search_settings settings;
  symbol_ticks durations;
  run_limits runs;
  length_range lengths;
  std::vector<length_summary> per_length;
  family_ranking families;
  bool partial = false;  ///< stopped early: the families are the best among what was scored
  std::string partial_reason;
};

/// The lengths a query searches by default (see search_settings::lengths), or input_error
/// naming how many candidates exist when no length up to 2N+2 has N of them.
length_range default_lengths(const family_query& query, const run_limits& runs);

/// Enumerates and scores the candidates of each length, parallel where work fans out.
/// When control.stop rises, returns the pools scored so far and sets `complete` to false.
std::vector<scored_pool> score_pools(length_range lengths, const run_limits& runs,
                                     symbol_ticks durations,
                                     const std::optional<window_option>& window,
                                     const run_control& control, bool& complete);

/// Runs a search. Throws input_error for bad settings: ncodes < 1, more codes than
/// candidates (saying how many exist), lengths outside 1..64, too many candidates.
/// The result is identical for any control.threads. When control.stop rises during the
/// scoring, the families are still ranked among the candidates scored (a second interrupt
/// is the caller's to handle) and the result is marked partial.
search_result run_search(const search_settings& settings, const run_control& control);

}  // namespace beams::search
