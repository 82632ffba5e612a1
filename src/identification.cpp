// Identification (docs/design.md section 4): the observation predicate, P_id and sigma^2_id by
// shift enumeration, their exact curves in W, and the identification windows W_id.
//
// A code is read as its cyclic burst/gap sequence B_0, G_0, B_1, G_1, ... (burst k followed
// by gap k). A window shows b_1, g_1, ..., b_n, where b_1 and b_n are lower bounds. The one
// predicate is `consistent` (and `decode` over a family, built on it); P_id and sigma^2_id
// apply it at the midpoint of every phase piece of analysis.cpp's shift enumeration, with
// extra cuts where b_1 or b_n crosses end_limit of a burst length of the family, so that
// the verdict is constant on every piece.
//
// W_id(i | {i, j}) is computed without any window at all. Start the window at the beginning
// of burst s of i (or in the gap before it, or inside it, leaving b_1 = x of it). An
// alignment of that burst with burst k of j survives while the window end sees matching
// gaps and bursts; its "match length" M(s, k) (gaps matched from the start, with the bursts
// between them) follows the chain (s, k) -> (s + 1, k + 1) on the m_i m_j pairs of
// positions, and is infinite when the chain cycles: then no window ever identifies i. A
// finite alignment dies when the end runs past burst s + M of i by more than
// end_limit(B^j_(k+M)), or when the end reaches burst s + M + 1. It is in play only when
// x <= end_limit(B^j_k). The least identifying width for a start is the latest death
// among the alignments in play (and never before the end reaches burst s + 1: a gap must
// be seen), minus the start. An alignment asks the most of the earliest start where it is in
// play (its entry: the start of the gap before burst s, or the offset inside burst s where
// b_1 falls to end_limit(B^j_k)), so W_id is the largest death - entry over all (s, k),
// with the self term: a maximum, no sorting. Asked only whether W_id <= a limit, a match need
// not be followed past the limit (identified_within): no table at all.
// W_id(i | F) = max over j of W_id(i | {i, j}) because i is identified within F exactly
// when it is identified against every j on its own.
#include "beams/identification.hpp"
#include "beams/identification_size.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "beams/curve.hpp"
#include "beams/error.hpp"
#include "shift_enumeration.hpp"

namespace beams {

burst_profile::burst_profile(const code& c) {
  burst_profile& s = *this;
  s.period = c.period();
  const auto& runs = c.runs();
  if (runs.size() == 1) {
    s.burst.push_back(runs.front().duration);
    s.start.push_back(c.origin());
    return;
  }
  // Begin at the first ON run.
  std::size_t first = runs.front().on ? 0 : 1;
  ticks t = c.origin() + (first == 1 ? runs.front().duration : 0);
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const run& r = runs[(first + k) % runs.size()];
    if (r.on) {
      s.burst.push_back(r.duration);
      s.start.push_back(t);
    } else {
      s.gap.push_back(r.duration);
    }
    t += r.duration;
  }
  assert(s.burst.size() == s.gap.size());
}

