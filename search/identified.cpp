// Identification as a search constraint: vertex filter, edges, and a family's W_id.
#include "beams/search/identified.hpp"

#include <fmt/format.h>
#include <tbb/collaborative_call_once.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <iterator>

#include "beams/error.hpp"
#include "beams/identification.hpp"
#include "parallel.hpp"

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

/// The clearing keys' marks (docs/design.md section 5) are built for a pool only when they
/// number at most this many per pair of its codes: more, and they clear few pairs.
constexpr double max_clearing_marks_per_pair = 4.0;

/// Factors up to this many bits are told apart in a bit set (512 bytes), not by sorting.
constexpr int max_marked_factor_bits = 12;

/// k with k * min(t1, t0) > from, the least; 0 above 62 (keys tag k above a k-bit value).
int factor_bits_for(const rational& from, symbol_ticks durations) {
  const ticks shortest = std::min(durations.t1, durations.t0);
  if (from >= rational(62 * shortest)) return 0;
  return static_cast<int>(floor(from / shortest).convert_to<long long>()) + 1;
}

/// Calls visit(key) for the cyclic factor of `bits` bits (1..62) at each position of the
/// code, the key tagged by its length as conflict keys are ((1 << bits) | value).
template <class Visit>
void for_each_cyclic_factor(const scored_code& c, int bits, const Visit& visit) {
  const std::uint64_t mask = (std::uint64_t{1} << bits) - 1, tag = std::uint64_t{1} << bits;
  std::uint64_t window = 0;
  // q = p mod length, kept by a wrap rather than a division per bit (this loop is most of
  // a long pool's conflict keys).
  for (long p = 0, q = 0; p < c.length + bits - 1; ++p, q = q + 1 == c.length ? 0 : q + 1) {
    window = ((window << 1) | ((c.bits >> (c.length - 1 - q)) & 1)) & mask;
    if (p >= bits - 1) visit(tag | window);
  }
}

/// A code's bits read cyclically: bit p, and at each p the zeros from p on and the zeros up
/// to p (0 at a 1). REQUIRES: the code has a 1.
struct cyclic_bits {
  int n;
  std::array<std::uint8_t, max_length> bit{};
  std::array<long, max_length> zeros_from{}, zeros_to{};

