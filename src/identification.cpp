// Identification (docs/design.md section 4): the observation predicate, P_id and sigma^2_id by
// shift enumeration, their exact curves in W, and the identification windows W_id.
//
// A code is read as its cyclic burst/gap sequence B_0, G_0, B_1, G_1, ... (burst k followed
// by gap k). A window shows b_1, g_1, ..., b_n, where b_1 and b_n are lower bounds. The one
// predicate is `consistent` (and `decode` over a family, built on it); P_id and sigma^2_id
// apply it at the midpoint of every phase piece of analysis.cpp's shift enumeration, with
// extra cuts where b_1 or b_n crosses a burst length of the family (+ tolerance), so that
// the verdict is constant on every piece.
//
// W_id(i | {i, j}) is computed without any window at all. Start the window at the beginning
// of burst s of i (or in the gap before it, or inside it, leaving b_1 = x of it). An
// alignment of that burst with burst k of j survives while the window end sees matching
// gaps and bursts; its "match length" M(s, k) (gaps matched from the start, with the bursts
// between them) follows the chain (s, k) -> (s + 1, k + 1) on the m_i m_j pairs of
// positions, and is infinite when the chain cycles: then no window ever identifies i. A
// finite alignment dies when the end runs past burst s + M of i by more than
// B^j_(k+M) + tolerance, or when the end reaches burst s + M + 1. It is in play only when
// B^j_k >= x - tolerance. The least identifying width for a start is the latest death
// among the alignments in play (and never before the end reaches burst s + 1: a gap must
// be seen), minus the start. An alignment asks the most of the earliest start where it is in
// play (its entry: the start of the gap before burst s, or the offset inside burst s where
// b_1 falls to B^j_k + tolerance), so W_id is the largest death - entry over all (s, k),
// with the self term: a maximum, no sorting. Asked only whether W_id <= a limit, a match need
// not be followed past the limit (identified_within): no table at all.
// W_id(i | F) = max over j of W_id(i | {i, j}) because i is identified within F exactly
// when it is identified against every j on its own.
#include "beams/identification.hpp"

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

void check_tolerance(const rational& tolerance) {
  if (tolerance < 0)
    throw input_error(
        fmt::format("invalid tolerance '{}': must be >= 0 ticks", to_string(tolerance)));
}

rational abs_difference(const rational& a, const rational& b) {
  return a < b ? b - a : a - b;
}

/// The predicate of the header's `consistent`, on a precomputed sequence.
bool consistent_with(const burst_profile& j, const observed_durations& o,
                     const rational& tolerance) {
  const std::size_t n = o.bursts.size();
  if (n == 0) return false;
  if (!j.has_gap()) return n == 1;  // always ON: one endless burst
  const std::size_t m = j.size();
  for (std::size_t k = 0; k < m; ++k) {
    if (rational(j.burst[k]) < o.bursts.front() - tolerance) continue;
    bool ok = true;
    for (std::size_t t = 0; t + 1 < n && ok; ++t) {
      ok = abs_difference(rational(j.gap[(k + t) % m]), o.gaps[t]) <= tolerance;
      const rational next(j.burst[(k + t + 1) % m]);
      if (ok)
        ok = t + 2 < n ? abs_difference(next, o.bursts[t + 1]) <= tolerance
                       : next >= o.bursts.back() - tolerance;
    }
    if (ok) return true;
  }
  return false;
}

