// The whole search: candidates per length, exact scores in parallel, ranked families, front.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "beams/search/candidates.hpp"
#include "beams/run_control.hpp"
#include "beams/search/family.hpp"
#include "beams/search/scoring.hpp"
#include "beams/units.hpp"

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

/// A designer's operating range (docs/design.md section 5), as search and verify take it.
struct operating_range {
  /// The windows scored; none: one period of W above each code's longest gap.
  std::optional<window_option> window;
  /// Every code identified from this width on; at most the window's start (see
  /// check_operating_range). verify: none means the report family's own W_id.
  std::optional<rational> identify_from;
  bool identify = true;  ///< false (--no-identify): no identification requirement at all
  std::optional<turret_speed> turret;  ///< for degrees in and out, when known (the slow end)
  /// The fast end of a speed range (docs/design.md): degrees at the narrow end of the range
  /// are converted at it, and deg^2 scores are given at both speeds. nullopt: one speed.
  std::optional<turret_speed> turret_fast;
  /// The receiver's timing model; nullopt: not given (ideal, or a family file's own).
  std::optional<timing_model> timing;
  std::optional<rational> min_margin;  ///< ticks (search_settings::min_margin)
};

/// The model a margin requirement asks identification under: `timing` with its tolerance
/// raised to `min_margin` (ticks), so that every family identified under it has a margin of
/// at least min_margin, attained.
timing_model required_timing(const timing_model& timing, const std::optional<rational>& min_margin);

struct search_settings {
  receiver_limits limits;
  family_query query;
  /// Lengths to search; default: from the shortest length with ncodes candidates (in one
  /// weight class under constant weight) up to the report's 2 * ncodes + 2. Under
  /// identification longer codes stop winning (they cannot all be told apart in a narrow
  /// window), so the default goes on to the longest length with at most max_default_vertices
  /// codes identified alone (26 bits under the report's limits from 1 degree).
  std::optional<length_range> lengths;
  std::optional<window_option> window;
  /// Identification required from this width on (ticks; docs/design.md section 5): every code
  /// of a family has W_id(i | F) <= identify_from. With a window range it must not exceed
  /// the range's start, so that sigma^2_id = sigma^2 on the whole range and the scores
  /// are those of the measurements the robot keeps. None: no identification constraint.
  std::optional<rational> identify_from;
  /// The turret speed, when known: outputs then give the scores in degrees^2 too (the slow
  /// end of a speed range).
  std::optional<turret_speed> turret;
  /// The fast end of a speed range, when one was given: deg^2 scores at it too.
  std::optional<turret_speed> turret_fast;
  /// The receiver's timing model (timing_model.hpp): identification is required under it.
  timing_model timing;
  /// A timing margin required of every family (ticks): identification is required under
  /// the model with its tolerance raised to at least this, so every family found has a
  /// margin of at least it (attained).
  std::optional<rational> min_margin;
  /// The model identification is required under: `timing` with min_margin applied.
  timing_model required_timing() const { return search::required_timing(timing, min_margin); }
  /// The Pareto front's third axis (--front-axis): W_id, or the timing margin from
  /// identify_from (which it then needs).
  front_axis front = front_axis::identification_window;
  /// Rank repeated families too (--include-repeats). Default: a family whose codes are all
  /// r^k of a family at a searched length (family_query::repeat_roots_from) is skipped; the
  /// search still covers it, its root family ranks in its place (docs/design.md).
  bool include_repeats = false;
  /// The identification edges refuse pairs by their conflict keys before the exact test, and
  /// under the ideal receiver the keys decide (identification_constraint::conflicts), in the
  /// ranking and in the front's passes. Off: the exact test on every pair, the path before
  /// the keys, kept for the benchmark's comparison; results are identical.
  bool use_conflict_keys = true;
};

