// Identification as a search constraint: vertex filter, edges, and a family's W_id.
#include "beams/search/identified.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <iterator>

#include "beams/error.hpp"
#include "beams/identification.hpp"

namespace beams::search {

namespace {

ticks limit_of(const rational& from, const scaled_timing& timing) {
  if (from < 0)
    throw input_error(fmt::format("invalid {} {}: a window width is >= 0 ticks",
                                  param("identify_from"), to_string(from)));
  const ticks scale = timing.fits() ? timing.scale() : 1;
  if (from >= rational(max_period_ticks)) return max_period_ticks * scale;
  return floor(from * scale).convert_to<ticks>();
}

/// k with k * min(t1, t0) > from, the least; 0 above 62 (keys tag k above a k-bit value).
int factor_bits_for(const rational& from, symbol_ticks durations) {
  const ticks shortest = std::min(durations.t1, durations.t0);
  if (from >= rational(62 * shortest)) return 0;
  return static_cast<int>(floor(from / shortest).convert_to<long long>()) + 1;
}

}  // namespace

identification_constraint::identification_constraint(const rational& from,
                                                     symbol_ticks durations,
                                                     const timing_model& timing)
    : from_(from),
      timing_(timing),
      limit_(limit_of(from, timing_)),
      durations_(durations),
      factor_bits_(factor_bits_for(from, durations)) {}

conflict_keys identification_constraint::conflicts(const scored_code& c) const {
  conflict_keys keys;
  const int k = factor_bits_, n = c.length;
  if (k == 0) return keys;
  auto bit = [&](long p) {  // bit p of the periodic extension, any p
    const long at = ((p % n) + n) % n;
    return static_cast<std::uint64_t>((c.bits >> (n - 1 - at)) & 1);
  };
  auto key = [](std::uint64_t value, int bits) { return (std::uint64_t{1} << bits) | value; };
  // Held: the factors of 1..k bits from each position; shown: those of k bits.
  for (int len = 1; len <= k; ++len) {
    const std::uint64_t mask = (std::uint64_t{1} << len) - 1;
    std::uint64_t window = 0;
    for (long p = 0; p < n + len - 1; ++p) {
      window = ((window << 1) | bit(p)) & mask;
      if (p < len - 1) continue;
      keys.held.push_back(key(window, len));
      if (len == k) keys.shown.push_back(key(window, len));
    }
  }
  // Shown: from each burst, the shortest run of whole bursts whose span and surrounding
  // gaps exceed `from`, when shorter than k bits.
  if (weight(c.bits) < n) {
    // Whole ticks: span > from exactly when span > floor(from). Spans hold fewer than 62 + 128
    // symbols (v and two gaps of at most 64 bits), each at most max_symbol_ticks: no overflow.
    const ticks from_ticks = floor(from_).convert_to<ticks>();
    for (long start = 0; start < n; ++start) {
      if (bit(start) != 1 || bit(start - 1) != 0) continue;
      long before = 0;
      while (bit(start - 1 - before) == 0) ++before;
      ticks span = 0;
      std::uint64_t value = 0;
      for (int len = 1; len < k; ++len) {
        const std::uint64_t b = bit(start + len - 1);
        value = (value << 1) | b;
        span += b ? durations_.t1 : durations_.t0;
        if (b != 1 || bit(start + len) != 0) continue;  // v must end with a burst's last bit
        long after = 0;
        while (bit(start + len + after) == 0) ++after;
        if (span + durations_.t0 * (before + after) > from_ticks) {
          keys.shown.push_back(key(value, len));
          break;
        }
      }
    }
  }
  for (std::vector<std::uint64_t>* v : {&keys.shown, &keys.held}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
  return keys;
}

rational identification_constraint::resolution() const {
  return timing_.fits() ? rational(1, timing_.scale()) : rational(0);
}

bool identification_constraint::admits(std::uint64_t bits, int length) const {
  // A code alone shows a gap in every window or not, whatever the timing.
  const std::optional<ticks> w = self_identification_window(to_code(bits, length, durations_));
  return w && rational(*w) <= from_;
}

void identification_constraint::prepare(std::span<const scored_pool> pools) {
  for (const scored_pool& pool : pools) {
    if (pool.codes.empty()) continue;
    ranges_.push_back({pool.codes.data(), pool.codes.size(), profiles_.size()});
    for (const scored_code& c : pool.codes) {
      profiles_.push_back(profile_of(c));
      keys_.emplace_back(c.length, c.bits);
    }
  }
  // By address, for the binary search of prepared_profile (the graph asks n^2 times).
  std::sort(ranges_.begin(), ranges_.end(), [](const prepared_range& a, const prepared_range& b) {
    return reinterpret_cast<std::uintptr_t>(a.first) < reinterpret_cast<std::uintptr_t>(b.first);
  });
}

burst_profile identification_constraint::profile_of(const scored_code& c) const {
  return burst_profile(to_code(c.bits, c.length, durations_));
}

const burst_profile* identification_constraint::prepared_profile(const scored_code& c) const {
  const auto at = reinterpret_cast<std::uintptr_t>(&c);
  // The last range starting at or before the code (a stale range of a freed pool that
  // overlaps a live one costs at most a fresh profile: the key check below).
  auto after = std::upper_bound(ranges_.begin(), ranges_.end(), at,
                                [](std::uintptr_t a, const prepared_range& r) {
                                  return a < reinterpret_cast<std::uintptr_t>(r.first);
                                });
  if (after == ranges_.begin()) return nullptr;
  const prepared_range& r = *std::prev(after);
  const auto first = reinterpret_cast<std::uintptr_t>(r.first);
  if (at >= first + r.size * sizeof(scored_code)) return nullptr;
  const std::size_t k = r.offset + (at - first) / sizeof(scored_code);
  // A pool moved or freed since prepare() fails this check: then it is profiled anew.
  if (keys_[k].first == c.length && keys_[k].second == c.bits) return &profiles_[k];
  return nullptr;
}

bool identification_constraint::compatible(const scored_code& a, const scored_code& b) const {
  const burst_profile* pa = prepared_profile(a);
  const burst_profile* pb = prepared_profile(b);
  std::optional<burst_profile> own_a, own_b;
  const burst_profile& fa = pa ? *pa : own_a.emplace(profile_of(a));
  const burst_profile& fb = pb ? *pb : own_b.emplace(profile_of(b));
  if (timing_.ideal()) return identified_within(fa, fb, limit_) && identified_within(fb, fa, limit_);
  // A scale too large for integers: the exact rational W_id (slow, and rare: huge
  // denominators in the tolerances).
  auto within = [&](const burst_profile& x, const burst_profile& y, const scored_code& cx,
                    const scored_code& cy) {
    if (timing_.fits()) return identified_within(x, y, limit_, timing_);
    const auto w = pairwise_identification_window(to_code(cx.bits, cx.length, durations_),
                                                  to_code(cy.bits, cy.length, durations_),
                                                  timing_.model());
    return w && *w <= from_;
  };
  return within(fa, fb, a, b) && within(fb, fa, b, a);
}

void identification_constraint::restrict(std::vector<scored_pool>& pools, family_query& query,
                                         const run_control& control) {
  // Stopped part way, a code not yet checked is dropped: what is kept stays admitted.
  for (scored_pool& p : pools)
    std::erase_if(p.codes, [&](const scored_code& c) {
      return control.stopped() || !admits(c.bits, c.length);
    });
  prepare(pools);
  query.compatible = [this, outer = query.compatible](const scored_code& a, const scored_code& b) {
    return compatible(a, b) && (!outer || outer(a, b));
  };
  if (conflict_keys_on_ && factor_bits_ > 0)
    query.conflicts = [this, outer = query.conflicts](const scored_code& c) {
      conflict_keys keys = conflicts(c);
      if (outer) {
        const conflict_keys more = outer(c);
        keys.shown.insert(keys.shown.end(), more.shown.begin(), more.shown.end());
        keys.held.insert(keys.held.end(), more.held.begin(), more.held.end());
      }
      return keys;
    };
}

namespace {

std::vector<code> codes_of(const family& f, symbol_ticks durations) {
  std::vector<code> codes;
  for (const scored_code& c : f.codes) codes.push_back(to_code(c.bits, c.length, durations));
  return codes;
}

}  // namespace

std::optional<rational> family_identification_window(const family& f, symbol_ticks durations,
                                                     const timing_model& timing) {
  return beams::family_identification_window(codes_of(f, durations), timing);
}

std::optional<timing_margin> family_timing_margin(const family& f, symbol_ticks durations,
                                                  const rational& from,
                                                  const timing_model& timing) {
  return family_margin(codes_of(f, durations), from, timing);
}

namespace {

/// W_id as a score: a family never identified is above every width.
bool w_id_leq(const std::optional<rational>& a, const std::optional<rational>& b) {
  return !b || (a && *a <= *b);
}

/// Whether a's third axis is at least as good as b's: a W_id no wider, or a margin no less.
bool axis_no_worse(const family& a, const family& b, front_axis axis) {
  if (axis == front_axis::identification_window)
    return w_id_leq(a.identification_window, b.identification_window);
  if (!a.margin || !b.margin) return a.margin.has_value() || !b.margin.has_value();
  return !margin_below(*a.margin, *b.margin);
}

/// Keeps the points no other point dominates in (worst, mean, axis); of equal points, the
/// first in (worst, mean, axis, length, candidate order). Sorted by worst, then mean.
std::vector<family> front_of(std::vector<family> points, front_axis axis) {
  auto key_less = [axis](const family& a, const family& b) {
    if (a.worst != b.worst) return a.worst < b.worst;
    if (a.mean != b.mean) return a.mean < b.mean;
    const bool ab = axis_no_worse(a, b, axis), ba = axis_no_worse(b, a, axis);
    if (ab != ba) return ab;
    return a.length < b.length;
  };
  std::stable_sort(points.begin(), points.end(), key_less);
  std::vector<family> front;
  for (family& p : points) {
    bool dominated = false;
    // Every kept q is before p: q.worst <= p.worst, and q.mean <= p.mean when worsts tie.
    for (const family& q : front)
      dominated = dominated ||
                  (q.mean <= p.mean && q.worst <= p.worst && axis_no_worse(q, p, axis));
    if (dominated) continue;
    p.ties = 1;  // the front's classes are (worst, mean, axis): not counted
    p.ties_exact = false;
    front.push_back(std::move(p));
  }
  return front;
}

timing_model with_tolerance(timing_model timing, const rational& tolerance) {
  timing.tolerance = tolerance;
  return timing;
}

}  // namespace

std::vector<family> identification_front(std::span<const scored_pool> pools,
                                         const family_query& query, symbol_ticks durations,
                                         const timing_model& timing, const family_ranking& first,
                                         const run_control& control, bool& complete,
                                         rational& explored_to) {
  complete = true;
  explored_to = 0;
  std::vector<family> points;
  const family_ranking* pass = &first;
  family_ranking next;
  std::uint64_t pairs = 0, nodes = 0;
  while (true) {
    std::optional<rational> widest = rational(0);  // M: the largest W_id on this pass's front
    for (const family& f : pass->pareto) {
      family g = f;
      g.identification_window = family_identification_window(g, durations, timing);
      if (widest && !w_id_leq(g.identification_window, widest)) widest = g.identification_window;
      points.push_back(std::move(g));
    }
    if (pass->pareto.empty() || !pass->complete) {
      complete = complete && pass->complete;
      break;
    }
    const rational step =
        identification_constraint(0, durations, timing).resolution();
    if (widest && step == 0) {  // W_id values without a known spacing: stop at the first pass
      complete = false;
      explored_to = *widest;
      break;
    }
    const rational threshold = widest ? rational(*widest - step) : rational(max_period_ticks);
    if (threshold < 0) break;
    identification_constraint constraint(threshold, durations, timing);
    std::vector<scored_pool> kept(pools.begin(), pools.end());
    family_query q = query;
    q.top = 1;
    q.count_ties = false;
    q.clique_budget = max_front_nodes - nodes;
    constraint.restrict(kept, q, control);
    if (control.stopped()) {  // the pools may lack codes it did not check
      complete = false;
      explored_to = threshold + 1;
      break;
    }
    std::uint64_t pass_pairs = 0;
    for (const scored_pool& p : kept) {
      const std::uint64_t n = p.codes.size();
      if (n >= static_cast<std::uint64_t>(query.ncodes)) pass_pairs += n * (n - 1) / 2;
    }
    if (pass_pairs == 0) break;  // no family has W_id <= threshold: the front is complete
    if (pairs + pass_pairs > max_front_pairs || nodes >= max_front_nodes || control.stopped()) {
      complete = false;
      explored_to = threshold + step;
      break;
    }
    pairs += pass_pairs;
    next = rank_families(kept, q, control);
    nodes += next.nodes;
    if (!next.complete) explored_to = threshold + step;
    pass = &next;
  }
  return front_of(std::move(points), front_axis::identification_window);
}

std::vector<family> margin_front(std::span<const scored_pool> pools, const family_query& query,
                                 symbol_ticks durations, const rational& from,
                                 const timing_model& timing, const family_ranking& first,
                                 const run_control& control, bool& complete,
                                 rational& explored_to) {
  complete = true;
  explored_to = 0;
  std::vector<family> points;
  auto take = [&](const family_ranking& pass) {  // the least margin on the pass's front
    std::optional<timing_margin> least;
    for (const family& f : pass.pareto) {
      family g = f;
      g.identification_window = family_identification_window(g, durations, timing);
      g.margin = family_timing_margin(g, durations, from, timing);
      if (g.margin && (!least || margin_below(*g.margin, *least))) least = g.margin;
      points.push_back(std::move(g));
    }
    return least;
  };
  std::optional<timing_margin> least = take(first);
  auto stop_at = [&](const timing_margin& at) {
    complete = false;
    explored_to = *at.tolerance;
  };
  if (!first.complete) {
    complete = false;
    if (least && least->tolerance) explored_to = *least->tolerance;
    return front_of(std::move(points), front_axis::margin);
  }
  std::uint64_t pairs = 0, nodes = 0;
  family_ranking next;
  // An unbounded margin has nothing above it: the front is complete.
  while (!first.pareto.empty() && least && least->tolerance) {
    std::vector<scored_pool> kept(pools.begin(), pools.end());
    std::uint64_t pass_pairs = 0;
    for (const scored_pool& p : kept) {
      const std::uint64_t n = p.codes.size();
      if (n >= static_cast<std::uint64_t>(query.ncodes)) pass_pairs += n * (n - 1) / 2;
    }
    if (pairs + pass_pairs > max_front_pairs || nodes >= max_front_nodes || control.stopped()) {
      stop_at(*least);
      break;
    }
    pairs += pass_pairs;
    // "Margin above K = (M, attained)" per pair: identified at tolerance M, and when K is
    // attained, more: identified at M + step settles it for most pairs (then the margin is
    // at least M + step), the exact pairwise margin for the rest. Identification at M is at
    // least the search's own requirement (M is a margin of the first pass's front), so these
    // edges replace query.compatible.
    const rational M = *least->tolerance;
    identification_constraint at(from, durations, with_tolerance(timing, M));
    identification_constraint beyond(from, durations, with_tolerance(timing, M + rational(1, 64)));
    at.prepare(kept);
    if (least->attained) beyond.prepare(kept);
    family_query q = query;
    q.top = 1;
    q.count_ties = false;
    q.clique_budget = max_front_nodes - nodes;
    q.compatible = [&, K = *least](const scored_code& a, const scored_code& b) {
      if (!at.compatible(a, b)) return false;
      if (!K.attained || beyond.compatible(a, b)) return true;
      const code ca = to_code(a.bits, a.length, durations), cb = to_code(b.bits, b.length, durations);
      const auto ab = pairwise_margin(ca, cb, from, timing), ba = pairwise_margin(cb, ca, from, timing);
      return ab && ba && margin_below(K, *ab) && margin_below(K, *ba);
    };
    next = rank_families(kept, q, control);
    nodes += next.nodes;
    if (next.pareto.empty() && next.complete) break;  // no family has a larger margin
    const std::optional<timing_margin> next_least = take(next);
    if (!next.complete) {
      stop_at(*least);
      break;
    }
    least = next_least;
  }
  return front_of(std::move(points), front_axis::margin);
}

}  // namespace beams::search