namespace {

/// Decoding's terms (the receiver's side): measured durations against a code's true ones.
struct measured_terms {
  const timing_model& model;
  bool first(const rational& b, ticks burst) const { return model.end_burst_fits(b, burst); }
  bool gap(const rational& g, ticks gap) const { return model.gap_matches(g, gap); }
  bool burst(const rational& b, ticks burst) const { return model.burst_matches(b, burst); }
};

/// Identification's terms (the designer's side): true durations, and whether some measurement
/// of them could be decoded as the code's (timing_model::confusable, end_limit).
struct true_terms {
  const timing_model& model;
  bool first(const rational& b, ticks burst) const { return b <= model.end_limit(burst); }
  bool gap(const rational& g, ticks gap) const { return model.confusable(g, gap); }
  bool burst(const rational& b, ticks burst) const { return model.confusable(b, burst); }
};

/// The predicate of the header's `consistent`, on a precomputed sequence, with the terms of
/// one side: some cyclic alignment k fits the first burst, every gap, every interior burst and
/// the last burst.
template <class Terms>
bool consistent_with(const burst_profile& j, const observed_durations& o, const Terms& terms) {
  const std::size_t n = o.bursts.size();
  if (n == 0) return false;
  if (!j.has_gap()) return n == 1;  // always ON: one endless burst
  const std::size_t m = j.size();
  for (std::size_t k = 0; k < m; ++k) {
    if (!terms.first(o.bursts.front(), j.burst[k])) continue;
    bool ok = true;
    for (std::size_t t = 0; t + 1 < n && ok; ++t) {
      ok = terms.gap(o.gaps[t], j.gap[(k + t) % m]);
      const ticks next = j.burst[(k + t + 1) % m];
      if (ok) ok = t + 2 < n ? terms.burst(o.bursts[t + 1], next) : terms.first(o.bursts.back(), next);
    }
    if (ok) return true;
  }
  return false;
}

template <class Terms>
decoding decode_with(const std::vector<burst_profile>& family, const observed_durations& o,
                     const Terms& terms) {
  decoding d;
  for (std::size_t j = 0; j < family.size(); ++j)
    if (consistent_with(family[j], o, terms)) d.consistent.push_back(j);
  if (o.bursts.size() >= 2 && d.consistent.size() == 1) d.identified = d.consistent.front();
  return d;
}

void check_observation(const observed_durations& o) {
  if (!(o.bursts.empty() && o.gaps.empty()) && o.gaps.size() + 1 != o.bursts.size())
    throw input_error(
        fmt::format("invalid observation: {} bursts need {} gaps between them, not {}",
                    o.bursts.size(), o.bursts.size() - 1, o.gaps.size()));
  for (const rational& b : o.bursts)
    if (b <= 0) throw input_error(fmt::format("invalid observation: burst {} <= 0", to_string(b)));
  for (const rational& g : o.gaps)
    if (g <= 0) throw input_error(fmt::format("invalid observation: gap {} <= 0", to_string(g)));
}

// ---- W_id(i | {i, j}) -------------------------------------------------------------------

/// Identification's terms on whole-tick durations in the arithmetic of `value`: exact
/// rationals (any timing model) or 64-bit integers in units of 1/scale ticks (scaled_timing,
/// and plain ticks for the ideal receiver). `unit` converts a position or duration in ticks,
/// `same` says whether two true durations are confusable, `limit` is end_limit(B).
struct rational_terms {
  using value = rational;
  const timing_model& model;
  rational unit(ticks t) const { return rational(t); }
  bool same(ticks a, ticks b) const { return model.confusable(a, b); }
  rational limit(ticks burst) const { return model.end_limit(burst); }
};

struct scaled_terms {
  using value = ticks;
  const scaled_timing& timing;
  ticks unit(ticks t) const { return t * timing.scale(); }
  bool same(ticks a, ticks b) const { return timing.confusable(a, b); }
  ticks limit(ticks burst) const { return timing.end_limit(burst); }
};

struct exact_terms {
  using value = ticks;
  ticks unit(ticks t) const { return t; }
  bool same(ticks a, ticks b) const { return a == b; }
  ticks limit(ticks burst) const { return burst; }
};

/// When alignment (s, k) is dead: the window end position (from the start of burst s of i)
/// past which it no longer fits, once its match ends at burst s + M of i and k + M of j,
/// `reach` = R(s, M) and `next_reach` = R(s, M + 1). The end runs past burst s + M by more
/// than end_limit(B^j_(k+M)), or reaches burst s + M + 1 (burst s + M is then exact).
template <class T>
T death_of(const T& burst_i, const T& limit_j, const T& reach, const T& next_reach) {
  return burst_i > limit_j ? T(reach + limit_j) : next_reach;
}

/// The least start offset (from the start of burst s of i; the window may start in the gap
/// `before` it) at which alignment (s, k) is in play: b_1 <= end_limit(B^j_k). A start at
/// offset x needs the end past the death, so over the starts in play the alignment asks for
/// a width of death - entry, attained at its entry.
template <class T>
T entry_of(const T& burst_s, const T& limit_k, const T& before) {
  const T u = burst_s - limit_k;
  return u > 0 ? u : T(-before);
}

/// Calls visit(w) for every term of W_id(i | {i, j}) in the units of `terms` (see
/// rational_terms), in an order that depends only on the codes: the self terms, then death -
/// entry of every alignment (s, k). False, before any alignment term, when some match is
/// infinite or i has no gap (no width identifies i).
template <class Terms, class Visit>
bool visit_pairwise_terms(const burst_profile& si, const burst_profile& sj, const Terms& terms,
                          const Visit& visit) {
  using T = typename Terms::value;
  if (!si.has_gap()) return false;
  const std::size_t mi = si.size();
  // R(s, t): from the start of burst s to the start of burst s + t of i.
  auto reach = [&](std::size_t s, std::size_t t) -> T {
    const std::size_t e = s + t;
    const ticks copies = static_cast<ticks>(e / mi);
    return terms.unit(si.start[e % mi] - si.start[s]) + T(copies) * terms.unit(si.period);
  };
  // The self term: every window must show a gap.
  for (std::size_t s = 0; s < mi; ++s) visit(T(terms.unit(si.gap[(s + mi - 1) % mi]) + reach(s, 1)));
  if (!sj.has_gap()) return true;  // j never shows a gap: only the self term
  const std::size_t mj = sj.size();

  // Match lengths M(s, k); -1: infinite.
  constexpr std::int64_t unknown = -2, on_path = -3, infinite = -1;
  thread_local std::vector<std::int64_t> match;
  thread_local std::vector<std::size_t> path;
  match.assign(mi * mj, unknown);
  auto index = [&](std::size_t s, std::size_t k) { return (s % mi) * mj + (k % mj); };
  for (std::size_t s0 = 0; s0 < mi; ++s0) {
    for (std::size_t k0 = 0; k0 < mj; ++k0) {
      if (match[index(s0, k0)] != unknown) continue;
      path.clear();
      std::size_t s = s0, k = k0;
      std::int64_t tail;  // M of the state after the path, or a terminal value
      while (true) {
        const std::size_t at = index(s, k);
        if (match[at] == on_path) {
          tail = infinite;
          break;
        }
        if (match[at] != unknown) {
          tail = match[at];
          break;
        }
        if (!terms.same(sj.gap[k % mj], si.gap[s % mi])) {
          match[at] = 0;
          tail = 0;
          break;
        }
        if (!terms.same(sj.burst[(k + 1) % mj], si.burst[(s + 1) % mi])) {
          match[at] = 1;
          tail = 1;
          break;
        }
        match[at] = on_path;
        path.push_back(at);
        s = (s + 1) % mi;
        k = (k + 1) % mj;
      }
      for (auto it = path.rbegin(); it != path.rend(); ++it) {
        tail = tail == infinite ? infinite : tail + 1;
        match[*it] = tail;
      }
    }
  }
  for (std::int64_t m : match)
    if (m == infinite) return false;

  // The least identifying width for a start in the gap before burst s or inside it is the
  // largest death - entry over the alignments of s (and the self term).
  for (std::size_t s = 0; s < mi; ++s) {
    const T before = terms.unit(si.gap[(s + mi - 1) % mi]);
    for (std::size_t k = 0; k < mj; ++k) {
      const std::size_t matched = static_cast<std::size_t>(match[index(s, k)]);
      const T death = death_of(terms.unit(si.burst[(s + matched) % mi]),
                               terms.limit(sj.burst[(k + matched) % mj]), reach(s, matched),
                               reach(s, matched + 1));
      visit(T(death - entry_of(terms.unit(si.burst[s]), terms.limit(sj.burst[k]), before)));
    }
  }
  return true;
}

/// W_id(i | {i, j}) in the units of `terms`: the largest of its terms.
template <class Terms>
std::optional<typename Terms::value> pairwise_window(const burst_profile& si,
                                                     const burst_profile& sj,
                                                     const Terms& terms) {
  using T = typename Terms::value;
  T result = T(0);
  if (!visit_pairwise_terms(si, sj, terms, [&](const T& w) { result = std::max(result, w); }))
    return std::nullopt;
  return result;
}

/// Whether the scaled integers of `timing` hold every position pairwise_window forms for
/// i against j (a few periods of i per alignment, m_j alignments deep at most).
bool scaled_fits(const scaled_timing& timing, const burst_profile& si, const burst_profile& sj) {
  if (!timing.fits()) return false;
  const int128 span = int128(si.period) * (int128(sj.size()) + 2) * timing.scale();
  return span < (int128(1) << 61);
}

/// W_id(i | {i, j}) under `timing`, exactly, in ticks: integers where they hold it.
std::optional<rational> pairwise_window_of(const burst_profile& si, const burst_profile& sj,
                                           const timing_model& timing) {
  const scaled_timing scaled(timing);
  if (scaled.ideal() && scaled_fits(scaled, si, sj)) {
    auto w = pairwise_window(si, sj, exact_terms{});
    if (!w) return std::nullopt;
    return rational(*w);
  }
  if (scaled_fits(scaled, si, sj)) {
    auto w = pairwise_window(si, sj, scaled_terms{scaled});
    if (!w) return std::nullopt;
    return rational(*w, scaled.scale());
  }
  return pairwise_window(si, sj, rational_terms{timing});
}

// ---- polynomials with rational coefficients (for the curve pieces) -----------------------

using poly = std::vector<rational>;

rational evaluate_poly(const poly& p, const rational& x) {
  rational r = 0;
  for (auto it = p.rbegin(); it != p.rend(); ++it) r = r * x + *it;
  return r;
}

/// The polynomial of degree < xs.size() through the points, exactly (Lagrange).
poly interpolate(const std::vector<rational>& xs, const std::vector<rational>& ys) {
  const std::size_t n = xs.size();
  poly out(n, rational(0));
  for (std::size_t a = 0; a < n; ++a) {
    poly basis{rational(1)};
    rational scale = ys[a];
    for (std::size_t b = 0; b < n; ++b) {
      if (b == a) continue;
      poly next(basis.size() + 1, rational(0));
      for (std::size_t k = 0; k < basis.size(); ++k) {
        next[k + 1] += basis[k];
        next[k] -= basis[k] * xs[b];
      }
      basis = std::move(next);
      scale /= xs[a] - xs[b];
    }
    for (std::size_t k = 0; k < n; ++k) out[k] += basis[k] * scale;
  }
  return out;
}

}  // namespace

