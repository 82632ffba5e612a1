// Identification as a search constraint (docs/design.md section 5): a family whose every code is
// identified from W_lo on, as a vertex filter and the edges of a compatibility graph.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "beams/code.hpp"
#include "beams/identification.hpp"
#include "beams/rational.hpp"
#include "beams/run_control.hpp"
#include "beams/search/candidates.hpp"
#include "beams/search/family.hpp"
#include "beams/search/scoring.hpp"

namespace beams::search {

/// "Every code identified from `from` on": W_id(i | F) <= from for every code i. Since
/// W_id(i | F) = max over j of W_id(i | {i, j}) (and W_id(i | {i}) alone), that is a
/// condition on single codes (admits) and on pairs (compatible), so a family meets it
/// exactly when it is a clique of the compatibility graph of admitted codes.
/// Under the receiver's timing model (timing_model.hpp; ideal by default) every W_id is a
/// multiple of 1/scale ticks (scaled_timing), so only floor(from * scale) matters.
class identification_constraint {
 public:
  /// REQUIRES: from >= 0 (input_error naming identify_from otherwise).
  identification_constraint(const rational& from, symbol_ticks durations,
                            const timing_model& timing = {});

  const rational& from() const { return from_; }
  /// The spacing of the W_id values under the timing model: 1/scale ticks (1 when ideal).
  rational resolution() const;

  /// W_id(i | {i}) <= from: every window of width `from` of the code alone shows a gap.
  bool admits(std::uint64_t bits, int length) const;
  /// Registers the codes of `pools` so that compatible() on them (those very elements, found
  /// by address: the pools must not move or change after) allocates nothing: each pool's
  /// burst profiles are built once, in parallel, by the first compatible() that needs one
  /// of them. A pool whose pairs the conflict keys decide never needs them (at 32 bits from
  /// 1 degree, 109,304 profiles). Call before the graph is built (not thread-safe).
  void prepare(std::span<const scored_pool> pools);
  /// Codes whose burst profiles have been built so far. For tests, between searches (it
  /// reads the profiles unsynchronised).
  std::size_t profiled_codes() const;
  /// Applies the constraint to a ranking's input: drops the codes it does not admit, then
  /// constrain()s the rest. Once `control` is stopped the codes not checked yet are dropped
  /// (the pools keep only admitted codes: a partial, sound input).
  void restrict(std::vector<scored_pool>& pools, family_query& query,
                const run_control& control = {});
  /// restrict() on pools whose every code it admits (filtered before scoring, as a search
  /// does): prepares them, ANDs compatible() into query.compatible and adds conflicts() to
  /// query.conflicts (unless use_conflict_keys(false)); under the ideal receiver, with the
  /// keys, query.compatible_unrefused is the outer constraint alone; it lowers
  /// query.full_graph_vertices to max_default_vertices (family.hpp: lengths past the default
  /// ones wait for the ranks). The query then refers to this object, which must outlive its
  /// use. REQUIRES: admits() every code of `pools`.
  void constrain(std::span<const scored_pool> pools, family_query& query,
                 const run_control& control = {});
  /// The codes of `pool` it admits, checked in parallel under control's worker limit (once
  /// stopped, those checked), in order.
  scored_pool admitted_pool(const scored_pool& pool, const run_control& control = {}) const;
  /// W_id(a | {a, b}) <= from and W_id(b | {a, b}) <= from. Symmetric; thread-safe after
  /// prepare() (codes not prepared are profiled on the fly).
  bool compatible(const scored_code& a, const scored_code& b) const;
  /// The least k such that k symbols last longer than `from` (k * min(t1, t0) > from), or 0
  /// when k > 62 (no conflict keys).
  int factor_bits() const { return factor_bits_; }
  /// The code's conflict keys (family.hpp's conflict_keys), two certificates that a pair is
  /// never identified from `from`, under any timing model (docs/design.md section 5, "Pairs
  /// refused by their factors"):
  /// - every cyclic factor of k = factor_bits() bits is shown and held: k symbols last longer
  ///   than `from`, so two codes with a common one show the same durations in a window
  ///   wider than `from` placed inside it;
  /// - from each 1 of the code, the shortest factor u of fewer than k bits that ends with a
  ///   1 and that a window wider than `from` can show is shown: u's span, plus the gap
  ///   before it when u starts a burst and the gap after it when u ends one (the burst then
  ///   seen whole). Such a window shows u's bursts and gaps, the end bursts as lower bounds,
  ///   so any code holding u as a factor can be taken for it. A longer u from the same 1
  ///   holds the shortest, so the shortest refuses every pair a longer one does;
  /// - every cyclic factor of 1..k bits is held.
  /// Under the ideal receiver the keys are also complete: for two codes identified alone
  /// from `from`, no key of one held by the other means the pair is identified
  /// (docs/design.md section 5, "The keys decide"), and constrain() then leaves the exact test
  /// to the pairs no screen of the keys reaches (family_query::compatible_unrefused).
  /// Empty when factor_bits() is 0.
  conflict_keys conflicts(const scored_code& c) const;
  /// The code's clearing keys under the ideal timing model (docs/design.md section 5, "Pairs
  /// cleared by their factors"): from each burst s of the code, two bit strings (tagged by
  /// length as conflict keys are) such that, when no clearing key of either code is a cyclic
  /// factor of the other, the pair is identified from `from` without the exact test.
  /// nullopt when a key would exceed 62 bits, when the code alone is not identified from
  /// `from`, or under a timing model that is not ideal: such a code's pairs are all tested.
  std::optional<std::vector<std::uint64_t>> clearing_keys(const scored_code& c) const;
  /// Whether admits() holds for each code of `pool`, decided in parallel under control's
  /// worker limit (once stopped, the codes not decided yet are not admitted).
  std::vector<char> admitted_codes(const scored_pool& pool, const run_control& control) const;
  /// Whether the clearing keys of the pool constrain() prepared show (a, b) identified: then
  /// compatible(a, b) holds without the exact test. False when a or b is not an element of
  /// one such pool, or that pool's keys were not worth building (they clear few pairs).
  bool cleared(const scored_code& a, const scored_code& b) const;
  /// Whether constrain() also installs conflicts() and builds the clearing keys (default on;
  /// off: the exact test on every pair, the path before the keys, kept for the benchmark's
  /// comparison and the tests).
  void use_conflict_keys(bool on) { conflict_keys_on_ = on; }

