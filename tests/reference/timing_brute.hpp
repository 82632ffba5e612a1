// An independent reference for identification under the interval timing model (docs/design.md
// section 8): measurement intervals, literal "every allowed measurement decodes to i", phases.
//
// Written from the model's definition, sharing nothing with the engine: no burst profiles, no
// closed forms (`confusable`, `end_limit`), no match lengths, no observe_window. Codes are bit
// strings with symbol durations in ticks. A window's observation is computed by clipping the
// ON interval of every '1' bit of the unrolled signal to the window and merging the pieces
// that touch. Under the model every term of the true observation is measured anywhere in an
// interval ([x + m - t(x), x + m + t(x)] for a burst whose visible length is x, [G - m - t(G),
// G - m + t(G)] for a gap), independently; decoding accepts, per alignment k of a code j,
// every measured term in an acceptance set (the end bursts only bounded above). So some
// allowed measurement makes j consistent with alignment k exactly when every term's
// measurement interval meets j's acceptance set there: that is the robust test below,
// checked term by term. P_id enumerates the phases: the verdict can change only where a
// window end crosses a bit boundary or an end burst's visible length crosses a value where
// x - t(x) meets a bound B + t(B) (both solutions of the max are taken, so the candidate set
// is a superset); each cell between candidates is judged at its midpoint (and, when asked,
// at two more points, which must agree). A plain grid of phases is given too, to check the
// cut candidates themselves.
#pragma once

#include <algorithm>
#include <boost/multiprecision/cpp_int.hpp>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace beams_test::reference {

using tb_rational = boost::multiprecision::cpp_rational;
using tb_integer = boost::multiprecision::cpp_int;

/// The timing model: t(d) = max(tolerance, relative d); bursts measured longer and gaps
/// shorter by mark_excess (all in ticks).
struct tb_timing {
  tb_rational tolerance = 0, relative = 0, mark_excess = 0;
  tb_rational slack(const tb_rational& d) const {
    const tb_rational r = relative * d;
    return r > tolerance ? r : tolerance;
  }
};

/// A code: bits and symbol durations (ticks).
struct tb_code {
  std::string bits;
  long t1 = 1, t0 = 1;
  long period() const {
    long p = 0;
    for (char b : bits) p += b == '1' ? t1 : t0;
    return p;
  }
  bool has_gap() const { return bits.find('0') != std::string::npos; }
  /// The cyclic runs: burst k (ticks) followed by gap k, starting at some burst. Empty gaps
  /// for an all-ones code (one endless burst, whose length is reported as the period).
  void runs(std::vector<long>& bursts, std::vector<long>& gaps) const {
    bursts.clear();
    gaps.clear();
    const std::size_t n = bits.size();
    if (!has_gap()) {
      bursts.push_back(period());
      return;
    }
    std::size_t start = 0;  // a '1' preceded (cyclically) by a '0'
    while (!(bits[start] == '1' && bits[(start + n - 1) % n] == '0')) ++start;
    for (std::size_t c = 0; c < n;) {
      const char kind = bits[(start + c) % n];
      long length = 0;
      while (c < n && bits[(start + c) % n] == kind) {
        length += kind == '1' ? t1 : t0;
        ++c;
      }
      (kind == '1' ? bursts : gaps).push_back(length);
    }
  }
};

/// Durations of an observation or a measurement: b_1, g_1, ..., g_(n-1), b_n.
struct tb_durations {
  std::vector<tb_rational> bursts, gaps;
};

inline tb_integer tb_floor(const tb_rational& v) {
  tb_integer q = numerator(v) / denominator(v);
  if (q * denominator(v) > numerator(v)) --q;
  return q;
}

/// What the window [tau, tau + width] shows of code c: the ON intervals clipped to it,
/// zero-length pieces dropped, touching pieces merged.
inline tb_durations tb_observe(const tb_code& c, const tb_rational& tau, const tb_rational& width) {
  const long period = c.period();
  const tb_rational end = tau + width;
  const tb_integer first = tb_floor(tau / period) - 1, last = tb_floor(end / period) + 1;
  std::vector<std::pair<tb_rational, tb_rational>> on;
  for (tb_integer p = first; p <= last; ++p) {
    tb_rational at = tb_rational(p * period);
    for (char b : c.bits) {
      const tb_rational next = at + (b == '1' ? c.t1 : c.t0);
      if (b == '1') {
        const tb_rational lo = std::max(at, tau), hi = std::min(next, end);
        if (lo < hi) {
          if (!on.empty() && on.back().second == lo)
            on.back().second = hi;
          else
            on.emplace_back(lo, hi);
        }
      }
      at = next;
    }
  }
  tb_durations o;
  for (std::size_t k = 0; k < on.size(); ++k) {
    o.bursts.push_back(on[k].second - on[k].first);
    if (k > 0) o.gaps.push_back(on[k].first - on[k - 1].second);
  }
  return o;
}