// ---- the predicate ----------------------------------------------------------------------

observed_durations observe_window(const code& c, const rational& tau, const rational& window) {
  if (window < 0)
    throw input_error(fmt::format("invalid window '{}': must be >= 0", to_string(window)));
  const rational period(c.period()), end = tau + window;
  const rational relative = tau - c.origin();
  const rational copy_start = rational(floor(relative / period)) * period + c.origin();
  std::vector<std::pair<rational, rational>> on;  // ON intervals inside the window
  rational t = copy_start;
  for (std::size_t k = 0; t < end; k = (k + 1) % c.runs().size()) {
    const run& r = c.runs()[k];
    const rational next = t + r.duration;
    if (r.on) {
      const rational lo = std::max(t, tau), hi = std::min(next, end);
      // A code that is ON throughout has one run: its copies touch, and are one burst.
      if (hi > lo && !on.empty() && on.back().second == lo)
        on.back().second = hi;
      else if (hi > lo)
        on.emplace_back(lo, hi);
    }
    t = next;
  }
  observed_durations o;
  for (std::size_t k = 0; k < on.size(); ++k) {
    if (k > 0) o.gaps.push_back(on[k].first - on[k - 1].second);
    o.bursts.push_back(on[k].second - on[k].first);
  }
  return o;
}

bool consistent(const code& j, const observed_durations& o, const timing_model& timing) {
  check_observation(o);
  return consistent_with(burst_profile(j), o, measured_terms{timing});
}

decoding decode(const std::vector<code>& family, const observed_durations& o,
                const timing_model& timing) {
  check_observation(o);
  std::vector<burst_profile> sequences;
  for (const code& c : family) sequences.push_back(burst_profile(c));
  return decode_with(sequences, o, measured_terms{timing});
}

bool identifies(const std::vector<code>& family, std::size_t i, const observed_durations& o,
                const timing_model& timing) {
  check_observation(o);
  if (i >= family.size())
    throw input_error(
        fmt::format("invalid code index {} for a family of {} codes", i, family.size()));
  std::vector<burst_profile> sequences;
  for (const code& c : family) sequences.push_back(burst_profile(c));
  const decoding d = decode_with(sequences, o, true_terms{timing});
  return d.identified && *d.identified == i;
}

// ---- one window ------------------------------------------------------------------------

namespace {

void check_index(const std::vector<code>& family, std::size_t i) {
  if (i >= family.size())
    throw input_error(
        fmt::format("invalid code index {} for a family of {} codes", i, family.size()));
}

/// The phase cuts where the verdict can change beyond the edges: b_1 or b_n of a burst of
/// i crossing a threshold end_limit(B^j_k) of the family (B^j_k itself for the ideal receiver). `fixed` holds the cuts that do not
/// move with W (window start), `moving` those of the window end as offsets (cut = offset - W).
struct threshold_cuts {
  std::vector<rational> fixed, moving;
};

threshold_cuts cuts_of(const std::vector<burst_profile>& family, std::size_t i,
                       const timing_model& timing, bool with_edges) {
  std::vector<rational> thresholds;
  for (const burst_profile& s : family)
    for (ticks b : s.burst) thresholds.push_back(timing.end_limit(b));
  std::sort(thresholds.begin(), thresholds.end());
  thresholds.erase(std::unique(thresholds.begin(), thresholds.end()), thresholds.end());
  const burst_profile& si = family[i];
  threshold_cuts cuts;
  for (std::size_t s = 0; s < si.size(); ++s) {
    const rational start(si.start[s]), length(si.burst[s]);
    if (with_edges) {
      cuts.fixed.push_back(start);
      cuts.fixed.push_back(start + length);
      cuts.moving.push_back(start);
      cuts.moving.push_back(start + length);
    }
    for (const rational& c : thresholds) {
      if (c <= 0 || c >= length) continue;
      cuts.fixed.push_back(start + length - c);  // b_1 = c
      cuts.moving.push_back(start + c);          // b_n = c
    }
  }
  return cuts;
}

identification_analysis analyze_with(const std::vector<code>& family,
                                     const std::vector<burst_profile>& sequences, std::size_t i,
                                     const rational& window, const timing_model& timing) {
  identification_analysis out;
  out.window = window;
  out.timing = timing;
  out.all = analyze_window(family[i], window);
  threshold_cuts cuts = cuts_of(sequences, i, timing, false);
  std::vector<rational> extra = std::move(cuts.fixed);
  for (const rational& x : cuts.moving) extra.push_back(x - window);
  const code& c = family[i];
  out.identified = detail::analyze_window_where(c, window, extra, [&](const rational& tau) {
    // Every measurement the model allows decodes to i: no other code could be consistent.
    auto d = decode_with(sequences, observe_window(c, tau, window), true_terms{timing});
    return d.identified && *d.identified == i;
  });
  out.p_identify = out.identified.p_detect;
  return out;
}

std::vector<burst_profile> sequences_of(const std::vector<code>& family) {
  std::vector<burst_profile> out;
  for (const code& c : family) out.push_back(burst_profile(c));
  return out;
}

}  // namespace

identification_analysis analyze_identification(const std::vector<code>& family, std::size_t i,
                                               const rational& window, const timing_model& timing) {
  check_index(family, i);
  if (window < 0)
    throw input_error(fmt::format("invalid window '{}': must be >= 0", to_string(window)));
  return analyze_with(family, sequences_of(family), i, window, timing);
}