 private:
  burst_profile profile_of(const scored_code& c) const;

  rational from_;
  scaled_timing timing_;
  ticks limit_;  ///< floor(from * scale), capped at max_period_ticks * scale (no W_id is wider)
  symbol_ticks durations_;
  int factor_bits_ = 0;
  bool conflict_keys_on_ = true;
  /// A prepared pool's burst profiles, built by the first compatible() that needs one
  /// (identified.cpp).
  struct lazy_profiles;
  /// Prepared pools: a code's profile is found from its address, with no hashing (the graph
  /// asks for it n^2 times).
  struct prepared_range {
    const scored_code* first = nullptr;
    std::size_t size = 0;
    std::size_t offset = 0;  ///< index of first's (length, bits) in keys_
    std::shared_ptr<lazy_profiles> profiles;
    /// Pairs the clearing keys leave to the exact test: `size` rows of (size + 63) / 64
    /// words, bit j of row i set when i and j may not be identified; empty when not built.
    std::vector<std::uint64_t> risky;
  };
  /// Where a code of a prepared pool is: its range and its index in that range.
  struct prepared_place {
    const prepared_range* range = nullptr;
    std::size_t index = 0;
  };
  /// The place of `c` when c is an element of a prepared pool (found by its address, checked
  /// against its length and bits), else nullopt.
  std::optional<prepared_place> place_of(const scored_code& c) const;
  /// cleared() on two places.
  static bool cleared_at(const std::optional<prepared_place>& a,
                         const std::optional<prepared_place>& b);
  /// Builds each prepared range's `risky` rows from the clearing keys (in parallel).
  void build_clearing(const run_control& control);
  /// The profile of the code at `at`, its range's profiles built first if they are not yet.
  const burst_profile& profile_at(const prepared_place& at) const;

