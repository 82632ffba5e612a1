// Turret periods ranked by the worst excess of the lattice variance over the bound.
//
// What the result depends on: over a full cycle of n = P / g turns (g = gcd(P, T), eq. 116)
// the turret visits the coset {r + j g : j = 0..n-1} of the start offset r = tau0 mod g,
// whatever T is. So the worst case over offsets is a function of g alone, one per divisor
// of P: tens of thousands of periods collapse to at most d(P) classes (40 for P = 3696),
// each computed once and shared.
//
// One class at one window W = a / q: in units of 1/(2q) tick the error is x = A - B with
// A = q er(tau) (nonzero only on gap ticks) and B = q |ef| (nonzero only when the tick
// just before the window end is OFF). Per coset we need n, sum x and sum x^2. The sums that
// hold B alone are sums of per-tick tables over the end coset (r + W) mod g, precomputed once
// per class; the gap ticks then correct them (the A terms, the cross term, and phases that
// detect nothing). So one window costs (gap ticks + g) integer operations, not P. Classes and
// window chunks run in parallel; every chunk keeps its own best, and the bests are combined
// in window order with a strict comparison, so the result does not depend on the schedule.
#include "beams/turret.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <map>
#include <numeric>
#include <tuple>
#include <type_traits>

#include "beams/analysis.hpp"
#include "beams/checked.hpp"
#include "beams/error.hpp"
#include "parallel.hpp"