// ---- across W ---------------------------------------------------------------------------

namespace {

/// L, S1, S2 of one exact analysis.
struct sums {
  rational length, first, second;
};

sums sums_of(const identification_analysis& a, const rational& period) {
  sums s;
  s.length = a.p_identify * period;
  if (s.length == 0) return s;
  const error_moments& m = a.identified.moments;
  s.first = m.mean_error * s.length;
  s.second = (m.var_error + m.mean_error * m.mean_error) * s.length;
  return s;
}

/// f = S2 / L - (S1 / L)^2 of a piece, to long double, at W.
long double variance_approx(const identification_piece& p, long double w) {
  auto ld = [](const rational& r) { return static_cast<long double>(to_double(r)); };
  const long double len = ld(p.length[0]) + ld(p.length[1]) * w;
  const long double s1 = ld(p.first[0]) + w * (ld(p.first[1]) + w * ld(p.first[2]));
  const long double s2 =
      ld(p.second[0]) + w * (ld(p.second[1]) + w * (ld(p.second[2]) + w * ld(p.second[3])));
  const long double bias = s1 / len;
  return s2 / len - bias * bias;
}

rational variance_exact(const identification_piece& p, const rational& w) {
  const rational len = p.length[0] + p.length[1] * w;
  const rational bias = (p.first[0] + w * (p.first[1] + w * p.first[2])) / len;
  const rational s2 = p.second[0] + w * (p.second[1] + w * (p.second[2] + w * p.second[3]));
  return s2 / len - bias * bias;
}

bool constant_length(const identification_piece& p) {
  return p.length[1] == 0;
}
bool unbiased(const identification_piece& p) {
  return p.first[0] == 0 && p.first[1] == 0 && p.first[2] == 0;
}
bool identifies_inside(const identification_piece& p) {
  // L is affine and >= 0 on the piece: positive inside unless zero at both ends.
  return p.length[0] + p.length[1] * p.from > 0 || p.length[0] + p.length[1] * p.to > 0;
}

identification_summary summarise(const identification_curve& curve) {
  identification_summary out;
  const rational& period = curve.period;
  // P_id: minimum at the start, mean exact (L affine on each piece).
  rational p_integral = 0;
  for (const identification_piece& p : curve.pieces) {
    const rational a = p.from, b = p.to;
    p_integral += p.length[0] * (b - a) + p.length[1] * (b * b - a * a) / 2;
  }
  const identification_piece& first = curve.pieces.front();
  out.min_p_identify = (first.length[0] + first.length[1] * curve.from) / period;
  const rational span = curve.to - curve.from;
  out.mean_p_identify = span == 0 ? out.min_p_identify : p_integral / (period * span);

  // Worst sigma^2_id: exact at piece ends where L > 0 and at the surd critical points of
  // unbiased constant-L pieces (a cubic over a constant); numeric elsewhere.
  bool have = false, numeric_wins = false;
  curve_extreme worst;
  long double numeric_best = -std::numeric_limits<long double>::infinity(), numeric_where = 0;
  auto take = [&](const exact_real& value, const exact_real& where) {
    if (!have || value > worst.value || (value == worst.value && where < worst.where)) {
      worst.value = value;
      worst.where = where;
      have = true;
    }
  };
  rational integral_exact = 0, measure = 0;
  long double integral_numeric = 0;
  bool mean_exact = true;
  for (const identification_piece& p : curve.pieces) {
    if (!identifies_inside(p)) continue;
    measure += p.to - p.from;
    for (const rational& w : {p.from, p.to}) {
      if (w == 0) continue;
      if (p.length[0] + p.length[1] * w > 0) take(variance_exact(p, w), w);
    }
    if (constant_length(p) && unbiased(p)) {
      // S2 / L: a cubic; its maximising critical point is (-c2 - sqrt(c2^2 - 3 c3 c1)) / (3 c3).
      const rational &c1 = p.second[1], &c2 = p.second[2], &c3 = p.second[3];
      if (c3 != 0) {
        const rational disc = c2 * c2 - 3 * c3 * c1;
        if (disc > 0) {
          // disc = n/d: sqrt(disc) = sqrt(n d) / d.
          const big_int n = numerator(disc), d = denominator(disc);
          const rational scale = rational(-1) / (3 * c3);
          exact_real root(scale * c2, scale / rational(d), n * d);
          if (root > exact_real(p.from) && root < exact_real(p.to)) {
            exact_real value = exact_real(p.second[3]);
            for (int k = 2; k >= 0; --k) value = value * root + exact_real(p.second[k]);
            take(value * exact_real(1 / p.length[0]), root);
          }
        }
      } else if (c2 < 0) {
        const rational root = -c1 / (2 * c2);
        if (root > p.from && root < p.to) take(variance_exact(p, root), root);
      }
      // The mean of a cubic: exact.
      const rational a = p.from, b = p.to;
      rational integral = 0;
      rational pa = a, pb = b;
      for (int k = 0; k < 4; ++k) {
        integral += p.second[k] * (pb - pa) / (k + 1);
        pa *= a;
        pb *= b;
      }
      integral_exact += integral / p.length[0];
      continue;
    }
    // Numeric: sample the slope of f and bisect its + to - sign changes.
    const long double u = static_cast<long double>(to_double(p.from)),
                      v = static_cast<long double>(to_double(p.to));
    constexpr int samples = 256;
    auto slope = [&](long double w) {
      const long double h = (v - u) * 1e-7L + 1e-12L;
      return variance_approx(p, w + h) - variance_approx(p, w - h);
    };
    long double previous = u + (v - u) / (2 * samples);
    long double previous_slope = slope(previous);
    for (int k = 1; k < samples; ++k) {
      const long double w = u + (v - u) * (2 * k + 1) / (2 * samples);
      const long double current_slope = slope(w);
      if (previous_slope > 0 && current_slope <= 0) {
        long double lo = previous, hi = w;
        for (int it = 0; it < 100; ++it) {
          const long double mid = (lo + hi) / 2;
          (slope(mid) > 0 ? lo : hi) = mid;
        }
        const long double value = variance_approx(p, (lo + hi) / 2);
        if (value > numeric_best) {
          numeric_best = value;
          numeric_where = (lo + hi) / 2;
        }
      }
      previous = w;
      previous_slope = current_slope;
    }
    // Mean: exact when L is constant (a polynomial), else Gauss-Legendre.
    if (constant_length(p)) {
      // (S2 L - S1^2) / L^2 with S1 quadratic: integrate the polynomial S2 / L - S1^2 / L^2.
      poly s1(p.first.begin(), p.first.end()), square(5, rational(0));
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) square[a + b] += s1[a] * s1[b];
      rational integral = 0, pa = p.from, pb = p.to;
      for (int k = 0; k < 5; ++k) {
        rational coefficient = -square[k] / (p.length[0] * p.length[0]);
        if (k < 4) coefficient += p.second[k] / p.length[0];
        integral += coefficient * (pb - pa) / (k + 1);
        pa *= p.from;
        pb *= p.to;
      }
      integral_exact += integral;
    } else {
      mean_exact = false;
      static constexpr long double nodes[8] = {
          0.0950125098376374401853193354250L, 0.2816035507792589132304605014605L,
          0.4580167776572273863424194429836L, 0.6178762444026437484466717640487L,
          0.7554044083550030338951011948474L, 0.8656312023878317438804678977123L,
          0.9445750230732325760779884155346L, 0.9894009349916499325961541734503L};
      static constexpr long double weights[8] = {
          0.1894506104550684962853967232082L, 0.1826034150449235888667636679692L,
          0.1691565193950025381893120790303L, 0.1495959888165767320815017305474L,
          0.1246289712555338720524762821920L, 0.0951585116824927848099251076022L,
          0.0622535239386478928628438369944L, 0.0271524594117540948517805724560L};
      const long double mid = (u + v) / 2, half = (v - u) / 2;
      long double sum = 0;
      for (int k = 0; k < 8; ++k)
        sum += weights[k] * (variance_approx(p, mid + half * nodes[k]) +
                             variance_approx(p, mid - half * nodes[k]));
      integral_numeric += sum * half;
    }
  }
  if (!have && numeric_best == -std::numeric_limits<long double>::infinity()) return out;
  worst.approx = have ? worst.value.to_double() : 0;
  worst.where_approx = have ? worst.where.to_double() : 0;
  const long double tolerance_rel = 1e-12L * std::fabs(numeric_best) + 1e-300L;
  numeric_wins = numeric_best > -std::numeric_limits<long double>::infinity() &&
                 (!have || numeric_best > static_cast<long double>(worst.approx) + tolerance_rel);
  if (numeric_wins) {
    worst.exact = false;
    worst.approx = static_cast<double>(numeric_best);
    worst.where_approx = static_cast<double>(numeric_where);
    worst.value = rational(worst.approx);
    worst.where = rational(worst.where_approx);
  }
  out.worst = worst;
  curve_mean mean;
  if (measure > 0) {
    mean.exact = mean_exact;
    if (mean_exact) {
      mean.value = integral_exact / measure;
      mean.approx = to_double(mean.value);
    } else {
      mean.approx = static_cast<double>(
          (static_cast<long double>(to_double(integral_exact)) + integral_numeric) /
          static_cast<long double>(to_double(measure)));
      mean.value = rational(mean.approx);
    }
  } else {
    // A single window (from == to).
    const identification_piece& p = curve.pieces.front();
    mean.value = variance_exact(p, p.from);
    mean.approx = to_double(mean.value);
  }
  out.mean = mean;
  return out;
}

}  // namespace

