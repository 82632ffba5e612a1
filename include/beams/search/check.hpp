// Checking a user's family: receiver limits, distinctness, distance, scores, rank vs the optimum.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "beams/family_file.hpp"
#include "beams/run_control.hpp"
#include "beams/search/family.hpp"
#include "beams/search/scoring.hpp"
#include "beams/search/search.hpp"

namespace beams::search {

/// What to check: the codes (bit strings as transmitted), the receiver limits and symbol
/// timing, the window range of the scores, and the constraints of the exhaustive search the
/// family is ranked against (the family's own size and length, plus these).
struct check_request {
  std::vector<std::string> bits;
  receiver_limits limits;
  std::optional<window_option> window;
  bool constant_weight = false;
  int min_distance = 0;
  int top = 20;  ///< ranks searched; a family below them is reported as "beyond"
  /// Every code identified from this width on (ticks), under `timing`; none: not required.
  std::optional<rational> identify_from;
  timing_model timing;  ///< the receiver's timing model (timing_model.hpp)
  /// The lengths ranked among (those the family was designed over); default: its own length.
  std::optional<length_range> lengths;
};

struct beacon_check {
  std::string bits;
  int length = 0;
  std::uint64_t necklace = 0;           ///< canonical rotation, MSB first
  std::vector<std::string> violations;  ///< broken receiver limits, in words
  exact_real worst;                     ///< ticks^2, over the request's range
  rational mean;
};

struct family_check {
  std::vector<beacon_check> beacons;
  run_limits runs;
  symbol_ticks durations;
  bool within_limits = true;
  /// Pairs (i, j), i < j, of beacons that are rotations of each other (the receiver cannot
  /// tell them apart): the first max_listed_rotation_pairs in (i, j) order.
  std::vector<std::pair<std::size_t, std::size_t>> rotations;
  std::uint64_t rotation_pairs = 0;  ///< how many such pairs there are in all
  bool distinct = true;
  /// Least cyclic Hamming distance between two beacons (all of one length, two or more).
  std::optional<int> min_distance;
  bool constant_weight = false;
  exact_real worst;  ///< max over beacons
  rational mean;     ///< average over beacons
  /// W_id(i | F) of each beacon and the family's, under the request's timing; nullopt: some
  /// phase never identifies it.
  std::vector<std::optional<rational>> w_id;
  std::optional<rational> family_w_id;
  /// With identify_from: whether every code is identified from it, and the timing margin
  /// there (nullopt when not identified even at tolerance 0).
  bool identified = true;
  std::optional<timing_margin> margin;
  /// The exhaustive search with the same constraints: ncodes = the family's size, its one
  /// length, the limits, the window, and the request's constant weight and distance.
  bool ranked = false;
  std::string not_ranked;         ///< why not, in words
  std::optional<family> optimum;  ///< rank 1 of that search
  std::size_t rank = 0;           ///< the family's rank (1 + classes strictly better)
  bool rank_beyond_top = false;   ///< every one of the `top` classes searched is better
  bool ties_optimum = false;      ///< same (worst, mean) as the optimum
  bool partial = false;           ///< the search was stopped early
};

/// The most beacons check takes (its distance is over every pair).
inline constexpr std::size_t max_check_beacons = 4096;
/// The rotation pairs a check lists; beyond them it counts.
inline constexpr std::size_t max_listed_rotation_pairs = 20;

/// The family file with every number it states recomputed from its codes, its timing and its
/// design (each beacon's worst and mean over its window, the family's, W_id under the design's
/// timing model, the margin from design.identify_from): what export writes, never the
/// numbers as the file gave them.
family_file recomputed_family(const family_file& file);

/// Checks a family, exactly. Throws input_error when a bit string is not a code (bad
/// characters, no '1', more than max_length bits), the request has no codes or more than
/// max_check_beacons (naming the family).
family_check check_family(const check_request& request, const run_control& control);

}  // namespace beams::search
