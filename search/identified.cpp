// Identification as a search constraint: vertex filter, edges, and a family's W_id.
#include "beams/search/identified.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "beams/error.hpp"
#include "beams/identification.hpp"

namespace beams::search {

namespace {

ticks limit_of(const rational& from) {
  if (from < 0)
    throw input_error(fmt::format("invalid {} {}: a window width is >= 0 ticks",
                                  param("identify_from"), to_string(from)));
  if (from >= rational(max_period_ticks)) return max_period_ticks;
  return floor(from).convert_to<ticks>();
}

}  // namespace

identification_constraint::identification_constraint(const rational& from,
                                                     symbol_ticks durations)
    : from_(from), limit_(limit_of(from)), durations_(durations) {}

bool identification_constraint::admits(std::uint64_t bits, int length) const {
  const std::optional<ticks> w = self_identification_window(to_code(bits, length, durations_));
  return w && *w <= limit_;
}

void identification_constraint::prepare(std::span<const scored_pool> pools) {
  for (const scored_pool& pool : pools)
    for (const scored_code& c : pool.codes)
      if (!prepared_.contains({c.length, c.bits}))
        prepared_.emplace(std::pair{c.length, c.bits}, prepare_code(c));
}

namespace {

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  // splitmix64 of the running value: equal stretches hash equal, which is all the test needs
  // (a collision only sends a pair to the exact computation).
  std::uint64_t z = h ^ (v + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2));
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace

identification_constraint::prepared identification_constraint::prepare_code(
    const scored_code& c) const {
  prepared p{burst_profile(to_code(c.bits, c.length, durations_)), 0, {}};
  const burst_profile& s = p.profile;
  const std::size_t n = s.size();
  if (!s.has_gap()) return p;
  // The stretch from gap k: G_k, B_(k+1), G_(k+1), ..., B_(k+m), G_(k+m) (indices mod n).
  for (std::size_t k = 0; k < n; ++k) {
    std::uint64_t h = mix(0, static_cast<std::uint64_t>(s.gap[k]));
    for (int m = 1; m <= max_stretch; ++m) {
      const std::size_t at = (k + static_cast<std::size_t>(m)) % n;
      h = mix(mix(h, static_cast<std::uint64_t>(s.burst[at])),
              static_cast<std::uint64_t>(s.gap[at]));
      p.stretches[static_cast<std::size_t>(m)].push_back(h);
    }
  }
  for (auto& list : p.stretches) std::sort(list.begin(), list.end());
  // A window starting in G_(k-1) or B_k shows the stretch from gap k with m exact bursts
  // when it reaches past the start of B_(k+m+1): the start of G_(k-1) plus
  // D_k(m) = G_(k-1) + B_k + G_k + sum_(t=1..m) (B_(k+t) + G_(k+t)) < limit suffices.
  int shown = max_stretch;
  for (std::size_t k = 0; k < n && shown > 0; ++k) {
    ticks reach = s.gap[(k + n - 1) % n] + s.burst[k] + s.gap[k];
    int m = 0;
    while (m < shown) {
      const std::size_t at = (k + static_cast<std::size_t>(m) + 1) % n;
      reach += s.burst[at] + s.gap[at];  // at most 7 * 2 runs of <= max_period_ticks: no overflow
      if (reach >= limit_) break;
      ++m;
    }
    shown = std::min(shown, m);
  }
  p.shown = shown;
  return p;
}

const identification_constraint::prepared* identification_constraint::prepared_of(
    const scored_code& c) const {
  const auto it = prepared_.find({c.length, c.bits});
  return it == prepared_.end() ? nullptr : &it->second;
}

bool identification_constraint::identified(const prepared& a, const prepared& b) const {
  if (a.shown > 0) {
    const auto& mine = a.stretches[static_cast<std::size_t>(a.shown)];
    const auto& theirs = b.stretches[static_cast<std::size_t>(a.shown)];
    std::size_t x = 0, y = 0;
    bool shared = false;
    while (x < mine.size() && y < theirs.size() && !shared) {
      if (mine[x] == theirs[y])
        shared = true;
      else if (mine[x] < theirs[y])
        ++x;
      else
        ++y;
    }
    if (!shared) return true;
  }
  return identified_within(a.profile, b.profile, limit_);
}

bool identification_constraint::compatible(const scored_code& a, const scored_code& b) const {
  const prepared* pa = prepared_of(a);
  const prepared* pb = prepared_of(b);
  if (pa && pb) return identified(*pa, *pb) && identified(*pb, *pa);
  const prepared fa = prepare_code(a), fb = prepare_code(b);
  return identified(fa, fb) && identified(fb, fa);
}

void identification_constraint::restrict(std::vector<scored_pool>& pools, family_query& query) {
  for (scored_pool& p : pools)
    std::erase_if(p.codes, [&](const scored_code& c) { return !admits(c.bits, c.length); });
  prepare(pools);
  query.compatible = [this, outer = query.compatible](const scored_code& a, const scored_code& b) {
    return compatible(a, b) && (!outer || outer(a, b));
  };
}

std::optional<ticks> family_identification_window(const family& f, symbol_ticks durations) {
  std::vector<code> codes;
  for (const scored_code& c : f.codes) codes.push_back(to_code(c.bits, c.length, durations));
  // The core definition; with whole-tick runs W_id is an integer.
  const std::optional<rational> w = beams::family_identification_window(codes);
  if (!w) return std::nullopt;
  return numerator(*w).convert_to<ticks>();
}

namespace {

/// W_id as a score: a family never identified is above every width.
bool w_id_leq(const std::optional<ticks>& a, const std::optional<ticks>& b) {
  return !b || (a && *a <= *b);
}

/// Keeps the points no other point dominates in (worst, mean, W_id); of equal points, the
/// first in (worst, mean, W_id, length, candidate order). Sorted by worst, then mean.
std::vector<family> front_of(std::vector<family> points) {
  auto key_less = [](const family& a, const family& b) {
    if (a.worst != b.worst) return a.worst < b.worst;
    if (a.mean != b.mean) return a.mean < b.mean;
    if (a.identification_window != b.identification_window)
      return w_id_leq(a.identification_window, b.identification_window);
    return a.length < b.length;
  };
  std::stable_sort(points.begin(), points.end(), key_less);
  std::vector<family> front;
  for (family& p : points) {
    bool dominated = false;
    // Every kept q is before p: q.worst <= p.worst, and q.mean <= p.mean when worsts tie.
    for (const family& q : front)
      dominated = dominated || (q.mean <= p.mean && q.worst <= p.worst &&
                                w_id_leq(q.identification_window, p.identification_window));
    if (dominated) continue;
    p.ties = 1;  // the front's classes are (worst, mean, W_id): not counted
    p.ties_exact = false;
    front.push_back(std::move(p));
  }
  return front;
}

}  // namespace

std::vector<family> identification_front(std::span<const scored_pool> pools,
                                         const family_query& query, symbol_ticks durations,
                                         const family_ranking& first, const run_control& control,
                                         bool& complete, ticks& explored_to) {
  complete = true;
  explored_to = 0;
  std::vector<family> points;
  const family_ranking* pass = &first;
  family_ranking next;
  std::uint64_t pairs = 0, nodes = 0;
  while (true) {
    std::optional<ticks> widest = 0;  // M: the largest W_id on this pass's front
    for (const family& f : pass->pareto) {
      family g = f;
      g.identification_window = family_identification_window(g, durations);
      if (widest && !w_id_leq(g.identification_window, widest)) widest = g.identification_window;
      points.push_back(std::move(g));
    }
    if (pass->pareto.empty() || !pass->complete) {
      complete = complete && pass->complete;
      break;
    }
    const ticks threshold = widest ? *widest - 1 : max_period_ticks;
    if (threshold < 0) break;
    identification_constraint constraint(threshold, durations);
    std::vector<scored_pool> kept(pools.begin(), pools.end());
    family_query q = query;
    q.top = 1;
    q.count_ties = false;
    q.clique_budget = max_front_nodes - nodes;
    constraint.restrict(kept, q);
    std::uint64_t pass_pairs = 0;
    for (const scored_pool& p : kept) {
      const std::uint64_t n = p.codes.size();
      if (n >= static_cast<std::uint64_t>(query.ncodes)) pass_pairs += n * (n - 1) / 2;
    }
    if (pass_pairs == 0) break;  // no family has W_id <= threshold: the front is complete
    if (pairs + pass_pairs > max_front_pairs || nodes >= max_front_nodes || control.stopped()) {
      complete = false;
      explored_to = threshold + 1;
      break;
    }
    pairs += pass_pairs;
    next = rank_families(kept, q, control);
    nodes += next.nodes;
    if (!next.complete) explored_to = threshold + 1;
    pass = &next;
  }
  return front_of(std::move(points));
}

}  // namespace beams::search