identification_curve compute_identification_curve(const std::vector<code>& family, std::size_t i,
                                                  const rational& from, const rational& to,
                                                  const timing_model& timing) {
  check_index(family, i);
  const code& c = family[i];
  if (from < 0)
    throw input_error(fmt::format("invalid --from '{}': must be >= 0", to_string(from)));
  if (to < from)
    throw input_error(
        fmt::format("invalid range: --from {} is above --to {}", to_string(from), to_string(to)));
  if (to == 0)
    throw input_error("invalid range: --to 0 contains only W = 0, which detects nothing");
  if (to - from > rational(max_curve_periods) * c.period())
    throw input_error(fmt::format("invalid range [{}, {}]: longer than {} code periods",
                                  to_string(from), to_string(to), max_curve_periods));
  const std::vector<burst_profile> sequences = sequences_of(family);
  const rational period(c.period());

  // W-breakpoints: W = moving - fixed (mod P).
  threshold_cuts cuts = cuts_of(sequences, i, timing, true);
  auto wrap = [&](const rational& x) { return x - rational(floor(x / period)) * period; };
  std::vector<rational> residues;
  for (const rational& a : cuts.fixed)
    for (const rational& b : cuts.moving) residues.push_back(wrap(b - a));
  std::sort(residues.begin(), residues.end());
  residues.erase(std::unique(residues.begin(), residues.end()), residues.end());
  std::vector<rational> breaks{from, to};
  const big_int first_copy = floor(from / period), last_copy = floor(to / period);
  for (big_int k = first_copy; k <= last_copy; ++k)
    for (const rational& r : residues) {
      const rational w = r + rational(k) * period;
      if (w > from && w < to) breaks.push_back(w);
    }
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());

  identification_curve curve;
  curve.from = from;
  curve.to = to;
  curve.timing = timing;
  curve.period = period;
  auto analyze_sums = [&](const rational& w) {
    return sums_of(analyze_with(family, sequences, i, w, timing), period);
  };
  if (breaks.size() == 1) {  // from == to: a constant piece
    sums s = analyze_sums(from);
    curve.pieces.push_back({from, to, {s.length, 0}, {s.first, 0, 0}, {s.second, 0, 0, 0}});
  }
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const rational a = breaks[k], b = breaks[k + 1];
    std::vector<rational> xs, ls, s1s, s2s;
    for (int m = 1; m <= 5; ++m) {
      const rational w = a + (b - a) * m / 6;
      sums s = analyze_sums(w);
      xs.push_back(w);
      ls.push_back(s.length);
      s1s.push_back(s.first);
      s2s.push_back(s.second);
    }
    // Four points fix each polynomial (degree <= 3); the fifth checks the structure.
    const std::vector<rational> x4(xs.begin(), xs.begin() + 4);
    poly l = interpolate(x4, {ls.begin(), ls.begin() + 4});
    poly f = interpolate(x4, {s1s.begin(), s1s.begin() + 4});
    poly g = interpolate(x4, {s2s.begin(), s2s.begin() + 4});
    if (l[2] != 0 || l[3] != 0 || f[3] != 0 || evaluate_poly(l, xs[4]) != ls[4] ||
        evaluate_poly(f, xs[4]) != s1s[4] || evaluate_poly(g, xs[4]) != s2s[4])
      throw std::logic_error(fmt::format(
          "identification curve of '{}': piece [{}, {}] is not polynomial (a missed breakpoint)",
          c.label(), to_string(a), to_string(b)));
    identification_piece piece{a, b, {l[0], l[1]}, {f[0], f[1], f[2]}, {g[0], g[1], g[2], g[3]}};
    if (!curve.pieces.empty()) {
      identification_piece& last = curve.pieces.back();
      if (last.length == piece.length && last.first == piece.first && last.second == piece.second) {
        last.to = b;
        continue;
      }
    }
    curve.pieces.push_back(piece);
  }
  curve.summary = summarise(curve);
  return curve;
}