namespace beams {

namespace {

/// Largest window denominator the engine accepts (keeps every sum inside 128 bits).
constexpr std::int64_t max_window_denominator = 1'000'000;
/// Windows per parallel chunk.
constexpr std::size_t windows_per_chunk = 32;

/// a / b > c / d for b, d > 0, exactly (128-bit products, big integers when they overflow).
bool greater(int128 a, int128 b, int128 c, int128 d) {
  constexpr int128 small = int128(1) << 62;
  if (a < small && a > -small && b < small && c < small && c > -small && d < small)
    return a * d > c * b;
  int128 left, right;
  if (!__builtin_mul_overflow(a, d, &left) && !__builtin_mul_overflow(c, b, &right))
    return left > right;
  return to_big_int(a) * to_big_int(d) > to_big_int(c) * to_big_int(b);
}

/// Per-tick tables of one code on [0, P).
struct code_tables {
  ticks period = 0;
  std::vector<std::int32_t> gap_ticks;  ///< OFF ticks, ascending
  std::vector<std::int32_t> entering;   ///< for each gap tick: ticks to the end of its gap
  std::vector<std::int32_t> into_gap;   ///< per tick: ticks since its gap began (0 on ON ticks)
  std::vector<std::uint8_t> off;        ///< per tick: 1 when OFF
  /// Over two periods [0, 2P), so a tick plus a shift below P needs no wrap: into_gap, off,
  /// and into_gap + off (|ef| for an integer window ending right after that tick).
  std::vector<std::int32_t> into_gap2, end_whole2;
  std::vector<std::uint8_t> off2;
};

code_tables make_tables(const code& c) {
  code_tables t;
  const ticks period = c.period();
  t.period = period;
  t.into_gap.assign(period, 0);
  t.off.assign(period, 0);
  std::vector<std::pair<std::int32_t, std::int32_t>> gaps;
  ticks time = c.origin();
  for (const run& r : c.runs()) {
    if (!r.on) {
      for (ticks k = 0; k < r.duration; ++k) {
        auto m = static_cast<std::int32_t>((time + k) % period);
        t.off[m] = 1;
        t.into_gap[m] = static_cast<std::int32_t>(k);
        gaps.emplace_back(m, static_cast<std::int32_t>(r.duration - k));
      }
    }
    time += r.duration;
  }
  for (ticks copy = 0; copy < 2; ++copy)
    for (ticks m = 0; m < period; ++m) {
      t.into_gap2.push_back(t.into_gap[m]);
      t.off2.push_back(t.off[m]);
      t.end_whole2.push_back(t.into_gap[m] + t.off[m]);
    }
  std::sort(gaps.begin(), gaps.end());
  for (auto [m, e] : gaps) {
    t.gap_ticks.push_back(m);
    t.entering.push_back(e);
  }
  return t;
}

/// A window as a / q with q >= 1, plus where its end falls: the tick just before the end of
/// [tau, tau + W] is tau + shift (mod P), and the end lies phi / q ticks into that tick.
struct window_position {
  std::int64_t a = 0, q = 1;
  ticks shift = 0;       // floor((a - 1) / q) mod P
  std::int64_t phi = 0;  // a - q floor((a - 1) / q), in [1, q]
};

window_position position_of(const rational& w, ticks period) {
  window_position p;
  p.a = static_cast<std::int64_t>(numerator(w));
  p.q = static_cast<std::int64_t>(denominator(w));
  if (p.a == 0) return p;
  // a = W q <= 1000 P q <= 10^15 (positions_of's limits): int64 throughout.
  std::int64_t whole = (p.a - 1) / p.q;
  p.shift = whole % period;
  p.phi = p.a - p.q * whole;
  return p;
}

/// The running worst of one class over a chunk of windows, in scaled integers:
/// value = num / (4 den) ticks^2, |bias| = bias_num / (2 bias_den) ticks. The doubles are
/// num / den and bias_num / bias_den, used only to skip exact comparisons that cannot win.
struct running_worst {
  bool found = false;
  int128 num = 0, den = 1;
  double approx = 0;
  std::size_t window_index = 0;
  ticks offset = 0;
  int128 bias_num = 0, bias_den = 1;
  double bias_approx = 0;
};

/// Relative margin of the floating-point prefilter: far above the few ulps of error in
/// num / den computed in double, so a value it skips is certainly smaller.
constexpr double prefilter_margin = 1e-9;

/// A quick deterministic approximation of x (relative error a few ulps), for the prefilter.
inline double approximate(std::int64_t x) {
  return static_cast<double>(x);
}
inline double approximate(int128 x) {
  if (x >= INT64_MIN && x <= INT64_MAX) return static_cast<double>(static_cast<std::int64_t>(x));
  return static_cast<double>(x);
}

/// Whether num / den (nonnegative) beats the best so far (best_approx ~ best_num / best_den),
/// exactly: the floating-point test settles clear cases, the exact one near-ties.
template <class Int>
bool beats(Int num, Int den, int128 best_num, int128 best_den, double best_approx) {
  const double scaled = best_approx * approximate(den);
  const double value = approximate(num);
  if (value < scaled * (1 - prefilter_margin)) return false;
  if (value > scaled * (1 + prefilter_margin) && value > 0) return true;
  constexpr int128 small = int128(1) << 62;
  if (num < small && den < small && best_num < small && best_den < small)  // all nonnegative here
    return int128(num) * best_den > best_num * int128(den);
  return greater(num, den, best_num, best_den);
}

/// One class g of one code: the gap ticks grouped by coset (residue mod g), and per-coset
/// sums of the end tables into_gap, into_gap^2 and off.
struct class_layout {
  ticks g = 1;
  std::int64_t coset_size = 0;
  std::int64_t longest_gap = 0;
  std::vector<std::size_t> begin;  ///< coset r holds gap ticks [begin[r], begin[r + 1])
  std::vector<std::int32_t> tick, entering;
  std::vector<int128> sum_into, sum_into2;
  std::vector<std::int64_t> sum_off;
};

class_layout make_layout(const code_tables& t, ticks g) {
  class_layout l;
  l.g = g;
  l.coset_size = t.period / g;
  l.begin.assign(g + 1, 0);
  l.sum_into.assign(g, 0);
  l.sum_into2.assign(g, 0);
  l.sum_off.assign(g, 0);
  for (std::int32_t m : t.gap_ticks) ++l.begin[m % g + 1];
  for (ticks r = 0; r < g; ++r) l.begin[r + 1] += l.begin[r];
  l.tick.resize(t.gap_ticks.size());
  l.entering.resize(t.gap_ticks.size());
  std::vector<std::size_t> fill(l.begin.begin(), l.begin.end() - 1);
  for (std::size_t i = 0; i < t.gap_ticks.size(); ++i) {
    const std::int32_t m = t.gap_ticks[i];
    const std::size_t k = fill[m % g]++;
    l.tick[k] = m;
    l.entering[k] = t.entering[i];
    l.longest_gap = std::max<std::int64_t>(l.longest_gap, t.entering[i]);
    // into_gap < P <= 10^6 over <= 10^6 ticks: sums below 10^12 and 10^18, in int128.
    l.sum_into[m % g] += t.into_gap[m];
    l.sum_into2[m % g] += int128(t.into_gap[m]) * t.into_gap[m];
    l.sum_off[m % g] += 1;
  }
  return l;
}

/// The per-coset sums over end ticks of B = q into_gap + phi off and of B^2, for one (q, phi).
template <class Int>
struct end_sums {
  std::int64_t q = 0, phi = 0;
  std::vector<Int> first, second;
};

/// Evaluates the windows [first, last) of `positions` for one class, with sums in `Int`.
/// Per phase |x| <= X = q G (G the longest gap), so |sum x| <= n X, sum x^2 <= n X^2 and
/// the variance numerator n sum x^2 - (sum x)^2 <= n^2 X^2; the gap-tick corrections stay
/// within 3 n X^2. int128 always suffices for P <= 10^6 ticks and q <= 10^6 (n^2 X^2 <=
/// 10^36); the caller picks int64 when 4 n^2 X^2 < 2^62.
template <class Int>
running_worst evaluate_chunk(const code_tables& t, const class_layout& l,
                             const std::vector<window_position>& positions, std::size_t first,
                             std::size_t last, turret_metric metric) {
  running_worst best;
  const ticks g = l.g;
  const std::int32_t* into2 = t.into_gap2.data();
  const std::int32_t* end_whole = t.end_whole2.data();
  const std::uint8_t* off2 = t.off2.data();
  end_sums<Int> ends;
  for (std::size_t wi = first; wi < last; ++wi) {
    const window_position& w = positions[wi];
    if (w.a == 0) continue;  // W = 0 detects nothing
    const std::int64_t q = w.q, a = w.a, phi = w.phi;
    const ticks shift = w.shift;
    if (ends.q != q || ends.phi != phi) {
      ends.q = q;
      ends.phi = phi;
      ends.first.resize(g);
      ends.second.resize(g);
      // q, phi <= 10^6, sum_into <= 10^12, sum_into2 <= 10^18: each int128 product is below
      // 10^30; the results are sums of B and B^2 over a coset, n X and n X^2, which fit Int.
      for (ticks s = 0; s < g; ++s) {
        ends.first[s] = static_cast<Int>(q * l.sum_into[s] + int128(phi) * l.sum_off[s]);
        ends.second[s] =
            static_cast<Int>(int128(q) * q * l.sum_into2[s] + int128(2 * q) * phi * l.sum_into[s] +
                             int128(phi) * phi * l.sum_off[s]);
      }
    }
    const ticks end_shift = shift % g;
    const Int q2 = static_cast<Int>(q) * q;
    // The sums of coset r: n detected turns, s1 = sum x, s2 = sum x^2 (A = q er, B = q |ef|,
    // x = A - B), from the end-tick sums corrected by the coset's gap ticks.
    auto coset = [&](ticks r, auto all_detected, auto whole_window) {
      // c1 sums at most n <= 10^6 terms of at most X = q G <= 10^12: below 10^18 < 2^63.
      std::int64_t c1 = 0, undetected = 0;
      Int c2 = 0;
      for (std::size_t k = l.begin[r]; k < l.begin[r + 1]; ++k) {
        const ticks m = l.tick[k] + shift;  // < 2P
        std::int64_t big_a, big_b;
        if constexpr (whole_window) {  // q = phi = 1
          big_a = l.entering[k];
          big_b = end_whole[m];
        } else {
          big_a = q * l.entering[k];
          big_b = q * into2[m] + phi * off2[m];
        }
        if (all_detected || big_a < a) {  // detected: the first ON time starts inside the window
          c1 += big_a;
          c2 += static_cast<Int>(big_a) * (big_a - 2 * big_b);
        } else {
          c1 += big_b;
          c2 -= static_cast<Int>(big_b) * big_b;
          ++undetected;
        }
      }
      ticks s = r + end_shift;
      if (s >= g) s -= g;
      return std::tuple<std::int64_t, Int, Int>{l.coset_size - undetected, c1 - ends.first[s],
                                                c2 + ends.second[s]};
    };
    // n s2 and s1^2 are at most n^2 X^2 <= 10^36 < 2^127 (int64 only when 4 n^2 X^2 < 2^62).
    auto numerator_of = [&](Int n, Int s1, Int s2) {
      return metric == turret_metric::variance ? n * s2 - s1 * s1 : s2;
    };
    // n^2 q^2 <= 10^24.
    auto denominator_of = [&](Int n) {
      return metric == turret_metric::variance ? n * n * q2 : n * q2;
    };
    auto offer = [&](Int num, Int den, ticks r) {
      if (!best.found || beats(num, den, best.num, best.den, best.approx)) {
        best.found = true;
        best.num = num;
        best.den = den;
        best.approx = approximate(num) / approximate(den);
        best.window_index = wi;
        best.offset = r;
      }
    };
    auto offer_bias = [&](Int bias_num, Int bias_den) {
      if (beats(bias_num, bias_den, best.bias_num, best.bias_den, best.bias_approx)) {
        best.bias_num = bias_num;
        best.bias_den = bias_den;
        best.bias_approx = approximate(bias_num) / approximate(bias_den);
      }
    };
    if (a > q * l.longest_gap) {  // q G <= 10^12
      // Every turn detects, so every coset has the same n and denominator: the best coset
      // of this window is the largest numerator (the first one on ties).
      const Int n = l.coset_size;
      Int top = -1, top_bias = -1;
      ticks top_offset = 0;
      for (ticks r = 0; r < g; ++r) {
        auto [count, s1, s2] = q == 1 ? coset(r, std::true_type{}, std::true_type{})
                                      : coset(r, std::true_type{}, std::false_type{});
        const Int num = numerator_of(n, s1, s2);
        if (num > top) {
          top = num;
          top_offset = r;
        }
        const Int bias = s1 < 0 ? -s1 : s1;
        if (bias > top_bias) top_bias = bias;
      }
      offer(top, denominator_of(n), top_offset);
      offer_bias(top_bias, n * q);
    } else {
      for (ticks r = 0; r < g; ++r) {
        auto [count, s1, s2] = q == 1 ? coset(r, std::false_type{}, std::true_type{})
                                      : coset(r, std::false_type{}, std::false_type{});
        if (count == 0) continue;
        const Int n = count;
        offer(numerator_of(n, s1, s2), denominator_of(n), r);
        offer_bias(s1 < 0 ? -s1 : s1, n * q);
      }
    }
  }
  return best;
}

/// Whether the int64 kernel is safe for the windows [first, last) of a class.
bool fits_int64(const class_layout& l, const std::vector<window_position>& positions,
                std::size_t first, std::size_t last) {
  std::int64_t q = 1;
  for (std::size_t k = first; k < last; ++k) q = std::max(q, positions[k].q);
  const long double x = static_cast<long double>(q) * std::max<std::int64_t>(l.longest_gap, 1);
  const long double n = static_cast<long double>(l.coset_size);
  return 4 * n * n * x * x < 0x1p62L;
}

/// Checks the windows for the engine and turns them into end positions.
std::vector<window_position> positions_of(const code& c, const std::vector<rational>& windows) {
  std::vector<window_position> positions;
  for (const rational& w : windows) {
    if (w < 0) throw input_error(fmt::format("invalid window '{}': must be >= 0", to_string(w)));
    if (denominator(w) > max_window_denominator)
      throw input_error(fmt::format("invalid window '{}': denominator above {}", to_string(w),
                                    max_window_denominator));
    if (w > rational(1000) * c.period())
      throw input_error(fmt::format("invalid window '{}': above 1000 code periods", to_string(w)));
    positions.push_back(position_of(w, c.period()));
  }
  return positions;
}

void check_code(const code& c) {
  if (c.period() > max_turret_code_period)
    throw input_error(
        fmt::format("code '{}': period {} ticks is above the turret engine's {} ticks", c.label(),
                    c.period(), max_turret_code_period));
}

/// The worst case of one class, chunks evaluated by `for_chunks` (serial or parallel).
template <class ForChunks>
lattice_worst worst_of_class(const code& c, const code_tables& t, ticks g,
                             const std::vector<rational>& windows, turret_metric metric,
                             ForChunks&& for_chunks) {
  const std::vector<window_position> positions = positions_of(c, windows);
  const class_layout layout = make_layout(t, g);
  const std::size_t chunks = (positions.size() + windows_per_chunk - 1) / windows_per_chunk;
  std::vector<running_worst> bests(chunks);
  for_chunks(chunks, [&](std::size_t k) {
    const std::size_t first = k * windows_per_chunk,
                      last = std::min(positions.size(), first + windows_per_chunk);
    bests[k] = fits_int64(layout, positions, first, last)
                   ? evaluate_chunk<std::int64_t>(t, layout, positions, first, last, metric)
                   : evaluate_chunk<int128>(t, layout, positions, first, last, metric);
  });
  running_worst best;
  for (const running_worst& b : bests) {  // in window order: the earliest of equal values wins
    if (!b.found) continue;
    if (!best.found || greater(b.num, b.den, best.num, best.den)) {
      best.found = true;
      best.num = b.num;
      best.den = b.den;
      best.approx = b.approx;
      best.window_index = b.window_index;
      best.offset = b.offset;
    }
    if (greater(b.bias_num, b.bias_den, best.bias_num, best.bias_den)) {
      best.bias_num = b.bias_num;
      best.bias_den = b.bias_den;
      best.bias_approx = b.bias_approx;
    }
  }
  lattice_worst result;
  result.gcd = g;
  result.turns = c.period() / g;
  result.detected = best.found;
  const rational bound = variance_bound(c);
  if (!best.found) {
    result.excess = -1;
    return result;
  }
  result.value = rational(to_big_int(best.num), 4 * to_big_int(best.den));
  result.excess = bound > 0 ? rational(result.value / bound - 1) : rational(0);
  result.window = windows[best.window_index];
  result.offset = best.offset;
  result.worst_bias = rational(to_big_int(best.bias_num), 2 * to_big_int(best.bias_den));
  return result;
}

std::vector<rational> default_windows(const code& c) {
  std::vector<rational> windows;
  for (ticks w = c.longest_gap(); w <= c.longest_gap() + c.period(); ++w)
    windows.push_back(rational(w));
  return windows;
}

}  // namespace

const char* to_string(turret_metric metric) {
  return metric == turret_metric::variance ? "variance" : "mse";
}

lattice_worst worst_lattice_excess(const code& c, ticks g, const std::vector<rational>& windows,
                                   turret_metric metric) {
  check_code(c);
  if (g < 1 || c.period() % g != 0)
    throw input_error(
        fmt::format("invalid class g = {}: must divide the code period {}", g, c.period()));
  const code_tables t = make_tables(c);
  return worst_of_class(c, t, g, windows, metric, [](std::size_t chunks, auto&& body) {
    for (std::size_t k = 0; k < chunks; ++k) body(k);
  });
}

turret_ranking rank_turret_periods(const turret_options& options, const run_control& control) {
  if (options.codes.empty())
    throw input_error(fmt::format("invalid {}: no code given", param("codes")));
  if (options.turret_periods.empty()) throw input_error("invalid turret periods: none given");
  if (static_cast<std::int64_t>(options.turret_periods.size()) > max_turret_periods)
    throw input_error(fmt::format("invalid turret periods: {} given, at most {}",
                                  options.turret_periods.size(), max_turret_periods));
  for (ticks t : options.turret_periods)
    if (t < 1) throw input_error(fmt::format("invalid turret period '{}': must be >= 1 tick", t));
  for (const code& c : options.codes) check_code(c);

  turret_ranking ranking;
  ranking.threshold = options.threshold;
  ranking.metric = options.metric;
  for (const code& c : options.codes) {
    ranking.windows.push_back(options.windows ? sweep_windows(*options.windows)
                                              : default_windows(c));
    positions_of(c, ranking.windows.back());  // validates before any work starts
  }

  std::vector<ticks> periods = options.turret_periods;
  std::sort(periods.begin(), periods.end());
  periods.erase(std::unique(periods.begin(), periods.end()), periods.end());

  // The distinct work: one class per code and distinct gcd(P, T).
  const std::size_t code_count = options.codes.size();
  std::map<std::pair<std::size_t, ticks>, std::size_t> class_index;
  for (std::size_t ci = 0; ci < code_count; ++ci)
    for (ticks t : periods)
      class_index.emplace(std::pair{ci, std::gcd(options.codes[ci].period(), t)}, 0);
  std::vector<std::pair<std::size_t, ticks>> work;
  for (auto& [key, index] : class_index) {
    index = work.size();
    work.push_back(key);
  }

  std::uint64_t total = 0;
  for (auto [ci, g] : work)
    total += (ranking.windows[ci].size() + windows_per_chunk - 1) / windows_per_chunk;
  progress_meter meter(control, "turret", total);
  std::vector<code_tables> tables(code_count);
  ranking.classes.resize(work.size());
  auto compute = [&] {
    tbb::parallel_for(std::size_t(0), code_count,
                      [&](std::size_t ci) { tables[ci] = make_tables(options.codes[ci]); });
    tbb::parallel_for(std::size_t(0), work.size(), [&](std::size_t k) {
      if (control.stopped()) return;
      auto [ci, g] = work[k];
      ranking.classes[k] =
          worst_of_class(options.codes[ci], tables[ci], g, ranking.windows[ci], options.metric,
                         [&](std::size_t chunks, auto&& body) {
                           tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t j) {
                             if (control.stopped()) return;
                             body(j);
                             meter.add();
                           });
                         });
      ranking.classes[k].code_index = ci;
    });
  };
  detail::with_worker_limit(control, compute);
  if (control.stopped()) {
    ranking.partial = true;
    ranking.partial_reason = fmt::format(
        "interrupted after {} of {} blocks of windows: no period is ranked", meter.done(), total);
    return ranking;
  }

  // Order the classes by excess once, so periods compare by an integer key.
  std::vector<std::size_t> by_excess(work.size());
  std::iota(by_excess.begin(), by_excess.end(), 0);
  std::stable_sort(by_excess.begin(), by_excess.end(), [&](std::size_t x, std::size_t y) {
    return ranking.classes[x].excess < ranking.classes[y].excess;
  });
  std::vector<std::size_t> key(work.size());
  for (std::size_t k = 0; k < by_excess.size(); ++k) {
    bool tie =
        k > 0 && ranking.classes[by_excess[k]].excess == ranking.classes[by_excess[k - 1]].excess;
    key[by_excess[k]] = tie ? key[by_excess[k - 1]] : k;
  }

  // Group the periods by their tuple of classes; the worst class of a group is its result.
  std::map<std::vector<std::size_t>, std::size_t> group_index;
  std::vector<std::size_t> period_group(periods.size());
  for (std::size_t pi = 0; pi < periods.size(); ++pi) {
    std::vector<std::size_t> tuple(code_count);
    for (std::size_t ci = 0; ci < code_count; ++ci)
      tuple[ci] = class_index.at({ci, std::gcd(options.codes[ci].period(), periods[pi])});
    auto [it, fresh] = group_index.emplace(tuple, ranking.groups.size());
    if (fresh) {
      turret_group g;
      g.classes = tuple;
      g.worst_class = tuple[0];
      for (std::size_t k : tuple) {
        if (key[k] > key[g.worst_class]) g.worst_class = k;  // ties keep the lower code index
        if (ranking.classes[k].worst_bias > g.worst_bias)
          g.worst_bias = ranking.classes[k].worst_bias;
      }
      g.excess = ranking.classes[g.worst_class].excess;
      g.first_period = periods[pi];
      // A period passes only when every code is detected at all: "no detection" is no pass.
      g.passes = g.excess < options.threshold;
      for (std::size_t k : tuple) g.passes = g.passes && ranking.classes[k].detected;
      ranking.groups.push_back(std::move(g));
    }
    ++ranking.groups[it->second].periods;
    period_group[pi] = it->second;
  }
  // Order the groups (by excess, then first period) and renumber.
  std::vector<std::size_t> order(ranking.groups.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    const turret_group &a = ranking.groups[x], &b = ranking.groups[y];
    return std::tie(key[a.worst_class], a.first_period) <
           std::tie(key[b.worst_class], b.first_period);
  });
  std::vector<std::size_t> new_index(order.size());
  std::vector<turret_group> sorted_groups;
  for (std::size_t k = 0; k < order.size(); ++k) {
    new_index[order[k]] = k;
    sorted_groups.push_back(std::move(ranking.groups[order[k]]));
  }
  ranking.groups = std::move(sorted_groups);

  std::vector<std::size_t> rows(periods.size());
  std::iota(rows.begin(), rows.end(), 0);
  auto period_key = [&](std::size_t pi) {
    return key[ranking.groups[new_index[period_group[pi]]].worst_class];
  };
  std::sort(rows.begin(), rows.end(), [&](std::size_t x, std::size_t y) {
    return std::pair(period_key(x), periods[x]) < std::pair(period_key(y), periods[y]);
  });
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::size_t pi = rows[k];
    const turret_group& g = ranking.groups[new_index[period_group[pi]]];
    turret_period_result p;
    p.turret_period = periods[pi];
    p.group = new_index[period_group[pi]];
    p.worst_class = g.worst_class;
    p.excess = g.excess;
    p.rank =
        (k > 0 && period_key(pi) == period_key(rows[k - 1])) ? ranking.periods.back().rank : k + 1;
    p.passes = g.passes;
    if (p.passes) ++ranking.passing;
    ranking.periods.push_back(std::move(p));
  }
  return ranking;
}

}  // namespace beams