  cyclic_bits(std::uint64_t bits, int length) : n(length) {
    int a_one = 0;
    for (int p = 0; p < n; ++p)
      if ((bit[p] = static_cast<std::uint8_t>((bits >> (n - 1 - p)) & 1)) != 0) a_one = p;
    // Each run of zeros is counted from the 1 after (before) it.
    for (int q = 0, p = before(a_one); q < n; ++q, p = before(p))
      zeros_from[p] = bit[p] ? 0 : 1 + zeros_from[after(p)];
    for (int q = 0, p = after(a_one); q < n; ++q, p = after(p))
      zeros_to[p] = bit[p] ? 0 : 1 + zeros_to[before(p)];
  }
  int after(int p) const { return p + 1 == n ? 0 : p + 1; }
  int before(int p) const { return p == 0 ? n - 1 : p - 1; }
};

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
  auto key = [](std::uint64_t value, int bits) { return (std::uint64_t{1} << bits) | value; };
  // Held: the factors of 1..k bits from each position; shown: those of k bits. Each
  // length's distinct factors ascending, lengths ascending: sorted, since the tag bit orders
  // the lengths.
  std::array<std::uint64_t, (std::size_t{1} << max_marked_factor_bits) / 64> seen;
  for (int len = 1; len <= k; ++len) {
    const auto first = static_cast<std::ptrdiff_t>(keys.held.size());
    if (len <= max_marked_factor_bits) {  // marked in a bit set of 2^len, read in order
      const std::size_t words = (std::size_t{1} << len) / 64 + (len < 6);
      std::fill_n(seen.begin(), words, 0);
      for_each_cyclic_factor(c, len, [&](std::uint64_t factor) {
        const std::uint64_t value = factor & ((std::uint64_t{1} << len) - 1);
        seen[value / 64] |= std::uint64_t{1} << (value % 64);
      });
      const std::uint64_t tag = std::uint64_t{1} << len;
      for (std::size_t w = 0; w < words; ++w)
        for (std::uint64_t m = seen[w]; m != 0; m &= m - 1)
          keys.held.push_back(tag | (w * 64 + static_cast<std::uint64_t>(std::countr_zero(m))));
    } else {
      for_each_cyclic_factor(c, len, [&](std::uint64_t factor) { keys.held.push_back(factor); });
      std::sort(keys.held.begin() + first, keys.held.end());
      keys.held.erase(std::unique(keys.held.begin() + first, keys.held.end()), keys.held.end());
    }
    if (len == k) keys.shown.assign(keys.held.begin() + first, keys.held.end());
  }
  // Shown: from each 1 of the code, the shortest factor shorter than k bits that ends with
  // a 1 and that a window wider than `from` can show (docs/design.md section 5): its span,
  // and the gap before (after) it when it starts (ends) a burst there, the burst then seen
  // whole. Under the ideal receiver these and the k-bit factors refuse every pair that is
  // not identified (section 5, "The keys decide").
  const int ones = weight(c.bits);
  if (ones > 0 && ones < n) {
    const cyclic_bits b(c.bits, n);
    // Whole ticks: width > from exactly when width > floor(from). Widths hold fewer than
    // 62 + 128 symbols (the factor and two gaps of at most 64 bits), each at most
    // max_symbol_ticks: no overflow.
    const ticks from_ticks = floor(from_).convert_to<ticks>();
    for (int start = 0; start < n; ++start) {
      if (b.bit[start] == 0) continue;
      const ticks lead = durations_.t0 * b.zeros_to[b.before(start)];
      ticks span = 0;
      std::uint64_t value = 0;
      for (int len = 1, p = start; len < k; ++len, p = b.after(p)) {
        value = (value << 1) | b.bit[p];
        span += b.bit[p] ? durations_.t1 : durations_.t0;
        if (b.bit[p] == 0) continue;  // the window ends in this burst, or in the gap after it
        if (span + lead + durations_.t0 * b.zeros_from[b.after(p)] > from_ticks) {
          keys.shown.push_back(key(value, len));
          break;
        }
      }
    }
  }
  std::sort(keys.shown.begin(), keys.shown.end());
  keys.shown.erase(std::unique(keys.shown.begin(), keys.shown.end()), keys.shown.end());
  return keys;
}