double identification_work(const std::vector<code>& family, std::size_t i,
                           const std::optional<rational>& from, const rational& to) {
  check_index(family, i);
  // Burst counts and distinct burst lengths only: no cut list is built.
  std::vector<ticks> lengths;
  double family_bursts = 0, own_bursts = 0;
  for (std::size_t j = 0; j < family.size(); ++j) {
    const burst_profile p(family[j]);
    family_bursts += static_cast<double>(p.size());
    if (j == i) own_bursts = static_cast<double>(p.size());
    lengths.insert(lengths.end(), p.burst.begin(), p.burst.end());
  }
  std::sort(lengths.begin(), lengths.end());
  const double thresholds = static_cast<double>(std::unique(lengths.begin(), lengths.end()) -
                                                lengths.begin());
  const double period = static_cast<double>(family[i].period());
  const double cuts = own_bursts * (2 + thresholds);  // fixed (or moving) phase cuts
  const double phases = 2 * cuts;
  const double seen = (to_double(to) / period + 1) * own_bursts;  // bursts a window shows
  // Each piece observes `seen` bursts and matches them at every burst of the family.
  const double per_analysis = phases * (seen + 1) * (family_bursts + 1);
  if (!from) return per_analysis;
  const double copies = to_double(to - *from) / period + 1;
  return (cuts * cuts * copies + 1) * 5 * per_analysis;
}

identification_value identification_value_at(const identification_curve& curve,
                                             const rational& window) {
  if (window < curve.from || window > curve.to)
    throw input_error(fmt::format("window {} is outside the curve's range [{}, {}]",
                                  to_string(window), to_string(curve.from), to_string(curve.to)));
  for (const identification_piece& p : curve.pieces) {
    if (window < p.to || &p == &curve.pieces.back()) {
      identification_value v;
      const rational len = p.length[0] + p.length[1] * window;
      v.p_identify = len / curve.period;
      if (len > 0) {
        v.bias = (p.first[0] + window * (p.first[1] + window * p.first[2])) / len;
        v.variance = variance_exact(p, window);
      }
      return v;
    }
  }
  return {};
}

// ---- identification windows -------------------------------------------------------------

std::optional<ticks> self_identification_window(const code& c) {
  const burst_profile s = burst_profile(c);
  if (!s.has_gap()) return std::nullopt;
  ticks best = 0;
  for (std::size_t k = 0; k < s.size(); ++k)
    best = std::max(best, s.gap[(k + s.size() - 1) % s.size()] + s.burst[k] + s.gap[k]);
  return best;
}

std::optional<ticks> pairwise_identification_window(const code& i, const code& j) {
  return pairwise_window(burst_profile(i), burst_profile(j), exact_terms{});
}

namespace {

/// identified_within's loop in the units of `terms`: pairwise_window's terms, each
/// alignment's match followed only while it can still fit in `limit`: no match table, and the
/// first term over the limit decides.
///
/// Most alignments end at their first gap or at the burst after it (M <= 1), and their term
/// then reads only bursts s, s + 1 of i and k, k + 1 of j: those are settled from values held
/// per s, without the match loop. The loop's own early exits decide nothing more there: with
/// M <= 1 it checks reach - entry >= limit only at reach 0, where -entry <= G < limit (the self
/// term above), and a match past m_i m_j gaps needs M > 1. Where even the largest
/// such term (a start in the gap before s, an end at burst s + 2) fits, only the alignments
/// with M >= 2 are looked at.
template <class Terms>
bool within(const burst_profile& si, const burst_profile& sj, ticks limit, const Terms& terms) {
  if (!si.has_gap()) return false;
  const std::size_t mi = si.size();
  auto after = [](std::size_t x, std::size_t m) { return x + 1 == m ? 0 : x + 1; };
  for (std::size_t s = 0; s < mi; ++s)
    if (terms.unit(si.gap[s == 0 ? mi - 1 : s - 1] + si.burst[s] + si.gap[s]) > limit)
      return false;
  if (!sj.has_gap()) return true;
  const std::size_t mj = sj.size();
  // A match of more than m_i m_j gaps repeats a state (s, k): it is infinite.
  const std::size_t endless = mi * mj;
  // The match from (s, k), past its first burst pair: a, b are bursts s + t and k + t,
  // reach = R(s, t). The death is past R(s, M) >= R(s, t), so reach - entry >= limit already
  // settles it.
  auto fits = [&](std::size_t s, std::size_t k, ticks entry) {
    std::size_t a = s, b = k, matched = 0;
    ticks reach = 0;
    while (true) {
      if (reach - entry >= limit || matched > endless) return false;
      if (!terms.same(sj.gap[b], si.gap[a])) break;
      reach += terms.unit(si.burst[a] + si.gap[a]);
      a = after(a, mi);
      b = after(b, mj);
      ++matched;
      if (!terms.same(sj.burst[b], si.burst[a])) break;
    }
    const ticks death = death_of(terms.unit(si.burst[a]), terms.limit(sj.burst[b]), reach,
                                 reach + terms.unit(si.burst[a] + si.gap[a]));
    return death - entry <= limit;
  };
  for (std::size_t s = 0; s < mi; ++s) {
    const std::size_t s1 = after(s, mi);
    const ticks before = terms.unit(si.gap[s == 0 ? mi - 1 : s - 1]);
    const ticks burst = terms.unit(si.burst[s]), next_burst = terms.unit(si.burst[s1]);
    const ticks reach1 = terms.unit(si.burst[s] + si.gap[s]);             // R(s, 1)
    const ticks reach2 = reach1 + terms.unit(si.burst[s1] + si.gap[s1]);  // R(s, 2)
    if (reach2 + before <= limit) {
      // Every term with M <= 1 is at most reach2 + before (entry >= -before, death <=
      // reach2): only the longer matches can exceed the limit.
      for (std::size_t k = 0; k < mj; ++k)
        if (terms.same(sj.gap[k], si.gap[s]) && terms.same(sj.burst[after(k, mj)], si.burst[s1]) &&
            !fits(s, k, entry_of(burst, terms.limit(sj.burst[k]), before)))
          return false;
      continue;
    }
    for (std::size_t k = 0; k < mj; ++k) {
      const ticks limit_k = terms.limit(sj.burst[k]);
      const ticks entry = entry_of(burst, limit_k, before);
      ticks death;
      if (!terms.same(sj.gap[k], si.gap[s])) {  // M = 0
        death = death_of(burst, limit_k, ticks{0}, reach1);
      } else {
        const std::size_t k1 = after(k, mj);
        if (terms.same(sj.burst[k1], si.burst[s1])) {  // M >= 2: follow the match
          if (!fits(s, k, entry)) return false;
          continue;
        }
        death = death_of(next_burst, terms.limit(sj.burst[k1]), reach1, reach2);  // M = 1
      }
      if (death - entry > limit) return false;
    }
  }
  return true;
}

}  // namespace