/// A closed interval, unbounded below when `below`.
struct tb_interval {
  tb_rational lo, hi;
  bool below = false;
  bool contains(const tb_rational& v) const { return (below || lo <= v) && v <= hi; }
  bool meets(const tb_interval& o) const {
    return (below || o.hi >= lo) && (o.below || hi >= o.lo);
  }
};

/// Where the receiver accepts term `t` of an n-term observation (t even: burst t/2, odd: gap)
/// for code j at alignment k, under the model.
inline tb_interval tb_acceptance(const std::vector<long>& bursts, const std::vector<long>& gaps,
                                 std::size_t k, std::size_t t, std::size_t n,
                                 const tb_timing& timing) {
  const std::size_t m = bursts.size(), index = (k + t / 2) % m;
  const tb_rational& excess = timing.mark_excess;
  if (t % 2 == 1) {
    const tb_rational g = gaps[index];
    return {g - excess - timing.slack(g), g - excess + timing.slack(g), false};
  }
  const tb_rational b = bursts[index];
  const bool end = t == 0 || t + 1 == n;  // a cut burst: only bounded above
  return {b + excess - timing.slack(b), b + excess + timing.slack(b), end};
}

/// (a) Decoding measured durations: whether code j is consistent with them.
inline bool tb_consistent(const tb_code& j, const tb_durations& measured, const tb_timing& timing) {
  const std::size_t n = measured.bursts.empty() ? 0 : 2 * measured.bursts.size() - 1;
  if (n == 0) return false;
  if (!j.has_gap()) return n == 1;  // an endless burst fits one seen burst, nothing else
  std::vector<long> bursts, gaps;
  j.runs(bursts, gaps);
  for (std::size_t k = 0; k < bursts.size(); ++k) {
    bool all = true;
    for (std::size_t t = 0; t < n && all; ++t) {
      const tb_rational& v = t % 2 == 0 ? measured.bursts[t / 2] : measured.gaps[t / 2];
      all = tb_acceptance(bursts, gaps, k, t, n, timing).contains(v);
    }
    if (all) return true;
  }
  return false;
}

/// (a) The decoded code: the only consistent one, when a gap is seen.
inline std::optional<std::size_t> tb_decode(const std::vector<tb_code>& family,
                                            const tb_durations& measured,
                                            const tb_timing& timing) {
  std::optional<std::size_t> found;
  for (std::size_t j = 0; j < family.size(); ++j)
    if (tb_consistent(family[j], measured, timing)) {
      if (found) return std::nullopt;
      found = j;
    }
  if (measured.gaps.empty()) return std::nullopt;
  return found;
}

/// The measurement interval of term t of a true observation.
inline tb_interval tb_measurement(const tb_durations& truth, std::size_t t, const tb_timing& timing) {
  const tb_rational& excess = timing.mark_excess;
  if (t % 2 == 1) {
    const tb_rational& g = truth.gaps[t / 2];
    return {g - excess - timing.slack(g), g - excess + timing.slack(g), false};
  }
  const tb_rational& x = truth.bursts[t / 2];
  return {x + excess - timing.slack(x), x + excess + timing.slack(x), false};
}

/// Whether some measurement of `truth` the model allows is consistent with code j.
inline bool tb_may_look_like(const tb_code& j, const tb_durations& truth, const tb_timing& timing) {
  const std::size_t n = truth.bursts.empty() ? 0 : 2 * truth.bursts.size() - 1;
  if (n == 0) return false;
  if (!j.has_gap()) return n == 1;
  std::vector<long> bursts, gaps;
  j.runs(bursts, gaps);
  for (std::size_t k = 0; k < bursts.size(); ++k) {
    bool all = true;
    for (std::size_t t = 0; t < n && all; ++t)
      all = tb_measurement(truth, t, timing).meets(tb_acceptance(bursts, gaps, k, t, n, timing));
    if (all) return true;
  }
  return false;
}

/// (b) Robust identification: the true observation shows a gap, and no allowed measurement
/// of it is consistent with any other code (code i itself always is).
inline bool tb_identifies(const std::vector<tb_code>& family, std::size_t i,
                          const tb_durations& truth, const tb_timing& timing) {
  if (truth.gaps.empty()) return false;
  for (std::size_t j = 0; j < family.size(); ++j)
    if (j != i && tb_may_look_like(family[j], truth, timing)) return false;
  return true;
}