std::optional<std::vector<std::uint64_t>> identification_constraint::clearing_keys(
    const scored_code& c) const {
  if (!timing_.ideal()) return std::nullopt;
  const int n = c.length;
  auto bit = [&](long p) {  // bit p of the periodic extension, any p >= 0
    return static_cast<int>((c.bits >> (n - 1 - p % n)) & 1);
  };
  // The bursts in cyclic order, burst u followed by gap u, in symbols.
  std::vector<long> ones, zeros;
  for (long start = 0; start < n; ++start) {
    if (bit(start) != 1 || bit(start + n - 1) != 0) continue;
    long p = start, b = 0, g = 0;
    while (bit(p) == 1) ++b, ++p;
    while (bit(p) == 0) ++g, ++p;
    ones.push_back(b);
    zeros.push_back(g);
  }
  const std::size_t m = ones.size();
  if (m == 0) return std::nullopt;  // no gap: never identified
  const ticks t1 = durations_.t1, t0 = durations_.t0;
  auto burst = [&](std::size_t u) { return ones[u % m] * t1; };
  auto gap = [&](std::size_t u) { return zeros[u % m] * t0; };
  std::vector<std::uint64_t> keys;
  for (std::size_t s = 0; s < m; ++s) {
    const ticks before = gap(s + m - 1);
    if (before + burst(s) + gap(s) > limit_) return std::nullopt;  // the self term
    // The factor: `lead` ones, then gaps s, s + 1, ... with the bursts between them, until
    // `threshold` allows a failure, then a 1 (the gap is whole). With t + 1 gaps in it,
    // reach_next is R(s, t + 2). A factor of more than 62 bits is no key.
    auto factor = [&](long lead, ticks threshold) -> std::optional<std::uint64_t> {
      std::uint64_t value = 0;
      int bits = 0;
      auto put = [&](long count, int b) {
        for (long q = 0; q < count; ++q) value = (value << 1) | static_cast<std::uint64_t>(b);
        bits += static_cast<int>(count);
        return bits <= 62;
      };
      if (!put(lead, 1)) return std::nullopt;
      ticks reach_next = burst(s) + gap(s);  // R(s, 1)
      for (std::size_t t = 0;; ++t) {        // the factor holds gaps s..s+t
        if (t > 0 && !put(ones[(s + t) % m], 1)) return std::nullopt;
        if (!put(zeros[(s + t) % m], 0)) return std::nullopt;
        reach_next += burst(s + t + 1) + gap(s + t + 1);  // R(s, t + 2)
        if (reach_next > threshold) break;                // M >= t + 1 gaps may fail
      }
      if (!put(1, 1)) return std::nullopt;
      return (std::uint64_t{1} << bits) | value;
    };
    // A: alignments whose burst of the other code is at least burst s (entry -before):
    // one fails only if its match M has before + R(s, M + 1) > limit. B: the others (entry
    // >= t1): only if R(s, M + 1) - t1 > limit.
    const auto a = factor(ones[s], limit_ - before);
    const auto b = factor(1, limit_ + t1);
    if (!a || !b) return std::nullopt;
    keys.push_back(*a);
    keys.push_back(*b);
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return keys;
}

rational identification_constraint::resolution() const {
  return timing_.fits() ? rational(1, timing_.scale()) : rational(0);
}

bool identification_constraint::admits(std::uint64_t bits, int length) const {
  // A code alone shows a gap in every window or not, whatever the timing: W_id(i | {i}) is
  // the widest gap, burst and gap in a row (identification.hpp's
  // self_identification_window), read here from the bits.
  const int ones = weight(bits);
  if (ones == 0 || ones == length) return false;  // no gap (or no burst): never identified
  const cyclic_bits b(bits, length);
  ticks widest = 0;
  for (int start = 0; start < length; ++start) {
    if (b.bit[start] == 0 || b.bit[b.before(start)] == 1) continue;  // a burst's first bit
    long burst = 0;
    int p = start;
    while (b.bit[p] == 1) ++burst, p = b.after(p);
    // Below 3 runs of at most 64 symbols of max_symbol_ticks each: no overflow.
    widest = std::max(widest, durations_.t0 * (b.zeros_to[b.before(start)] + b.zeros_from[p]) +
                                  durations_.t1 * burst);
  }
  return rational(widest) <= from_;
}

struct identification_constraint::lazy_profiles {
  tbb::collaborative_once_flag once;
  std::vector<burst_profile> of;
};

void identification_constraint::prepare(std::span<const scored_pool> pools) {
  for (const scored_pool& pool : pools) {
    if (pool.codes.empty()) continue;
    ranges_.push_back({pool.codes.data(), pool.codes.size(), keys_.size(),
                       std::make_shared<lazy_profiles>(), {}});
    for (const scored_code& c : pool.codes) keys_.emplace_back(c.length, c.bits);
  }
  // By address, for the binary search of place_of (the graph asks n^2 times).
  std::sort(ranges_.begin(), ranges_.end(), [](const prepared_range& a, const prepared_range& b) {
    return reinterpret_cast<std::uintptr_t>(a.first) < reinterpret_cast<std::uintptr_t>(b.first);
  });
}

const burst_profile& identification_constraint::profile_at(const prepared_place& at) const {
  const prepared_range& r = *at.range;
  lazy_profiles& lazy = *r.profiles;
  // Collaborative: the threads that ask meanwhile help build the profiles instead of
  // waiting. Built aside and moved in whole, so a throw leaves them unbuilt.
  tbb::collaborative_call_once(lazy.once, [&] {
    std::vector<std::optional<burst_profile>> made(r.size);
    tbb::parallel_for(std::size_t{0}, r.size,
                      [&](std::size_t k) { made[k].emplace(profile_of(r.first[k])); });
    std::vector<burst_profile> of;
    of.reserve(r.size);
    for (std::optional<burst_profile>& p : made) of.push_back(std::move(*p));
    lazy.of = std::move(of);
  });
  return lazy.of[at.index];
}

std::size_t identification_constraint::profiled_codes() const {
  std::size_t n = 0;
  for (const prepared_range& r : ranges_) n += r.profiles->of.size();
  return n;
}

burst_profile identification_constraint::profile_of(const scored_code& c) const {
  return burst_profile(to_code(c.bits, c.length, durations_));
}

std::optional<identification_constraint::prepared_place> identification_constraint::place_of(
    const scored_code& c) const {
  const auto at = reinterpret_cast<std::uintptr_t>(&c);
  // The last range starting at or before the code (a stale range of a freed pool that
  // overlaps a live one costs at most a fresh profile: the key check below).
  auto after = std::upper_bound(ranges_.begin(), ranges_.end(), at,
                                [](std::uintptr_t a, const prepared_range& r) {
                                  return a < reinterpret_cast<std::uintptr_t>(r.first);
                                });
  if (after == ranges_.begin()) return std::nullopt;
  const prepared_range& r = *std::prev(after);
  const auto first = reinterpret_cast<std::uintptr_t>(r.first);
  if (at >= first + r.size * sizeof(scored_code)) return std::nullopt;
  const std::size_t index = (at - first) / sizeof(scored_code);
  // A pool moved or freed since prepare() fails this check: then it is profiled anew.
  const auto& key = keys_[r.offset + index];
  if (key.first != c.length || key.second != c.bits) return std::nullopt;
  return prepared_place{&r, index};
}

bool identification_constraint::cleared_at(const std::optional<prepared_place>& a,
                                           const std::optional<prepared_place>& b) {
  if (!a || !b || a->range != b->range || a->range->risky.empty()) return false;
  const std::size_t words = (a->range->size + 63) / 64;
  const std::uint64_t w = a->range->risky[a->index * words + b->index / 64];
  return ((w >> (b->index % 64)) & 1) == 0;
}

bool identification_constraint::cleared(const scored_code& a, const scored_code& b) const {
  return cleared_at(place_of(a), place_of(b));
}

void identification_constraint::build_clearing(const run_control& control) {
  // Stopped, a range keeps no certificate (risky stays empty): every pair is tested.
  for (prepared_range& r : ranges_) {
    const std::size_t n = r.size;
    if (control.stopped()) return;
    if (n < 2 || n > max_clique_vertices) continue;
    const double budget = max_clearing_marks_per_pair * static_cast<double>(n) *
                          static_cast<double>(n);
    // Each code's clearing keys; a code without keys has every pair of its own tested.
    std::vector<std::optional<std::vector<std::uint64_t>>> keys(n);
    tbb::parallel_for(std::size_t{0}, n, [&](std::size_t x) {
      if (!control.stopped()) keys[x] = clearing_keys(r.first[x]);
    });
    if (control.stopped()) return;
    // The distinct keys (sorted), each code's keys as indices into them, each key's owners.
    std::vector<std::uint64_t> every;
    for (const auto& k : keys)
      if (k) every.insert(every.end(), k->begin(), k->end());
    const std::vector<std::uint64_t> all = beams::detail::sorted_distinct(std::move(every));
    auto index_of = [&](std::uint64_t key) {
      return static_cast<std::uint32_t>(std::lower_bound(all.begin(), all.end(), key) -
                                        all.begin());
    };
    std::vector<std::vector<std::uint32_t>> owned(n), owners(all.size()), holders(all.size());
    std::vector<std::uint32_t> uncleared;
    for (std::size_t x = 0; x < n; ++x) {
      if (!keys[x]) {
        uncleared.push_back(static_cast<std::uint32_t>(x));
        continue;
      }
      for (std::uint64_t key : *keys[x]) {
        owned[x].push_back(index_of(key));
        owners[owned[x].back()].push_back(static_cast<std::uint32_t>(x));
      }
    }
    // The marks below set one bit per (owner, holder) of each key, both ways. Where that is
    // more than a few per pair the keys clear few pairs and cost more than they save; a
    // code holds its own keys, so the owners alone bound the count from below.
    auto marks = [&](const std::vector<std::vector<std::uint32_t>>& held_by) {
      double m = 2.0 * static_cast<double>(uncleared.size()) * static_cast<double>(n);
      for (std::size_t k = 0; k < all.size(); ++k)
        m += 2.0 * static_cast<double>(owners[k].size()) * static_cast<double>(held_by[k].size());
      return m;
    };
    if (marks(owners) > budget) continue;
    // Which keys are cyclic factors of each code: every factor of each key length, looked up.
    std::vector<int> lengths;
    for (std::uint64_t key : all)
      if (const int len = 63 - std::countl_zero(key); lengths.empty() || lengths.back() != len)
        lengths.push_back(len);
    std::vector<std::vector<std::uint32_t>> contained(n);
    tbb::parallel_for(std::size_t{0}, n, [&](std::size_t y) {
      if (control.stopped()) return;
      for (const int f : lengths)
        for_each_cyclic_factor(r.first[y], f, [&](std::uint64_t factor) {
          const std::uint32_t k = index_of(factor);
          if (k < all.size() && all[k] == factor) contained[y].push_back(k);
        });
      std::sort(contained[y].begin(), contained[y].end());
      contained[y].erase(std::unique(contained[y].begin(), contained[y].end()),
                         contained[y].end());
    });
    if (control.stopped()) return;
    for (std::size_t y = 0; y < n; ++y)
      for (const std::uint32_t k : contained[y]) holders[k].push_back(static_cast<std::uint32_t>(y));
    if (marks(holders) > budget) continue;
    // Row x: the codes that hold a key of x, own a key x holds, or have no keys.
    const std::size_t words = (n + 63) / 64;
    r.risky.assign(n * words, 0);
    tbb::parallel_for(std::size_t{0}, n, [&](std::size_t x) {
      std::uint64_t* row = r.risky.data() + x * words;
      auto mark = [&](std::size_t y) { row[y / 64] |= std::uint64_t{1} << (y % 64); };
      if (!keys[x]) {
        for (std::size_t y = 0; y < n; ++y) mark(y);
        return;
      }
      for (const std::uint32_t y : uncleared) mark(y);
      for (const std::uint32_t k : owned[x])
        for (const std::uint32_t y : holders[k]) mark(y);
      for (const std::uint32_t k : contained[x])
        for (const std::uint32_t y : owners[k]) mark(y);
    });
  }
}

bool identification_constraint::compatible(const scored_code& a, const scored_code& b) const {
  const std::optional<prepared_place> at_a = place_of(a), at_b = place_of(b);
  if (cleared_at(at_a, at_b)) return true;
  auto profile = [&](const std::optional<prepared_place>& at) -> const burst_profile* {
    return at ? &profile_at(*at) : nullptr;
  };
  const burst_profile* pa = profile(at_a);
  const burst_profile* pb = profile(at_b);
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

std::vector<char> identification_constraint::admitted_codes(const scored_pool& pool,
                                                           const run_control& control) const {
  std::vector<char> admitted(pool.codes.size(), 0);
  beams::detail::with_worker_limit(control, [&] {
    tbb::parallel_for(std::size_t{0}, pool.codes.size(), [&](std::size_t k) {
      admitted[k] = !control.stopped() && admits(pool.codes[k].bits, pool.codes[k].length);
    });
  });
  return admitted;
}

scored_pool identification_constraint::admitted_pool(const scored_pool& pool,
                                                     const run_control& control) const {
  const std::vector<char> admitted = admitted_codes(pool, control);
  scored_pool out{pool.length, {}, pool.filtered_out};
  out.codes.reserve(static_cast<std::size_t>(std::count(admitted.begin(), admitted.end(), 1)));
  for (std::size_t k = 0; k < pool.codes.size(); ++k)
    if (admitted[k]) out.codes.push_back(pool.codes[k]);
  return out;
}

void identification_constraint::restrict(std::vector<scored_pool>& pools, family_query& query,
                                         const run_control& control) {
  // Stopped part way, a code not yet checked is dropped: what is kept stays admitted.
  for (scored_pool& p : pools) {
    const std::vector<char> admitted = admitted_codes(p, control);
    std::size_t kept = 0;
    for (std::size_t k = 0; k < p.codes.size(); ++k)
      if (admitted[k]) p.codes[kept++] = std::move(p.codes[k]);
    p.codes.resize(kept);
  }
  constrain(pools, query, control);
}

void identification_constraint::constrain(std::span<const scored_pool> pools,
                                          family_query& query, const run_control& control) {
  // Identified lengths past the default ones wait for the others' ranks (max_default_vertices).
  query.full_graph_vertices = std::min(query.full_graph_vertices, max_default_vertices);
  prepare(pools);
  if (conflict_keys_on_ && timing_.ideal())
    beams::detail::with_worker_limit(control, [&] { build_clearing(control); });
  // Under the ideal receiver the keys decide identification: a pair they leave needs only
  // the outer constraint (its own rest where its keys decide part of it).
  const bool keys_decide = conflict_keys_on_ && factor_bits_ > 0 && timing_.ideal();
  auto outer_rest = query.compatible_unrefused ? query.compatible_unrefused : query.compatible;
  query.compatible_unrefused = nullptr;
  if (keys_decide)
    query.compatible_unrefused = [outer = std::move(outer_rest)](const scored_code& a,
                                                                  const scored_code& b) {
      return !outer || outer(a, b);
    };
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

void set_timing_margins(const std::vector<family*>& families, symbol_ticks durations,
                        const rational& from, const timing_model& timing,
                        const run_control& control) {
  using code_key = std::pair<int, std::uint64_t>;  // (length, bits)
  std::vector<code_key> distinct;
  for (const family* f : families)
    for (const scored_code& c : f->codes) distinct.emplace_back(c.length, c.bits);
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  auto index_of = [&](const scored_code& c) {
    return static_cast<std::uint32_t>(
        std::lower_bound(distinct.begin(), distinct.end(), code_key(c.length, c.bits)) -
        distinct.begin());
  };
  std::vector<std::vector<std::uint32_t>> members(families.size());
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;  // ordered, distinct
  for (std::size_t f = 0; f < families.size(); ++f) {
    for (const scored_code& c : families[f]->codes) members[f].push_back(index_of(c));
    for (std::uint32_t a : members[f])
      for (std::uint32_t b : members[f])
        if (a != b) pairs.emplace_back(a, b);
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  std::vector<burst_profile> profiles;
  for (const auto& [length, bits] : distinct)
    profiles.emplace_back(to_code(bits, length, durations));
  std::vector<std::optional<timing_margin>> margins(pairs.size());
  beams::detail::with_worker_limit(control, [&] {
    tbb::parallel_for(std::size_t{0}, pairs.size(), [&](std::size_t k) {
      margins[k] = pairwise_margin(profiles[pairs[k].first], profiles[pairs[k].second], from,
                                   timing);
    });
  });
  for (std::size_t f = 0; f < families.size(); ++f) {
    const std::vector<std::uint32_t>& m = members[f];
    families[f]->margin =
        least_margin(codes_of(*families[f], durations), from, [&](std::size_t i, std::size_t j) {
          const auto at = std::lower_bound(pairs.begin(), pairs.end(), std::pair(m[i], m[j]));
          return margins[static_cast<std::size_t>(at - pairs.begin())];
        });
  }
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
                                         rational& explored_to, bool conflict_keys) {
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
    constraint.use_conflict_keys(conflict_keys);
    // The pass's pools, each code admitted once, and their pairs before any is prepared: a
    // pass over the budget costs only the admission.
    std::vector<scored_pool> kept;
    std::uint64_t pass_pairs = 0;
    for (const scored_pool& p : pools) {
      kept.push_back(constraint.admitted_pool(p, control));
      const std::uint64_t n = kept.back().codes.size();
      if (n >= static_cast<std::uint64_t>(query.ncodes)) pass_pairs += n * (n - 1) / 2;
    }
    if (control.stopped()) {  // a count may lack codes it did not check
      complete = false;
      explored_to = threshold + step;
      break;
    }
    if (pass_pairs == 0) break;  // no family has W_id <= threshold: the front is complete
    if (pairs + pass_pairs > max_front_pairs || nodes >= max_front_nodes) {
      complete = false;
      explored_to = threshold + step;
      break;
    }
    pairs += pass_pairs;
    family_query q = query;
    q.top = 1;
    q.count_ties = false;
    q.clique_budget = max_front_nodes - nodes;
    constraint.constrain(kept, q, control);
    if (control.stopped()) {  // no pass is ranked after a stop
      complete = false;
      explored_to = threshold + step;
      break;
    }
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
    std::vector<family> taken = pass.pareto;
    std::vector<family*> pointers;
    for (family& g : taken) {
      g.identification_window = family_identification_window(g, durations, timing);
      pointers.push_back(&g);
    }
    set_timing_margins(pointers, durations, from, timing, control);
    for (family& g : taken) {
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
    std::uint64_t pass_pairs = 0;
    for (const scored_pool& p : pools) {
      const std::uint64_t n = p.codes.size();
      if (n >= static_cast<std::uint64_t>(query.ncodes)) pass_pairs += n * (n - 1) / 2;
    }
    if (pairs + pass_pairs > max_front_pairs || nodes >= max_front_nodes || control.stopped()) {
      stop_at(*least);
      break;
    }
    pairs += pass_pairs;
    std::vector<scored_pool> kept(pools.begin(), pools.end());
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
    q.compatible_unrefused = nullptr;  // the keys certify refusals only: ask every margin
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