bool identified_within(const burst_profile& si, const burst_profile& sj, ticks limit) {
  return within(si, sj, limit, exact_terms{});
}

bool identified_within(const burst_profile& si, const burst_profile& sj, ticks scaled_limit,
                       const scaled_timing& timing) {
  if (timing.ideal()) return within(si, sj, scaled_limit, exact_terms{});
  if (!timing.fits()) throw std::logic_error("identified_within: the timing does not fit integers");
  if (scaled_fits(timing, si, sj)) return within(si, sj, scaled_limit, scaled_terms{timing});
  // Codes too long for the scaled integers: the exact W_id in rationals.
  const auto w = pairwise_window(si, sj, rational_terms{timing.model()});
  return w && *w <= rational(scaled_limit, timing.scale());
}

std::optional<rational> pairwise_identification_window(const code& i, const code& j,
                                                       const timing_model& timing) {
  return pairwise_window_of(burst_profile(i), burst_profile(j), timing);
}

std::optional<rational> identification_window(const std::vector<code>& family, std::size_t i,
                                              const timing_model& timing) {
  check_index(family, i);
  if (family.size() == 1) {
    auto w = self_identification_window(family[i]);
    if (!w) return std::nullopt;
    return rational(*w);
  }
  const burst_profile si(family[i]);
  rational best = 0;
  for (std::size_t j = 0; j < family.size(); ++j) {
    if (j == i) continue;
    auto w = pairwise_window_of(si, burst_profile(family[j]), timing);
    if (!w) return std::nullopt;
    best = std::max(best, *w);
  }
  return best;
}

std::optional<rational> family_identification_window(const std::vector<code>& family,
                                                     const timing_model& timing) {
  rational best = 0;
  for (std::size_t i = 0; i < family.size(); ++i) {
    auto w = identification_window(family, i, timing);
    if (!w) return std::nullopt;
    best = std::max(best, *w);
  }
  return best;
}

// ---- the timing margin ------------------------------------------------------------------
//
// Identification only gets harder as the absolute tolerance d grows (more durations are
// confusable, end limits rise), so the pairs identified from W_lo are those with d below a
// threshold. W_id(i | {i, j}) as a function of d is built from t(D) = max(d, r D) and
// end_limit(B), which are linear in d between known kinks, and from discrete switches: a pair
// of durations becoming confusable, an end limit reaching a burst of i (the death and entry
// switches). Between two consecutive such events every term death - entry is affine in d.
// So: find by bisection over the sorted events the last one at which the pair is identified,
// read every term's affine function on the interval after it from two exact evaluations, and
// solve term = W_lo for the least root. Exact throughout.

namespace {

/// The least d >= 0 with g(d) >= target, for g continuous, nondecreasing and linear between
/// consecutive `kinks` and past the last; nullopt when g never reaches it.
template <class G>
std::optional<rational> least_reaching(const G& g, std::vector<rational> kinks,
                                       const rational& target) {
  kinks.push_back(0);
  std::erase_if(kinks, [](const rational& k) { return k < 0; });
  std::sort(kinks.begin(), kinks.end());
  kinks.erase(std::unique(kinks.begin(), kinks.end()), kinks.end());
  rational previous = g(kinks.front());
  if (previous >= target) return kinks.front();
  for (std::size_t k = 1; k < kinks.size(); ++k) {
    const rational next = g(kinks[k]);
    if (next >= target)
      return kinks[k - 1] + (target - previous) * (kinks[k] - kinks[k - 1]) / (next - previous);
    previous = next;
  }
  const rational slope = g(kinks.back() + 1) - previous;
  if (slope <= 0) return std::nullopt;
  return kinks.back() + (target - previous) / slope;
}

timing_model with_tolerance(const timing_model& timing, const rational& tolerance) {
  timing_model t = timing;
  t.tolerance = tolerance;
  return t;
}

/// The tolerances at which the structure of W_id(i | {i, j}) can change (see above).
std::vector<rational> margin_events(const burst_profile& si, const burst_profile& sj,
                                    const timing_model& timing) {
  const rational& r = timing.relative;
  std::vector<rational> events;
  auto slack_kinks = [&](ticks a) { events.push_back(r * a); };
  auto limit_kinks = [&](ticks b) {
    std::vector<rational> kinks{r * b};
    if (r < rational(1, 2)) kinks.push_back(r * b / (1 - 2 * r));
    return kinks;
  };
  // Each event depends on durations only, and codes repeat few of them: each distinct
  // duration (pair) once.
  auto distinct = [](std::vector<ticks> v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return v;
  };
  const std::vector<ticks> bursts_i = distinct(si.burst), bursts_j = distinct(sj.burst);
  const std::vector<ticks> gaps_i = distinct(si.gap), gaps_j = distinct(sj.gap);
  std::vector<ticks> every = bursts_i;
  for (const std::vector<ticks>* more : {&bursts_j, &gaps_i, &gaps_j})
    every.insert(every.end(), more->begin(), more->end());
  for (ticks a : distinct(std::move(every))) slack_kinks(a);
  auto confusable_from = [&](ticks a, ticks b) {
    auto sum = [&](const rational& d) {
      const timing_model t = with_tolerance(timing, d);
      return t.slack(a) + t.slack(b);
    };
    auto d = least_reaching(sum, {r * a, r * b}, rational(a < b ? b - a : a - b));
    if (d) events.push_back(*d);
  };
  for (ticks a : gaps_i)
    for (ticks b : gaps_j) confusable_from(a, b);
  for (ticks a : bursts_i)
    for (ticks b : bursts_j) confusable_from(a, b);
  for (ticks b : bursts_j) {
    const std::vector<rational> kinks = limit_kinks(b);
    events.insert(events.end(), kinks.begin(), kinks.end());
    auto limit = [&](const rational& d) { return with_tolerance(timing, d).end_limit(b); };
    for (ticks a : bursts_i)
      if (auto d = least_reaching(limit, kinks, rational(a))) events.push_back(*d);
  }
  std::erase_if(events, [](const rational& e) { return e <= 0; });
  std::sort(events.begin(), events.end());
  events.erase(std::unique(events.begin(), events.end()), events.end());
  return events;
}

std::optional<std::vector<rational>> terms_at(const burst_profile& si, const burst_profile& sj,
                                              const timing_model& timing) {
  std::vector<rational> terms;
  if (!visit_pairwise_terms(si, sj, rational_terms{timing},
                            [&](const rational& w) { terms.push_back(w); }))
    return std::nullopt;
  return terms;
}

std::optional<timing_margin> margin_of(const burst_profile& si, const burst_profile& sj,
                                       const rational& from, const timing_model& timing) {
  // Each bisection step asks only "W_id <= W_lo?": in integers where the tolerance's scale
  // holds them, stopped at the first term over the limit (identified_within); a term is an
  // integer there, so it is at most W_lo exactly when it is at most floor(W_lo * scale).
  auto identified = [&](const rational& d) {
    const timing_model at = with_tolerance(timing, d);
    const scaled_timing scaled(at);
    if (scaled.fits()) {
      const big_int limit = floor(from * scaled.scale());
      if (limit < big_int(max_period_ticks) * scaled.scale())
        return identified_within(si, sj, limit.convert_to<ticks>(), scaled);
    }
    auto w = pairwise_window(si, sj, rational_terms{at});
    return w && *w <= from;
  };
  if (!identified(0)) return std::nullopt;
  const std::vector<rational> events = margin_events(si, sj, timing);
  // The last event at which the pair is identified (identification is monotone in d).
  std::size_t lo = 0, hi = events.size();  // events[0, lo) identified, [hi, end) not
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (identified(events[mid]))
      lo = mid + 1;
    else
      hi = mid;
  }
  const rational start = lo == 0 ? rational(0) : events[lo - 1];
  const std::optional<rational> next =
      lo < events.size() ? std::optional<rational>(events[lo]) : std::nullopt;
  // Every term is affine on (start, next): read it from two points inside.
  const rational step = next ? rational((*next - start) / 3) : rational(1);
  const rational q1 = start + step, q2 = start + 2 * step;
  const auto v1 = terms_at(si, sj, with_tolerance(timing, q1));
  const auto v2 = terms_at(si, sj, with_tolerance(timing, q2));
  timing_margin out;
  if (!v1 || !v2) {  // an infinite match on the whole interval
    out.tolerance = start;
    return out;
  }
  assert(v1->size() == v2->size());
  std::optional<rational> root;  // the least d in the interval's closure where a term hits W_lo
  for (std::size_t t = 0; t < v1->size(); ++t) {
    const rational slope = ((*v2)[t] - (*v1)[t]) / step;
    assert(slope >= 0);
    rational d;
    if (slope == 0) {
      if ((*v1)[t] <= from) continue;
      d = start;
    } else {
      d = q1 + (from - (*v1)[t]) / slope;
    }
    if (!root || d < *root) root = d;
  }
  if (root && *root <= start) {
    out.tolerance = start;
  } else if (next && (!root || *root >= *next)) {
    out.tolerance = *next;  // identified on (start, next), not at next
    out.attained = false;
  } else {
    out.tolerance = root;  // nullopt: unbounded
  }
  return out;
}

}  // namespace

