// Verdicts on the report's claim that C_i = 1^i 0 1^(2Nc-i) 0 is the best family.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "beams/search/family.hpp"
#include "beams/search/search.hpp"

namespace beams::search {

/// One code of the report's family: C_i as the report writes it, its necklace and scores.
struct report_code {
  int index = 0;
  std::string written;  ///< 1^i 0 1^(2NC-i) 0
  scored_code scores;   ///< bits: the canonical rotation
  rational bound;       ///< sum(g^3) / (6P), the generalised Theorem 1 bound
};

/// A family that beats the report's family on at least one score.
struct better_family {
  family f;
  bool on_worst = false, on_mean = false;
};

/// The verdict under one named constraint set (all use the report's receiver limits).
struct constraint_verdict {
  std::string name;  ///< e.g. report-length, report-length-constant-weight, pareto-up-to-2nc+6
  std::string description;  ///< one sentence
  length_range lengths;
  bool constant_weight = false;
  int min_distance = 0;               ///< least cyclic Hamming distance between codes (<= 1: none)
  std::optional<rational> identify_from;  ///< every code identified from this width on (W_id)
  bool report_admissible = false;     ///< the report's family is one of this set's families
  std::string excluded;  ///< why it is not, in words ("" when it is)
  std::optional<family> best;         ///< rank 1 by (worst, mean, length); none if no family exists
  exact_real best_worst;              ///< the least worst of any family here
  std::optional<big_int> worst_ties;  ///< families reaching it (not counted under a distance)
  rational best_mean;                 ///< the least mean of any family here, whatever its worst
  std::optional<big_int> mean_ties;   ///< families reaching it (not counted under a distance)
  bool optimal_worst = false;         ///< admissible, and no family here has a smaller worst
  bool optimal_mean = false;          ///< admissible, and no family here has a smaller mean
  bool optimal = false;               ///< admissible, and its (worst, mean, length) is rank 1
  bool unique = false;                ///< optimal and the only family of rank 1
  bool on_front = false;              ///< admissible and not dominated in (worst, mean, length)
  std::vector<family> front;          ///< the Pareto front of this set
  std::vector<better_family> better;  ///< front families beating the report on worst or mean
};

struct verify_result {
  int ncodes = 0;
  operating_range range;
  int length = 0;  ///< 2 NC + 2
  receiver_limits limits;
  symbol_ticks durations;
  run_limits runs;
  std::vector<report_code> codes;
  exact_real worst;  ///< the report family's worst (ticks^2)
  /// The receiver's timing model (range.timing, ideal when not given) and the one the
  /// identified sets require: its tolerance raised to range.min_margin (search_settings).
  timing_model timing, required_timing;
  /// The report family's W_id (ticks) under `timing`; nullopt when some code is never
  /// identified. An integer under the exact receiver, a rational under a timing model.
  std::optional<rational> identification_window;
  /// The width the identified sets require identification from: range.identify_from, else
  /// the report family's own W_id; nullopt when neither exists.
  std::optional<rational> identify_from;
  /// The report family's timing margin from identify_from (identification.hpp), under the
  /// model's relative tolerance and mark excess; nullopt when not identified from it.
  std::optional<timing_margin> margin;
  rational mean;     ///< the report family's mean
  bool within_limits = true;
  std::vector<std::string> violations;  ///< one line per broken limit, naming the code
  std::vector<constraint_verdict> sets;  ///< the sets settled (all of them unless stopped)
  /// The names of the sets a stop left unsettled (not in `sets`), in the usual order.
  std::vector<std::string> unfinished;
  bool partial = false;
  std::string partial_reason;
};

/// Scores the report's family for `ncodes` and rules on it under five constraint sets:
/// its stated requirements at its length 2NC+2; the same with constant weight (its
/// checksum); the same with noise immunity as a cyclic distance >= 2 between codes (which
/// constant weight implies); any single length up to 2NC+2; the Pareto front of lengths
/// up to 2NC+6; and two identification sets, every code identified from the report
/// family's own W_id (or range.identify_from), at its length and over every length up to
/// 2NC+6. With range.window every score is over that range. Identification is judged under
/// range.timing (docs/design.md section 7), with a margin of range.min_margin required when
/// given; a speed range is already in range.window (its narrow end at the fast speed).
/// Exact throughout.
/// Throws input_error when ncodes < 1, the lengths needed are beyond the search's limits,
/// or range.identify_from exceeds the window's start.
verify_result verify_report(int ncodes, const run_control& control,
                            const receiver_limits& limits = {}, const operating_range& range = {});

}  // namespace beams::search