inline bool tb_identifies_at(const std::vector<tb_code>& family, std::size_t i,
                             const tb_rational& tau, const tb_rational& width,
                             const tb_timing& timing) {
  return tb_identifies(family, i, tb_observe(family[i], tau, width), timing);
}

/// The visible lengths at which an end burst's test against a bound B + t(B) can flip:
/// x - t(x) = min(x - tolerance, (1 - relative) x) meets it at one of two points.
inline std::vector<tb_rational> tb_flip_lengths(const std::vector<tb_code>& family,
                                                const tb_timing& timing) {
  std::vector<tb_rational> out;
  for (const tb_code& c : family) {
    if (!c.has_gap()) continue;
    std::vector<long> bursts, gaps;
    c.runs(bursts, gaps);
    for (long b : bursts) {
      const tb_rational bound = b + timing.slack(b);
      out.push_back(bound + timing.tolerance);
      out.push_back(bound / (1 - timing.relative));
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

inline tb_rational tb_mod(const tb_rational& v, long period) {
  return v - tb_rational(tb_floor(v / period) * period);
}

/// (c) P_id(i, W | F): the fraction of phases in [0, P_i) whose window identifies i, by
/// judging every cell between cut candidates. With `check_cells`, each cell is also judged at
/// 1/3 and 2/3 of it, and a disagreement throws (the candidates missed a cut).
inline tb_rational tb_p_identify(const std::vector<tb_code>& family, std::size_t i,
                                 const tb_rational& width, const tb_timing& timing,
                                 bool check_cells = false) {
  const tb_code& c = family[i];
  const long period = c.period();
  std::vector<long> boundaries;
  for (long at = 0; const char b : c.bits) boundaries.push_back(at), at += b == '1' ? c.t1 : c.t0;
  const std::vector<tb_rational> flips = tb_flip_lengths(family, timing);
  std::vector<tb_rational> cuts{0, tb_rational(period)};
  for (long e : boundaries) {
    cuts.push_back(tb_mod(e, period));
    cuts.push_back(tb_mod(e - width, period));
    for (const tb_rational& x : flips) {
      cuts.push_back(tb_mod(e - x, period));          // first burst ends at e, visible x
      cuts.push_back(tb_mod(e + x - width, period));  // last burst starts at e, visible x
    }
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  tb_rational kept = 0;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const tb_rational &a = cuts[k], &b = cuts[k + 1];
    const bool verdict = tb_identifies_at(family, i, (a + b) / 2, width, timing);
    if (check_cells && (tb_identifies_at(family, i, (2 * a + b) / 3, width, timing) != verdict ||
                        tb_identifies_at(family, i, (a + 2 * b) / 3, width, timing) != verdict))
      throw std::logic_error("timing_brute: a cell between cut candidates is not constant");
    if (verdict) kept += b - a;
  }
  return kept / period;
}

/// P_id on a plain grid: the midpoints of the cells (k/q, (k+1)/q) of [0, P_i). Equal to
/// tb_p_identify when every cut is a multiple of 1/q (see tb_grid_denominator).
inline tb_rational tb_p_identify_grid(const std::vector<tb_code>& family, std::size_t i,
                                      const tb_rational& width, const tb_timing& timing, long q) {
  const long period = family[i].period();
  long kept = 0;
  for (long k = 0; k < period * q; ++k)
    if (tb_identifies_at(family, i, tb_rational(2 * k + 1, 2 * q), width, timing)) ++kept;
  return tb_rational(kept, period * q);
}

/// A q making every cut candidate of tb_p_identify a multiple of 1/q: the lcm of the
/// denominators of the width and of the flip lengths.
inline long tb_grid_denominator(const std::vector<tb_code>& family, const tb_rational& width,
                                const tb_timing& timing) {
  tb_integer q = denominator(width);
  for (const tb_rational& x : tb_flip_lengths(family, timing)) q = lcm(q, denominator(x));
  if (q > 100000) throw std::invalid_argument("timing_brute: grid too fine");
  return static_cast<long>(q);
}

/// Whether every code of the family is identified at (almost) every phase at this width.
inline bool tb_family_identified(const std::vector<tb_code>& family, const tb_rational& width,
                                 const tb_timing& timing) {
  for (std::size_t i = 0; i < family.size(); ++i)
    if (tb_p_identify(family, i, width, timing) != 1) return false;
  return true;
}

}  // namespace beams_test::reference