bool margin_below(const timing_margin& a, const timing_margin& b) {
  if (!a.tolerance || !b.tolerance) return a.tolerance.has_value() && !b.tolerance.has_value();
  if (*a.tolerance != *b.tolerance) return *a.tolerance < *b.tolerance;
  return !a.attained && b.attained;
}

// ---- reading an observation -----------------------------------------------------------

namespace {

std::string_view trimmed_blanks(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

}  // namespace

std::optional<timing_margin> pairwise_margin(const code& i, const code& j, const rational& from,
                                             const timing_model& timing) {
  return margin_of(burst_profile(i), burst_profile(j), from, timing);
}

std::optional<timing_margin> pairwise_margin(const burst_profile& i, const burst_profile& j,
                                             const rational& from, const timing_model& timing) {
  return margin_of(i, j, from, timing);
}

std::optional<timing_margin> family_margin(const std::vector<code>& family, const rational& from,
                                           const timing_model& timing) {
  const std::vector<burst_profile> profiles = sequences_of(family);
  return least_margin(family, from, [&](std::size_t i, std::size_t j) {
    return margin_of(profiles[i], profiles[j], from, timing);
  });
}

std::optional<timing_margin> least_margin(
    const std::vector<code>& family, const rational& from,
    const std::function<std::optional<timing_margin>(std::size_t, std::size_t)>& pair) {
  timing_margin best;  // unbounded until a pair bounds it
  for (std::size_t i = 0; i < family.size(); ++i) {
    const auto alone = self_identification_window(family[i]);
    if (!alone || rational(*alone) > from) return std::nullopt;
    for (std::size_t j = 0; j < family.size(); ++j) {
      if (j == i) continue;
      auto m = pair(i, j);
      if (!m) return std::nullopt;
      m->code = i;
      m->against = j;
      if (margin_below(*m, best)) best = *m;
    }
  }
  return best;
}

observed_durations parse_observed(std::string_view text, const rational& tick_us) {
  observed_durations o;
  std::string_view rest = text;
  std::size_t index = 0;
  while (true) {
    const std::size_t comma = rest.find(',');
    const std::string_view item = trimmed_blanks(rest.substr(0, comma));
    const bool want_burst = index % 2 == 0;
    if (item.size() < 2 || (item[0] != 'b' && item[0] != 'g') ||
        (item[1] != ' ' && item[1] != '\t'))
      throw input_error(
          fmt::format("invalid {} '{}': item {} '{}' is not 'b DURATION' or 'g DURATION' (us)",
                      param("observed"), text, index + 1, item));
    if ((item[0] == 'b') != want_burst)
      throw input_error(fmt::format(
          "invalid {} '{}': item {} should be a {} (bursts and gaps alternate, starting "
          "and ending with a burst)",
          param("observed"), text, index + 1, want_burst ? "burst 'b'" : "gap 'g'"));
    const std::string number(trimmed_blanks(item.substr(2)));
    const rational us = parse_rational(number, param("observed"));
    if (us <= 0)
      throw input_error(fmt::format("invalid {} '{}': duration '{}' must be > 0 us",
                                    param("observed"), text, number));
    (want_burst ? o.bursts : o.gaps).push_back(us / tick_us);
    ++index;
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  if (index % 2 == 0)
    throw input_error(fmt::format("invalid {} '{}': it must end with a burst 'b DURATION'",
                                  param("observed"), text));
  return o;
}

}  // namespace beams