struct length_summary {
  int length = 0;
  std::uint64_t candidates = 0;  ///< exact count (Burnside)
  std::uint64_t scored = 0;      ///< candidates scored (all of them unless interrupted)
  bool searched = false;         ///< false: fewer than ncodes usable candidates
  std::uint64_t identified = 0;  ///< of those scored, identified alone from identify_from
};

struct search_result {
  search_settings settings;
  symbol_ticks durations;
  run_limits runs;
  length_range lengths;
  std::vector<length_summary> per_length;
  /// `families.pareto` is the front over (worst, mean, settings.front), length a column: ties
  /// there are not counted (">= 1"). Exact unless `front_complete` is false: then it covers
  /// W_id down to `front_explored_to` ticks only (the pairwise budget ran out below it), or
  /// on the margin axis the margins up to `front_explored_to` ticks only.
  family_ranking families;
  bool front_complete = true;
  rational front_explored_to = 0;
  bool partial = false;  ///< stopped early: the families are the best among what was scored
  bool scored_all = true;  ///< every candidate was scored (the stop came later, if at all)
  /// Whether the ranks shown are proven optimal: the search finished, or it was stopped
  /// only after the branch and bound had finished ranking (during the front).
  bool ranks_proven() const { return !partial || (scored_all && families.ranks_proven); }
  std::string partial_reason;
  /// Why the lengths stop at lengths.to: the proof covers lengths.from..lengths.to exactly
  /// and nothing longer (docs/design.md section 5). No bound on a longer family's worst is
  /// derived.
  std::string reach_reason;
};

/// Which candidates a search scores: all of them, or those `keep` admits.
using candidate_filter = std::function<bool(std::uint64_t bits, int length)>;

/// The lengths a query searches by default (see search_settings::lengths), or input_error
/// naming how many candidates exist when no length up to the end has N of them. `alone`:
/// under identification, the codes identified alone (identification_constraint::admits),
/// the vertices of the clique search; empty: no identification. `alone` is called in
/// parallel under control's worker limit (it must be thread-safe); a stop does not cut the
/// count short (the lengths would otherwise run on past what was counted).
length_range default_lengths(const family_query& query, const run_limits& runs,
                             const candidate_filter& alone = {}, const run_control& control = {});

/// Why default_lengths(query, runs, alone) ends where it does, in words (e.g. that the next
/// length has more codes identified alone than the clique search takes).
std::string default_lengths_reason(const family_query& query, const run_limits& runs,
                                   const candidate_filter& alone, length_range lengths);

/// Enumerates and scores the candidates of each length (those `keep` admits, when given;
/// it is called in parallel and must be thread-safe), parallel where work fans out. When control.stop rises, returns the pools scored so far
/// and sets `complete` to false.
std::vector<scored_pool> score_pools(length_range lengths, const run_limits& runs,
                                     symbol_ticks durations,
                                     const std::optional<window_option>& window,
                                     const run_control& control, bool& complete,
                                     const candidate_filter& keep = {});

/// Checks an operating range and its identification requirement (input_error naming
/// window_range or identify_from): 0 <= A <= B, identify_from >= 0 and, with a range, at
/// most its start, so that every code is identified on the whole range (sigma^2_id =
/// sigma^2 there, per code, as the search scores it).
void check_operating_range(const std::optional<window_option>& window,
                           const std::optional<rational>& identify_from);

/// Throws input_error naming param("min_margin_us") for a negative margin, or for a margin
/// required without identification (`identified` false).
void check_margin_requirement(const std::optional<rational>& min_margin, bool identified);

/// Runs a search. Throws input_error for bad settings: ncodes < 1, more codes than
/// candidates (saying how many exist), lengths outside 1..64, too many candidates.
/// The result is identical for any control.threads. When control.stop rises during the
/// scoring, the families are still ranked among the candidates scored (a second interrupt
/// is the caller's to handle) and the result is marked partial.
search_result run_search(const search_settings& settings, const run_control& control);

}  // namespace beams::search