decoding decode_with(const std::vector<burst_profile>& family, const observed_durations& o,
                     const rational& tolerance) {
  decoding d;
  for (std::size_t j = 0; j < family.size(); ++j)
    if (consistent_with(family[j], o, tolerance)) d.consistent.push_back(j);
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

template <class T>
T difference(const T& a, const T& b) {
  return a < b ? T(b - a) : T(a - b);
}

/// When alignment (s, k) is dead: the window end position (from the start of burst s of i)
/// past which it no longer fits, once its match ends at burst s + M of i and k + M of j,
/// `reach` = R(s, M) and `next_reach` = R(s, M + 1). The end runs past burst s + M by more
/// than B^j_(k+M) + tolerance, or reaches burst s + M + 1 (burst s + M is then exact).
template <class T>
T death_of(const T& burst_i, const T& burst_j, const T& reach, const T& next_reach,
           const T& tolerance) {
  const T threshold = burst_j + tolerance;
  return burst_i > threshold ? T(reach + threshold) : next_reach;
}

/// The least start offset (from the start of burst s of i; the window may start in the gap
/// `before` it) at which alignment (s, k) is in play: b_1 <= B^j_k + tolerance. A start at
/// offset x needs the end past the death, so over the starts in play the alignment asks for
/// a width of death - entry, attained at its entry.
template <class T>
T entry_of(const T& burst_s, const T& burst_k, const T& before, const T& tolerance) {
  const T u = burst_s - burst_k - tolerance;
  return u > 0 ? u : T(-before);
}

template <class T>
std::optional<T> pairwise_window(const burst_profile& si, const burst_profile& sj,
                                 const T& tolerance) {
  if (!si.has_gap()) return std::nullopt;
  const std::size_t mi = si.size();
  // R(s, t): from the start of burst s to the start of burst s + t of i.
  auto reach = [&](std::size_t s, std::size_t t) -> T {
    const std::size_t e = s + t;
    const ticks copies = static_cast<ticks>(e / mi);
    return T(si.start[e % mi] - si.start[s]) + T(copies) * T(si.period);
  };
  T result = T(0);
  // The self term: every window must show a gap.
  for (std::size_t s = 0; s < mi; ++s)
    result = std::max(result, T(si.gap[(s + mi - 1) % mi]) + reach(s, 1));
  if (!sj.has_gap()) return result;  // j never shows a gap: only the self term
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
        if (difference(T(sj.gap[k % mj]), T(si.gap[s % mi])) > tolerance) {
          match[at] = 0;
          tail = 0;
          break;
        }
        if (difference(T(sj.burst[(k + 1) % mj]), T(si.burst[(s + 1) % mi])) > tolerance) {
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
    if (m == infinite) return std::nullopt;

  // The least identifying width for a start in the gap before burst s or inside it is the
  // largest death - entry over the alignments of s (and the self term).
  for (std::size_t s = 0; s < mi; ++s) {
    const T before(si.gap[(s + mi - 1) % mi]);
    for (std::size_t k = 0; k < mj; ++k) {
      const std::size_t matched = static_cast<std::size_t>(match[index(s, k)]);
      const T death = death_of(T(si.burst[(s + matched) % mi]), T(sj.burst[(k + matched) % mj]),
                               reach(s, matched), reach(s, matched + 1), tolerance);
      result = std::max(result, T(death - entry_of(T(si.burst[s]), T(sj.burst[k]), before,
                                                   tolerance)));
    }
  }
  return result;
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
      if (hi > lo) on.emplace_back(lo, hi);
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

bool consistent(const code& j, const observed_durations& o, const rational& tolerance) {
  check_tolerance(tolerance);
  check_observation(o);
  return consistent_with(burst_profile(j), o, tolerance);
}

decoding decode(const std::vector<code>& family, const observed_durations& o,
                const rational& tolerance) {
  check_tolerance(tolerance);
  check_observation(o);
  std::vector<burst_profile> sequences;
  for (const code& c : family) sequences.push_back(burst_profile(c));
  return decode_with(sequences, o, tolerance);
}

// ---- one window ------------------------------------------------------------------------

namespace {

void check_index(const std::vector<code>& family, std::size_t i) {
  if (i >= family.size())
    throw input_error(
        fmt::format("invalid code index {} for a family of {} codes", i, family.size()));
}

/// The phase cuts where the verdict can change beyond the edges: b_1 or b_n of a burst of
/// i crossing a threshold B^j_k + tolerance of the family. `fixed` holds the cuts that do not
/// move with W (window start), `moving` those of the window end as offsets (cut = offset - W).
struct threshold_cuts {
  std::vector<rational> fixed, moving;
};

threshold_cuts cuts_of(const std::vector<burst_profile>& family, std::size_t i,
                       const rational& tolerance, bool with_edges) {
  std::vector<rational> thresholds;
  for (const burst_profile& s : family)
    for (ticks b : s.burst) thresholds.push_back(rational(b) + tolerance);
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
                                     const rational& window, const rational& tolerance) {
  identification_analysis out;
  out.window = window;
  out.tolerance = tolerance;
  out.all = analyze_window(family[i], window);
  threshold_cuts cuts = cuts_of(sequences, i, tolerance, false);
  std::vector<rational> extra = std::move(cuts.fixed);
  for (const rational& x : cuts.moving) extra.push_back(x - window);
  const code& c = family[i];
  out.identified = detail::analyze_window_where(c, window, extra, [&](const rational& tau) {
    auto d = decode_with(sequences, observe_window(c, tau, window), tolerance);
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
                                               const rational& window, const rational& tolerance) {
  check_index(family, i);
  check_tolerance(tolerance);
  if (window < 0)
    throw input_error(fmt::format("invalid window '{}': must be >= 0", to_string(window)));
  return analyze_with(family, sequences_of(family), i, window, tolerance);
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
                                                  const rational& tolerance) {
  check_index(family, i);
  check_tolerance(tolerance);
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
  threshold_cuts cuts = cuts_of(sequences, i, tolerance, true);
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
  curve.tolerance = tolerance;
  curve.period = period;
  auto analyze_sums = [&](const rational& w) {
    return sums_of(analyze_with(family, sequences, i, w, tolerance), period);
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

std::optional<ticks> pairwise_identification_window(const code& i, const code& j, ticks tolerance) {
  if (tolerance < 0)
    throw input_error(fmt::format("invalid tolerance '{}': must be >= 0 ticks", tolerance));
  return pairwise_window<ticks>(burst_profile(i), burst_profile(j), tolerance);
}

bool identified_within(const burst_profile& si, const burst_profile& sj, ticks limit) {
  // pairwise_window's terms, each alignment's match followed only while it can still fit in
  // `limit`: no match table, and the first term over the limit decides.
  if (!si.has_gap()) return false;
  const std::size_t mi = si.size();
  auto after = [](std::size_t x, std::size_t m) { return x + 1 == m ? 0 : x + 1; };
  for (std::size_t s = 0; s < mi; ++s)
    if (si.gap[s == 0 ? mi - 1 : s - 1] + si.burst[s] + si.gap[s] > limit) return false;
  if (!sj.has_gap()) return true;
  const std::size_t mj = sj.size();
  // A match of more than m_i m_j gaps repeats a state (s, k): it is infinite.
  const std::size_t endless = mi * mj;
  for (std::size_t s = 0; s < mi; ++s) {
    const ticks before = si.gap[s == 0 ? mi - 1 : s - 1];
    for (std::size_t k = 0; k < mj; ++k) {
      const ticks entry = entry_of<ticks>(si.burst[s], sj.burst[k], before, 0);
      // The match from (s, k): a, b are bursts s + t and k + t, reach = R(s, t). The death
      // is past R(s, M) >= R(s, t), so reach - entry >= limit already settles it.
      std::size_t a = s, b = k, matched = 0;
      ticks reach = 0;
      while (true) {
        if (reach - entry >= limit || matched > endless) return false;
        if (sj.gap[b] != si.gap[a]) break;
        reach += si.burst[a] + si.gap[a];
        a = after(a, mi);
        b = after(b, mj);
        ++matched;
        if (sj.burst[b] != si.burst[a]) break;
      }
      const ticks death =
          death_of<ticks>(si.burst[a], sj.burst[b], reach, reach + si.burst[a] + si.gap[a], 0);
      if (death - entry > limit) return false;
    }
  }
  return true;
}

std::optional<rational> pairwise_identification_window(const code& i, const code& j,
                                                       const rational& tolerance) {
  check_tolerance(tolerance);
  if (denominator(tolerance) == 1 && tolerance <= rational(max_period_ticks)) {
    auto w = pairwise_window<ticks>(burst_profile(i), burst_profile(j),
                                    static_cast<ticks>(numerator(tolerance)));
    if (!w) return std::nullopt;
    return rational(*w);
  }
  return pairwise_window<rational>(burst_profile(i), burst_profile(j), tolerance);
}

std::optional<rational> identification_window(const std::vector<code>& family, std::size_t i,
                                              const rational& tolerance) {
  check_index(family, i);
  check_tolerance(tolerance);
  if (family.size() == 1) {
    auto w = self_identification_window(family[i]);
    if (!w) return std::nullopt;
    return rational(*w);
  }
  rational best = 0;
  for (std::size_t j = 0; j < family.size(); ++j) {
    if (j == i) continue;
    auto w = pairwise_identification_window(family[i], family[j], tolerance);
    if (!w) return std::nullopt;
    best = std::max(best, *w);
  }
  return best;
}

std::optional<rational> family_identification_window(const std::vector<code>& family,
                                                     const rational& tolerance) {
  rational best = 0;
  for (std::size_t i = 0; i < family.size(); ++i) {
    auto w = identification_window(family, i, tolerance);
    if (!w) return std::nullopt;
    best = std::max(best, *w);
  }
  return best;
}

}  // namespace beams
