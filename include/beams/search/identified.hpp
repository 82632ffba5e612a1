// Identification as a search constraint (docs/design.md section 5): a family whose every code is
// identified from W_lo on, as a vertex filter and the edges of a compatibility graph.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <optional>
#include <span>
#include <utility>

#include "beams/code.hpp"
#include "beams/identification.hpp"
#include "beams/rational.hpp"
#include "beams/search/candidates.hpp"
#include "beams/search/family.hpp"
#include "beams/search/scoring.hpp"

namespace beams::search {

/// "Every code identified from `from` on": W_id(i | F) <= from for every code i. Since
/// W_id(i | F) = max over j of W_id(i | {i, j}) (and W_id(i | {i}) alone), that is a
/// condition on single codes (admits) and on pairs (compatible), so a family meets it
/// exactly when it is a clique of the compatibility graph of admitted codes.
/// Identification windows are whole ticks (sums of whole-tick runs), so only floor(from)
/// matters. Timing tolerance 0: the receiver rounds durations to symbols.
class identification_constraint {
 public:
  /// REQUIRES: from >= 0 (input_error naming identify_from otherwise).
  identification_constraint(const rational& from, symbol_ticks durations);

  const rational& from() const { return from_; }

  /// W_id(i | {i}) <= from: every window of width `from` of the code alone shows a gap.
  bool admits(std::uint64_t bits, int length) const;
  /// Builds the burst profiles of every code of `pools` once, so that compatible() on
  /// them allocates nothing. Call before the graph is built (not thread-safe).
  void prepare(std::span<const scored_pool> pools);
  /// Applies the constraint to a ranking's input: drops the codes it does not admit,
  /// prepares the rest, and ANDs compatible() into query.compatible. The query then refers
  /// to this object, which must outlive its use.
  void restrict(std::vector<scored_pool>& pools, family_query& query);
  /// W_id(a | {a, b}) <= from and W_id(b | {a, b}) <= from. Symmetric; thread-safe after
  /// prepare() (codes not prepared are profiled on the fly).
  bool compatible(const scored_code& a, const scored_code& b) const;

 private:
  burst_profile profile_of(const scored_code& c) const;

  rational from_;
  ticks limit_;  ///< floor(from), capped at max_period_ticks (no W_id is wider)
  symbol_ticks durations_;
  /// Prepared profiles by (length, bits).
  struct code_key_hash {
    std::size_t operator()(const std::pair<int, std::uint64_t>& key) const;
  };
  std::unordered_map<std::pair<int, std::uint64_t>, burst_profile, code_key_hash> prepared_;
};

/// The family's W_id in ticks (max over its codes of W_id(i | F)), exactly; nullopt when
/// some code is never identified against another (equal burst/gap sequences forever).
std::optional<ticks> family_identification_window(const family& f, symbol_ticks durations);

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
/// Sets `complete` false (and `explored_to`, the least W_id threshold fully explored) when
/// the pair or node budget, or control, stops it.
std::vector<family> identification_front(std::span<const scored_pool> pools,
                                         const family_query& query, symbol_ticks durations,
                                         const family_ranking& first, const run_control& control,
                                         bool& complete, ticks& explored_to);

}  // namespace beams::search
