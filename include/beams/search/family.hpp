// Code families: ranking by (worst, mean, length) with exact tie counts, and the Pareto front.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "beams/exact_real.hpp"
#include "beams/rational.hpp"
#include "beams/run_control.hpp"
#include "beams/search/scoring.hpp"

namespace beams::search {

/// Every scored candidate of one length.
struct scored_pool {
  int length = 0;
  std::vector<scored_code> codes;
};

/// What a family must satisfy. A family is `ncodes` distinct necklaces of one length (so no
/// code is a rotation of another).
struct family_query {
  int ncodes = 5;
  bool constant_weight = false;  ///< every code has the same number of ones
  int min_distance = 0;  ///< min cyclic Hamming distance between two codes; <= 1 is no constraint
  int top = 10;          ///< ranks kept
  /// Search nodes allowed to the clique search (--min-distance) before it stops and reports
  /// an incomplete result; the tie-free search never needs it.
  std::uint64_t clique_budget = 200'000'000;
};

/// One rank: a score class (worst, mean, length) and one family of it.
/// worst = max of the codes' worst, mean = average of the codes' means, exact, ticks^2.
/// `ties` counts every family of the class exactly (this one included); the family shown is
/// the first of the class in candidate order: its codes, listed by (mean, worst, bit string),
/// are lexicographically first.
struct family {
  int length = 0;
  std::vector<scored_code> codes;  ///< in candidate order (mean, worst, bits)
  exact_real worst;
  rational mean;
  big_int ties = 1;
};

struct family_ranking {
  std::vector<family> ranked;  ///< the best `top` classes, by (worst, mean, length)
  std::vector<family> pareto;  ///< non-dominated classes in (worst, mean, length), by worst
  bool complete = true;        ///< false when stopped early (stop flag, clique budget)
  std::string incomplete_reason;
};

/// The tie-break rule in words, for outputs.
extern const char* const tie_break_rule;

/// Ranks the families drawn from `pools` (one per length) without listing subsets.
///
/// Without a distance constraint the codes are grouped by identical (worst, mean); a family
/// up to ties is how many codes it takes from each group, and its ties are the product of
/// binomial coefficients C(group size, taken). For each worst level w (ascending), the
/// families whose worst is exactly w are streamed in increasing mean by a best-first search
/// over these choices (moving one code to the next group in mean order never lowers the
/// sum, and reaches every choice), split by the first group of level w used, so each family
/// appears once. With --min-distance the families are the cliques of the compatibility
/// graph (cliques.cpp). With constant weight each weight class is ranked on its own; equal
/// classes of different weights merge (ties add).
/// REQUIRES: query.ncodes >= 1, query.top >= 1.
family_ranking rank_families(std::span<const scored_pool> pools, const family_query& query,
                             const run_control& control);

/// The number of families whose worst is exactly `worst`, over all pools: per pool (and
/// weight class) C(#codes with worst <= w, N) - C(#codes with worst < w, N). Exact.
/// REQUIRES: query.min_distance <= 1.
big_int families_with_worst(std::span<const scored_pool> pools, const family_query& query,
                            const exact_real& worst);

/// The least family mean over all pools, whatever the worst, and how many families reach
/// it. REQUIRES: query.min_distance <= 1 and some pool has a family.
struct mean_optimum {
  rational mean;
  big_int ties;
};
mean_optimum best_mean(std::span<const scored_pool> pools, const family_query& query);

/// C(n, k), exact (0 when k > n or k < 0).
big_int binomial(long long n, long long k);

}  // namespace beams::search
