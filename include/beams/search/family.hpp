// Code families: ranking by (worst, mean, length) with exact tie counts, and the Pareto front.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "beams/code.hpp"
#include "beams/exact_real.hpp"
#include "beams/identification.hpp"
#include "beams/rational.hpp"
#include "beams/run_control.hpp"
#include "beams/search/scoring.hpp"

namespace beams::search {

/// Every scored candidate of one length.
struct scored_pool {
  int length = 0;
  std::vector<scored_code> codes;
  std::uint64_t filtered_out = 0;  ///< candidates a search's filter left out (not scored)
};

/// A code's conflict keys (family_query::conflicts): bit strings, each tagged with its length
/// (the value with a 1 above its top bit). `shown`: patterns that some window of the code
/// wider than the query's narrowest shows, and that any code holding them can be taken for;
/// `held`: the code's cyclic factors, which it can be taken for. A pair where a shown key of
/// one is held by the other is refused. Both sides being facts about one code each, keys
/// from several constraints combine by concatenation.
struct conflict_keys {
  std::vector<std::uint64_t> shown, held;
};

/// Most candidates per pool (one length, one weight class under constant weight) of a
/// search without identification: at most an n x n bit matrix (50 MB; a sparse graph takes
/// its edges). run_search refuses larger pools before scoring.
inline constexpr std::uint64_t max_clique_vertices = 20'000;

/// Most codes per length the default lengths of an identified search take (search.hpp's
/// default_lengths): a graph that size costs about a second. It is also the most codes of a
/// pool whose graph an identified search builds before ranking: a larger pool (a length
/// past the default ones, asked for with --length-range) waits for the others' ranks to
/// prune it (family_query::full_graph_vertices, which identification_constraint::constrain
/// lowers to this), so the default lengths are searched whole and every longer one only
/// among its codes that can still enter a rank. Without identification no pool waits.
inline constexpr std::uint64_t max_default_vertices = 8000;

/// Most vertices of the graph of a pool searched after the others (pruned to the ranks, or
/// whole when they rank fewer than `top` classes): at most a bit matrix of 1.8 GB.
inline constexpr std::uint64_t max_pruned_vertices = 120'000;

/// What a family must satisfy. A family is `ncodes` distinct necklaces of one length (so no
/// code is a rotation of another).
struct family_query {
  int ncodes = 5;
  bool constant_weight = false;  ///< every code has the same number of ones
  int min_distance = 0;  ///< min cyclic Hamming distance between two codes; <= 1 is no constraint
  int top = 10;          ///< ranks kept
  /// A further pairwise constraint (e.g. identification: W_id(i | {i, j}) <= W_lo both
  /// ways), an edge predicate of the compatibility graph; it must be symmetric. Combined by
  /// AND with min_distance (and constant weight). Empty: none.
  std::function<bool(const scored_code&, const scored_code&)> compatible;
  /// Conflict keys, a fast certificate for `compatible` (conflict_keys below): two codes
  /// where a `shown` key of one is a `held` key of the other are never compatible. The graph
  /// refuses those pairs a row at a time with word operations and asks `compatible` (or
  /// `compatible_unrefused`) only for the rest (cliques.cpp). Empty: every pair is asked.
  std::function<conflict_keys(const scored_code&)> conflicts;
  /// Where the conflict keys decide part of `compatible` (identification under the ideal
  /// receiver: a pair no key refuses is identified, docs/design.md section 5, "The keys
  /// decide"), the rest of it, asked in its place for the pairs a screen of the keys leaves;
  /// a pool the keys do not screen still asks `compatible`. Empty: `compatible` everywhere.
  /// It is valid only with the `conflicts` it was set with: whoever replaces `compatible`
  /// or `conflicts` replaces or clears this too.
  std::function<bool(const scored_code&, const scored_code&)> compatible_unrefused;
  /// Count the families of each shown class exactly (--count-ties). Without a pairwise
  /// constraint ties are always exact (binomials); with one, the branch and bound reports
  /// only the families it saw (family::ties_exact false) unless this is set.
  bool count_ties = false;
  /// Repeats are not new ranks: when > 0, a family whose every code is r^k for one common
  /// k > 1 with length / k >= repeat_roots_from (the root family's length inside the searched
  /// lengths, roots keeping min_distance) is skipped in the ranking, the front and the ties:
  /// it is the same signals as its root family, which ranks itself (docs/design.md,
  /// "Repeated families"). 0: every family ranks (--include-repeats).
  int repeat_roots_from = 0;
  /// With count_ties: stop counting a class at this many families (0: no limit); a class
  /// that reaches it reports ties = tie_limit, ties_exact false.
  std::uint64_t tie_limit = 0;
  /// Search nodes allowed to the clique search before it stops and reports an incomplete
  /// result (the best families found, not proven optimal); the pairwise-free search never
  /// needs it.
  std::uint64_t clique_budget = 2'000'000'000;
  /// A pool with more codes is searched after the others: once they rank `top` classes, its
  /// graph holds just its codes whose worst is at most the top-th class's (no other can
  /// enter a rank), and the front leaves out its families above that worst
  /// (family_ranking::front_pruned); otherwise all its codes. At most max_pruned_vertices
  /// either way, else the ranking refuses it. Tests lower it to prune small pools.
  std::uint64_t full_graph_vertices = max_clique_vertices;
  /// The most vertices of such a pool's graph (max_pruned_vertices); tests lower it.
  std::uint64_t pruned_graph_vertices = max_pruned_vertices;
  /// Prove a pool free of N-cliques from its conflict keys' counts, without its graph, where
  /// that is cheap (cliques.cpp; docs/design.md section 5, "Lengths proven empty by counting
  /// keys"). The results are the same either way; the bench turns it off for comparison.
  bool key_count_proof = true;
  /// Search below a vertex of a sparse graph on its candidates renumbered, a few words per
  /// set instead of the pool's (cliques.cpp; docs/design.md section 5, "The search below a
  /// sparse vertex runs on local sets"). The results and node counts are the same either
  /// way; the bench and a test turn it off for comparison.
  bool local_sets = true;
  /// Peel a sparse graph's edges that lie in fewer than N - 2 triangles before the search
  /// (cliques.cpp; docs/design.md section 5, "Edges in too few triangles are peeled"). The
  /// results are the same either way; the bench and a test turn it off for comparison.
  bool truss_peeling = true;
  /// Bound each root's child once per level, the roots side by side, and let every search of
  /// the level read those bounds (cliques.cpp; docs/design.md section 5, "The roots' bounds
  /// are computed once, side by side"). The results and node counts are the same either
  /// way; the bench and a test turn it off for comparison.
  bool root_bounds = true;
  /// Whether some pairwise constraint is on (min_distance > 1 or `compatible`).
  bool pairwise() const { return min_distance > 1 || static_cast<bool>(compatible); }
};


/// One rank: a score class (worst, mean, length) and one family of it.
/// worst = max of the codes' worst, mean = average of the codes' means, exact, ticks^2.
/// `ties` counts the families of the class (this one included): exactly when `ties_exact`,
/// else a lower bound (the families the branch and bound saw: "1 shown, >= ties tied").
/// The family shown is the first of the class in candidate order: its codes, listed by
/// (mean, worst, bit string), are lexicographically first (in either case).
struct family {
  int length = 0;
  std::vector<scored_code> codes;  ///< in candidate order (mean, worst, bits)
  exact_real worst;
  rational mean;
  big_int ties = 1;
  bool ties_exact = true;
  /// W_id of the family in ticks (identified.hpp), set by the search for every family it
  /// shows; nullopt when some code is never identified against another.
  std::optional<rational> identification_window;
  /// Its timing margin from the search's identify_from (identification.hpp), when the search
  /// requires identification; nullopt otherwise or when not computed.
  std::optional<timing_margin> margin;
};

/// The third axis of a search's Pareto front, beside (worst, mean): the family's W_id (the
/// narrower the better) or its timing margin from identify_from (the larger the better).
enum class front_axis { identification_window, margin };

struct family_ranking {
  std::vector<family> ranked;  ///< the best `top` classes, by (worst, mean, length)
  /// Non-dominated classes in (worst, mean, length), by worst. A search replaces it by its
  /// front over (worst, mean, W_id) (search.hpp).
  std::vector<family> pareto;
  bool complete = true;        ///< false when stopped early (stop flag, clique budget)
  std::string incomplete_reason;
  /// Nodes of the clique branch and bound (0 without a pairwise constraint).
  std::uint64_t nodes = 0;
  /// Pools the key-count proof (family_query::key_count_proof) showed to hold no family,
  /// without building their graphs; not in any output, a count for tests and profiling.
  std::uint64_t pools_settled_by_keys = 0;
  /// Local sets the clique search built (family_query::local_sets); likewise only a count.
  std::uint64_t local_sets = 0;
  /// When stopped early: whether the ranks were already proven (only the front stopped),
  /// and if not, a lower bound on the worst of every family not ranked (the worst level
  /// being searched; all levels below it are exhausted): the gap to the incumbent.
  bool ranks_proven = true;
  std::optional<exact_real> worst_bound;
  /// Pools pruned to the ranks (family_query::full_graph_vertices): their lengths
  /// (ascending, once each) and the worst above which their families were not searched, so
  /// the front is exact only up to it at those lengths. Empty when no pool was pruned.
  struct pruned_pools {
    std::vector<int> lengths;
    std::optional<exact_real> above;
    std::uint64_t codes_over = 0;  ///< their pools had more codes than this
  } front_pruned;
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
/// appears once. With a pairwise
/// constraint the families are the cliques of the compatibility graph, ranked by a branch and
/// bound that proves the optimum (cliques.cpp). With constant weight each weight class is
/// ranked on its own; equal classes of different weights merge (ties add). When stopped
/// early (control.stop, clique budget) the result holds the best families found, is marked
/// incomplete, and every family in it is feasible.
/// REQUIRES: query.ncodes >= 1, query.top >= 1.
family_ranking rank_families(std::span<const scored_pool> pools, const family_query& query,
                             const run_control& control);

/// The number of families whose worst is exactly `worst`, over all pools: per pool (and
/// weight class) C(#codes with worst <= w, N) - C(#codes with worst < w, N). Exact.
/// REQUIRES: query.min_distance <= 1. The pools are sorted under control's worker limit.
big_int families_with_worst(std::span<const scored_pool> pools, const family_query& query,
                            const exact_real& worst, const run_control& control = {});

/// The least family mean over all pools, whatever the worst, and how many families reach
/// it. REQUIRES: query.min_distance <= 1 and some pool has a family.
struct mean_optimum {
  rational mean;
  big_int ties;
};
mean_optimum best_mean(std::span<const scored_pool> pools, const family_query& query,
                       const run_control& control = {});

/// C(n, k), exact (0 when k > n or k < 0).
big_int binomial(long long n, long long k);

}  // namespace beams::search