  std::vector<prepared_range> ranges_;
  std::vector<std::pair<int, std::uint64_t>> keys_;  ///< (length, bits) of each prepared code
};

/// The family's W_id in ticks (max over its codes of W_id(i | F)) under `timing`, exactly;
/// nullopt when some code is never identified against another (confusable burst/gap
/// sequences forever).
std::optional<rational> family_identification_window(const family& f, symbol_ticks durations,
                                                     const timing_model& timing = {});

/// Sets each family's timing margin from `from` (identification.hpp's family_margin) with the
/// relative tolerance and mark excess of `timing`; nullopt when not identified from `from`.
/// Each distinct ordered pair of codes is computed once, the pairs in parallel under
/// control's worker limit: the families ranked and on the front share most of their codes.
void set_timing_margins(const std::vector<family*>& families, symbol_ticks durations,
                        const rational& from, const timing_model& timing,
                        const run_control& control);

/// Pairwise identification windows the (worst, mean, W_id) front may evaluate beyond the
/// search itself, summed over its threshold passes (n^2 / 2 per pool and pass).
inline constexpr std::uint64_t max_front_pairs = 1'000'000;
/// Branch-and-bound nodes the front's threshold passes may visit in all.
inline constexpr std::uint64_t max_front_nodes = 5'000'000;

/// The Pareto front over (worst, mean, W_id) of the families of `pools` under `query`
/// (`pools` already filtered and `first` ranked under any identification requirement; the
/// passes need not repeat it, being stricter), by epsilon constraints: rank the (worst, mean)
/// front of the families with W_id <= T, take M, the largest W_id on it, and go on with
/// T = M - 1, until no family is left. The front of each pass is constant for every T
/// between two passes, so the union of the passes, filtered, is the exact front.
/// `first` is the ranking of the first pass (T = from), already computed by the caller.
/// W_id values are multiples of the timing model's resolution, so the next pass takes T = M
/// minus one resolution. Sets `complete` false (and `explored_to`, the least W_id threshold
/// fully explored) when the pair or node budget, or control, stops it. `conflict_keys`: the
/// passes' constraints use their conflict keys (use_conflict_keys), as the first pass did.
std::vector<family> identification_front(std::span<const scored_pool> pools,
                                         const family_query& query, symbol_ticks durations,
                                         const timing_model& timing, const family_ranking& first,
                                         const run_control& control, bool& complete,
                                         rational& explored_to, bool conflict_keys = true);

/// The Pareto front over (worst, mean, margin) of the families of `pools` under `query`
/// (filtered and `first` ranked under identification from `from` with `timing`, as for
/// identification_front), the margin being family_timing_margin from `from` and larger
/// being better. By epsilon constraints on the margin: rank the (worst, mean) front of the
/// families whose margin is above K, take K' as the least margin on it, and go on above K'
/// until no family is left. A family's margin is the least of its pairs' (family_margin),
/// so "above K" is a condition on pairs, an edge of the compatibility graph: identified at
/// K's tolerance, and beyond it when K is attained (docs/design.md section 7). The passes
/// share identification_front's budgets (max_front_pairs, max_front_nodes). Sets `complete`
/// false, and `explored_to` to the margin (ticks) up to which the front is exact, when a
/// budget or control stops it (families with a larger margin were not all searched).
std::vector<family> margin_front(std::span<const scored_pool> pools, const family_query& query,
                                 symbol_ticks durations, const rational& from,
                                 const timing_model& timing, const family_ranking& first,
                                 const run_control& control, bool& complete,
                                 rational& explored_to);

}  // namespace beams::search
