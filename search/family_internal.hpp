// Shared by family.cpp and cliques.cpp: one pool of codes in candidate order, with worst levels.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "beams/search/family.hpp"

namespace beams::search::detail {

/// Exact rational comparison by cross-multiplication: cpp_rational's own == and < go
/// through boost::rational's division-based comparison, which dominated the ranking time.
int compare_exact(const rational& a, const rational& b);
inline bool same_value(const rational& a, const rational& b) {
  return numerator(a) == numerator(b) && denominator(a) == denominator(b);  // both reduced
}

/// Candidate order: (mean, worst, bit string). Families are shown and tie-broken by it.
bool candidate_less(const scored_code& a, const scored_code& b);

/// Codes of one length (and one weight class under --constant-weight) in candidate order,
/// with the distinct worst values ascending and each code's index among them.
struct ordered_pool {
  int length = 0;
  std::vector<const scored_code*> codes;
  std::vector<exact_real> levels;
  std::vector<int> level_of;
};
ordered_pool order_pool(int length, std::vector<const scored_code*> codes);

/// Builds the family taking codes[k] for k in `members` (positions in candidate order).
family make_family(const ordered_pool& pool, const std::vector<int>& members, int level,
                   const rational& mean, const big_int& ties);

/// What the clique branch and bound returns: the best `top` classes and the Pareto front
/// over all pools (classes of equal key from different pools already merged), whether it
/// finished (proving optimality), and the nodes it visited.
struct clique_ranking {
  std::vector<family> ranked, pareto;
  bool complete = true;
  bool ranks_proven = true;                ///< the ranking phase finished (front may not have)
  std::optional<exact_real> worst_bound;   ///< when not: every unranked family has worst >= it
  std::string reason;
  std::uint64_t nodes = 0;
  std::uint64_t settled_by_keys = 0;  ///< pools the key-count proof settled without a graph
  std::uint64_t local_sets = 0;       ///< local sets the searches built
  family_ranking::pruned_pools front_pruned;
};

/// Ranks the cliques of the compatibility graphs of `pools` (taken in order; lengths
/// ascending) by branch and bound over worst levels (cliques.cpp).
clique_ranking rank_cliques(const std::vector<ordered_pool>& pools, const family_query& query,
                            const run_control& control);

/// The least p dividing `length` such that the code is invariant under rotation by p bits:
/// the code is (its first p bits)^(length / p).
int code_period(std::uint64_t bits, int length);

/// Whether the codes (each of `length` bits) are a repeated family under
/// query.repeat_roots_from (family.hpp): all r_i^k for one k > 1, length / k >=
/// repeat_roots_from, and the roots keep query.min_distance. False when repeat_roots_from is 0.
bool is_repeat_family(const std::vector<const scored_code*>& codes, int length,
                      const family_query& query);

/// The primes p dividing `length` with length / p >= query.repeat_roots_from (ascending):
/// the repeat factors that can make a family of this length a repeat. Empty when repeats rank.
std::vector<int> repeat_primes(int length, const family_query& query);

/// The key-count proof (cliques.cpp) on `pool`, run however many roots it has: whether it
/// shows that no `need` codes of the pool are pairwise unrefused by query.conflicts (so that
/// its compatibility graph holds no such clique). False when it proves nothing: the keys do
/// not count, or it met such a set of codes, or it ran past its row or node limit (cliques.cpp).
bool key_count_proves_clique_free(const ordered_pool& pool, const family_query& query,
                                  std::size_t need);

/// The compatibility graph of `pool` as the clique search receives it (cliques.cpp), for
/// tests: after peeling to the (need - 1)-core, each kept code's candidate position
/// (ascending) with the positions of its kept neighbours after it, ascending.
std::vector<std::pair<int, std::vector<int>>> compatibility_core(const ordered_pool& pool,
                                                                 const family_query& query,
                                                                 std::size_t need);

/// Whether the cyclic Hamming distance of a and b (both of `length` bits), the least over
/// rotations r of popcount(a ^ rot(b, r)), is below d.
bool cyclic_distance_below(std::uint64_t a, std::uint64_t b, int length, int d);

}  // namespace beams::search::detail
