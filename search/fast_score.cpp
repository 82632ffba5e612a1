// Closed-form exact scores on the run structure (docs/model.md section 5), no curve pieces.
//
// Above the longest gap G, sigma^2(W) = S3/(6P) + X(W)/(2P), X a sum of bumps h_ij over the
// gap pairs (i, j) and the periods.
// - Worst: S3/(6P), attained on [G, shortest ON run] + kP when every ON run is at least G.
// - Mean over [A, B]: F(B) - F(A), F the sum of the bumps' antiderivatives. Each splits into
//   a step (summed over all periods and pairs in closed form by one pointer walk over the
//   sorted gap starts) and a part that is zero outside the bump (evaluated only at the few
//   pairs that a window of width A or B, modulo P, joins: a second walk).
// Every value is an integer polynomial in the scaled positions (A, B over a common
// denominator q), overflow checked: 64 bits first, 128 on overflow. Anything outside these
// cases returns nullopt and the caller uses the curve engine. The version before issue 19,
// fast_score_baseline at the end of this file, is kept for the bench and the tests only.
#include "fast_score.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <deque>
#include <limits>
#include <numeric>
#include <vector>

#include "beams/checked.hpp"

namespace beams::search::detail {

namespace {

/// A polynomial in c of degree <= 4, int128 coefficients (checked arithmetic).
struct poly {
  std::array<int128, 5> c{};
};
poly operator+(const poly& a, const poly& b) {
  poly r;
  for (int k = 0; k < 5; ++k) r.c[k] = checked_add(a.c[k], b.c[k]);
  return r;
}
poly operator-(const poly& a, const poly& b) {
  poly r;
  for (int k = 0; k < 5; ++k) r.c[k] = checked_sub(a.c[k], b.c[k]);
  return r;
}
poly operator*(const poly& a, const poly& b) {
  poly r;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; i + j < 5; ++j)
      if (a.c[i] != 0 && b.c[j] != 0)
        r.c[i + j] = checked_add(r.c[i + j], checked_mul(a.c[i], b.c[j]));
  return r;
}
poly scaled(int128 s, const poly& a) {
  poly r;
  for (int k = 0; k < 5; ++k) r.c[k] = checked_mul(s, a.c[k]);
  return r;
}
poly constant(int128 v) {
  poly r;
  r.c[0] = v;
  return r;
}
const poly c_var{{0, 1, 0, 0, 0}};

int128 evaluate(const poly& p, int128 x) {
  int128 r = p.c[4];
  for (int k = 3; k >= 0; --k) r = checked_add(checked_mul(r, x), p.c[k]);
  return r;
}

/// 72 Hc(c) for one bump shape (g_i, g_j), piecewise on the cuts -g_i, 0, g_j - g_i, g_j.
struct bump_integral {
  ticks gi = 0, gj = 0;
  std::vector<ticks> from;    ///< sub-interval starts, ascending (the last one ends at gj)
  std::vector<poly> antider;  ///< 12 * integral from 0 of 6h, on each sub-interval
  std::vector<int128> base;   ///< 72 Hc at each sub-interval start
  int128 total = 0;           ///< 72 Hc(g_j) = 18 g_i^2 g_j^2
};

bump_integral make_bump_integral(ticks gi, ticks gj) {
  bump_integral b;
  b.gi = gi;
  b.gj = gj;
  std::array<ticks, 4> cuts{-gi, 0, gj - gi, gj};
  std::sort(cuts.begin(), cuts.end());
  const poly g_i = constant(gi);
  // 6 F(s, c) = 6 g_i c s + 3 (g_i - c) s^2 - 2 s^3, the antiderivative in s of 6 (g_i - s)(s + c).
  auto six_f = [&](const poly& s) {
    return scaled(6 * int128(gi), c_var * s) + scaled(3, (g_i - c_var) * s * s) -
           scaled(2, s * s * s);
  };
  int128 acc = 0;
  for (int k = 0; k + 1 < 4; ++k) {
    const ticks lo = cuts[k], hi = cuts[k + 1];
    if (lo == hi) continue;
    const ticks twice_mid = lo + hi;
    const poly lower = twice_mid < 0 ? scaled(-1, c_var) : poly{};
    const poly upper = twice_mid < 2 * (gj - gi) ? g_i : constant(gj) - c_var;
    const poly six_h = six_f(upper) - six_f(lower);  // degree 3
    poly q;                                          // 12 * integral_0^c six_h
    for (int j = 0; j < 4; ++j) q.c[j + 1] = checked_mul(six_h.c[j], int128(12 / (j + 1)));
    b.from.push_back(lo);
    b.antider.push_back(q);
    b.base.push_back(acc);
    acc = checked_add(acc, checked_sub(evaluate(q, hi), evaluate(q, lo)));
  }
  b.total = acc;
  return b;
}

int128 floor_div(int128 a, int128 b) {  // b > 0
  int128 r = a / b;
  return r - (a % b < 0 ? 1 : 0);
}
int128 ceil_div(int128 a, int128 b) {
  return -floor_div(-a, b);
}

struct run_structure {
  ticks period = 0, longest_gap = 0, shortest_on = std::numeric_limits<ticks>::max();
  int128 s2 = 0, s3 = 0;
  int ngaps = 0;
  std::array<ticks, max_length> start{}, length{};
};

/// Adds one run of `duration` ticks starting at `at` to a run structure (run_structure or
/// code_runs): an ON run's length, or a gap's start, length and powers.
template <class Runs>
void add_run(Runs& r, bool on, ticks duration, ticks at) {
  if (on) {
    r.shortest_on = std::min(r.shortest_on, duration);
    return;
  }
  r.start[r.ngaps] = at;
  r.length[r.ngaps] = duration;
  ++r.ngaps;
  r.longest_gap = std::max(r.longest_gap, duration);
  const int128 g = duration;
  r.s2 += g * g;
  r.s3 += g * g * g;
}

/// The runs of `bits` (MSB first, cyclic), rotated to start at a gap. False without both symbols.
bool read_runs(std::uint64_t bits, int length, symbol_ticks d, run_structure& r) {
  auto symbol = [&](int k) {
    return (bits >> (length - 1 - ((k % length + length) % length))) & 1;
  };
  int first = -1;
  for (int k = 0; k < length; ++k)
    if (symbol(k) == 0 && symbol(k - 1) == 1) {
      first = k;
      break;
    }
  if (first < 0) return false;
  ticks at = 0;
  int k = 0;
  while (k < length) {
    const auto level = symbol(first + k);
    int n = 0;
    while (k < length && symbol(first + k) == level) ++k, ++n;
    const ticks dur = static_cast<ticks>(n) * (level ? d.t1 : d.t0);
    add_run(r, level != 0, dur, at);
    at += dur;
  }
  r.period = at;
  return true;
}

/// run_structure without clearing its arrays (only the first ngaps entries are read).
struct code_runs {
  ticks period = 0, longest_gap = 0, shortest_on = std::numeric_limits<ticks>::max();
  int128 s2 = 0, s3 = 0;
  int ngaps = 0;
  std::array<ticks, max_length> start, length;
};

/// read_runs with word operations: the same runs, gaps and sums.
bool read_runs_fast(std::uint64_t bits, int length, symbol_ticks d, code_runs& r) {
  const std::uint64_t mask = length == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << length) - 1;
  bits &= mask;
  if (bits == 0 || bits == mask) return false;
  // Symbol k (MSB first) is bit length - 1 - k, so symbol k - 1 is the bit above, cyclically.
  const std::uint64_t previous = (bits >> 1) | ((bits & 1) << (length - 1));
  const std::uint64_t gap_starts = previous & ~bits & mask;
  const int first = std::countl_zero(gap_starts) - (64 - length);
  std::uint64_t w = first == 0 ? bits : ((bits << first) | (bits >> (length - first))) & mask;
  w <<= 64 - length;  // symbol `first` in the top bit
  ticks at = 0;
  int left = length;
  while (left > 0) {
    const bool on = (w >> 63) != 0;
    const int n = std::min(on ? std::countl_one(w) : std::countl_zero(w), left);
    const ticks dur = static_cast<ticks>(n) * (on ? d.t1 : d.t0);
    add_run(r, on, dur, at);
    at += dur;
    left -= n;
    w = n >= 64 ? 0 : w << n;
  }
  r.period = at;
  return true;
}

/// Exact conversion, without the two-limb detour when the value fits 64 bits.
big_int to_big(int128 v) {
  if (v >= std::numeric_limits<std::int64_t>::min() &&
      v <= std::numeric_limits<std::int64_t>::max())
    return big_int(static_cast<std::int64_t>(v));
  return to_big_int(v);
}

/// 72 q^4 Hhat(y / q) for one bump shape (g_i, g_j) and one scale q: the antiderivative Hc
/// less its step T [y >= 0], zero outside (-g_i q, g_j q); on each piece an integer
/// polynomial in y of degree 4. The coefficients in 128 bits, and in 64 when they fit.
struct scaled_bump {
  ticks gi = 0, gj = 0;
  int128 q = 0;
  int pieces = 0;
  std::array<int128, 3> from{};                 ///< piece starts (scaled), ascending
  std::array<std::array<int128, 5>, 3> coef{};  ///< per piece, the coefficients of y^0..y^4
  std::array<std::int64_t, 3> from64{};
  std::array<std::array<std::int64_t, 5>, 3> coef64{};
  bool overflow = false;  ///< the scaling overflowed 128 bits: no closed form
  bool fits64 = false;    ///< from64 and coef64 hold the same values
};

bool fits_int64(int128 v) {
  return v >= std::numeric_limits<std::int64_t>::min() &&
         v <= std::numeric_limits<std::int64_t>::max();
}

scaled_bump make_scaled_bump(ticks gi, ticks gj, int128 q) {
  scaled_bump s;
  s.gi = gi;
  s.gj = gj;
  s.q = q;
  try {
    const bump_integral b = make_bump_integral(gi, gj);
    std::array<int128, 5> qpow{1, q, 0, 0, 0};
    for (int k = 2; k < 5; ++k) qpow[k] = checked_mul(qpow[k - 1], q);
    s.pieces = static_cast<int>(b.from.size());
    s.fits64 = true;
    for (int k = 0; k < s.pieces; ++k) {
      const poly& p = b.antider[k];
      // 72 Hc(c) = base + p(c) - p(from) on the piece; the step is b.total from 0 on.
      const int128 c0 = checked_sub(checked_sub(b.base[k], evaluate(p, b.from[k])),
                                    b.from[k] >= 0 ? b.total : int128(0));
      s.coef[k][0] = checked_mul(c0, qpow[4]);
      for (int j = 1; j < 5; ++j) s.coef[k][j] = checked_mul(p.c[j], qpow[4 - j]);
      s.from[k] = checked_mul(int128(b.from[k]), q);
      for (int j = 0; j < 5; ++j) {
        s.fits64 = s.fits64 && fits_int64(s.coef[k][j]);
        s.coef64[k][j] = static_cast<std::int64_t>(s.coef[k][j]);
      }
      s.fits64 = s.fits64 && fits_int64(s.from[k]);
      s.from64[k] = static_cast<std::int64_t>(s.from[k]);
    }
  } catch (const overflow_error&) {
    s.overflow = true;
  }
  return s;
}

/// 72 q^4 Hhat(y / q), for -g_i q < y < g_j q, in T (overflow_error when T is too narrow).
template <class T>
T scaled_hhat(const scaled_bump& s, T y) {
  if (s.overflow) beams::detail::throw_overflow("bump scaling");
  if constexpr (sizeof(T) == 16) {
    int k = s.pieces - 1;
    while (k > 0 && y < s.from[k]) --k;
    const std::array<int128, 5>& c = s.coef[k];
    int128 v = c[4];
    for (int j = 3; j >= 0; --j) v = checked_add(checked_mul(v, y), c[j]);
    return v;
  } else {
    if (!s.fits64) beams::detail::throw_overflow("bump scaling");
    int k = s.pieces - 1;
    while (k > 0 && y < s.from64[k]) --k;
    const std::array<std::int64_t, 5>& c = s.coef64[k];
    T v = c[4];
    for (int j = 3; j >= 0; --j) v = checked_add(checked_mul(v, y), c[j]);
    return v;
  }
}

/// scaled_bump, remembered per thread (a pool meets few gap-length pairs). A deque, so that
/// the references a code holds stay valid while it adds shapes; trimmed between codes only.
std::deque<scaled_bump>& scaled_bump_cache() {
  thread_local std::deque<scaled_bump> cache;
  return cache;
}
const scaled_bump& cached_scaled_bump(ticks gi, ticks gj, int128 q) {
  std::deque<scaled_bump>& cache = scaled_bump_cache();
  for (auto s = cache.rbegin(); s != cache.rend(); ++s)  // the current pool's shapes come last
    if (s->gi == gi && s->gj == gj && s->q == q) return *s;
  cache.push_back(make_scaled_bump(gi, gj, q));
  return cache.back();
}

/// The exact rational s3 / (6P), the worst over a range, remembered per thread: a pool has
/// few distinct (s3, P), and a copy costs less than a reduction.
const rational& cached_worst(int128 s3, int128 P) {
  struct entry {
    int128 s3 = -1, period = 0;
    rational worst;
  };
  thread_local std::array<entry, 64> cache;
  entry& e = cache[static_cast<std::size_t>((s3 ^ (s3 >> 17) ^ (P << 3)) & 63)];
  if (e.s3 != s3 || e.period != P) {
    e.worst = rational(to_big(s3), to_big(6 * P));
    e.s3 = s3;
    e.period = P;
  }
  return e.worst;
}

/// T narrowed from int128 (overflow_error when it does not fit).
template <class T>
T narrow(int128 v) {
  if constexpr (sizeof(T) < 16)
    if (!fits_int64(v)) beams::detail::throw_overflow("narrowing");
  return static_cast<T>(v);
}

/// The ends of the range as x = m P q + r, 0 <= r < P q (scaled).
struct range_ends {
  int128 m_a, r_a, m_b, r_b;
};

/// 72 q^4 (F(B) - F(A)) of docs/model.md section 5 for the code `r`, in T arithmetic
/// (overflow_error when T is too narrow): the step sums and the bumps met, by two pointer
/// walks over the gaps lifted over two periods. steps_factor = 18 q^4.
template <class T>
int128 scaled_bump_integral(const code_runs& r, int128 q, int128 steps_factor,
                            const range_ends& ends) {
  const int n = r.ngaps;
  const T Pq = narrow<T>(checked_mul(int128(r.period), q));
  std::array<T, 2 * max_length> lifted_start, lifted_end;
  std::array<T, 2 * max_length + 1> g2_before;
  std::array<int, max_length> length_id;  // index of the gap's length among the code's
  std::array<ticks, max_length> lengths;  // the code's distinct gap lengths
  int distinct = 0;
  g2_before[0] = 0;
  for (int k = 0; k < 2 * n; ++k) {
    const int j = k < n ? k : k - n;
    const T g = r.length[j];
    lifted_start[k] = checked_add(checked_mul(T(r.start[j]), narrow<T>(q)), k < n ? T(0) : Pq);
    lifted_end[k] = checked_add(lifted_start[k], checked_mul(g, narrow<T>(q)));
    g2_before[k + 1] = checked_add(g2_before[k], checked_mul(g, g));
  }
  for (int i = 0; i < n; ++i) {
    int id = 0;
    while (id < distinct && lengths[id] != r.length[i]) ++id;
    if (id == distinct) lengths[distinct++] = r.length[i];
    length_id[i] = id;
  }
  std::array<const scaled_bump*, max_length * max_length> shapes;
  std::fill_n(shapes.begin(), distinct * distinct, nullptr);
  auto shape = [&](int i, int j) -> const scaled_bump& {
    const scaled_bump*& s = shapes[length_id[i] * distinct + length_id[j]];
    if (!s) s = &cached_scaled_bump(r.length[i], r.length[j], q);
    return *s;
  };
  // At one end's r: `steps` = sum_i g_i^2 (sum of g_j^2 over f_ij > r), `bumps` = the sum of
  // 72 q^4 Hhat over the pairs whose bump holds r.
  auto walk = [&](T rr, T& steps, T& bumps) {
    steps = 0;
    bumps = 0;
    int after = 0, overlap = 0;
    for (int i = 0; i < n; ++i) {
      const T lo = checked_add(lifted_start[i], rr), hi = checked_add(lifted_end[i], rr);
      // The gaps j (lifted k in [i, i + n)) with f_ij = start_k - start_i > r.
      while (lifted_start[after] <= lo) ++after;
      steps = checked_add(
          steps, checked_mul(g2_before[i + 1] - g2_before[i], g2_before[i + n] - g2_before[after]));
      // The lifted gaps k meeting (lo, hi): windows of width r from gap i ending in gap k.
      while (lifted_end[overlap] <= lo) ++overlap;
      for (int k = overlap; k < 2 * n && lifted_start[k] < hi; ++k)
        bumps =
            checked_add(bumps, scaled_hhat<T>(shape(i, k < n ? k : k - n), lo - lifted_start[k]));
    }
  };
  T steps_a, bumps_a, steps_b, bumps_b;
  walk(narrow<T>(ends.r_a), steps_a, bumps_a);
  walk(narrow<T>(ends.r_b), steps_b, bumps_b);
  // steps_factor ((m_b - m_a) s2^2 - (steps_b - steps_a)) + (bumps_b - bumps_a).
  const int128 steps = checked_sub(checked_mul(ends.m_b - ends.m_a, checked_mul(r.s2, r.s2)),
                                   int128(checked_sub(steps_b, steps_a)));
  return checked_add(checked_mul(steps_factor, steps), int128(checked_sub(bumps_b, bumps_a)));
}

/// x / d for 0 <= x, 0 < d, in 64 bits when both fit.
int128 quotient(int128 x, int128 d) {
  if (fits_int64(x) && fits_int64(d))
    return static_cast<std::int64_t>(x) / static_cast<std::int64_t>(d);
  return x / d;
}

}  // namespace

closed_form_scorer::closed_form_scorer(int length, symbol_ticks durations,
                                       const std::optional<window_range>& window)
    : length_(length), durations_(durations), windowed_(window.has_value()) {
  if (!window) return;
  const rational &from = window->from, &to = window->to;
  if (!(from < to)) return;
  const big_int q_big = boost::multiprecision::lcm(denominator(from), denominator(to));
  constexpr std::int64_t limit = std::int64_t{1} << 40;
  if (q_big > limit || to > limit / 4) return;
  const big_int a_big = numerator(from) * (q_big / denominator(from)),
                b_big = numerator(to) * (q_big / denominator(to));
  if (b_big > big_int(std::int64_t{1} << 62)) return;
  q_ = static_cast<std::int64_t>(q_big);
  a_ = static_cast<std::int64_t>(a_big);
  b_ = static_cast<std::int64_t>(b_big);
  usable_ = true;
  try {
    const int128 q3 = checked_mul(checked_mul(q_, q_), q_);
    steps_factor_ = checked_mul(int128(18), checked_mul(q3, q_));
    mean_num_ = checked_mul(checked_mul(int128(24), q3), b_ - a_);
    mean_den_ = checked_mul(checked_mul(int128(144), q3), b_ - a_);
  } catch (const overflow_error&) {  // a code's closed forms overflow as well, or need big_int
  }
}

std::optional<code_score> closed_form_scorer::operator()(std::uint64_t bits) const {
  if (length_ < 2 || length_ > max_length) return std::nullopt;
  code_runs r;
  if (!read_runs_fast(bits, length_, durations_, r)) return std::nullopt;
  // X = 0 at W = G only when every ON run is at least G (else the curve engine finds the worst).
  if (r.shortest_on < r.longest_gap) return std::nullopt;
  const int128 P = r.period, G = r.longest_gap;
  try {
    if (!windowed_) {  // one period [G, G + P]
      return code_score{cached_worst(r.s3, P),
                        rational(to_big(checked_sub(checked_mul(4 * P, r.s3), 3 * r.s2 * r.s2)),
                                 to_big(24 * P * P))};
    }
    if (!usable_) return std::nullopt;
    const int128 q = q_, a = a_, b = b_;
    if (a < checked_mul(G, q)) return std::nullopt;  // the range starts below the longest gap
    const int128 Pq = checked_mul(P, q);
    // The curve engine's own range limit (it refuses what lies beyond it).
    if (b - a > checked_mul(int128(max_curve_periods), Pq)) return std::nullopt;
    range_ends ends;
    ends.m_a = quotient(a, Pq);
    ends.r_a = a - ends.m_a * Pq;
    ends.m_b = quotient(b, Pq);
    ends.r_b = b - ends.m_b * Pq;

    // Worst: some W in [A, B] congruent to a point of [G, shortest ON] modulo P, i.e. an
    // integer k with a - S q <= k P q <= b - G q; both bounds lie within a period of m P q.
    const int128 k_lo = ends.m_a + (ends.r_a > checked_mul(int128(r.shortest_on), q) ? 1 : 0);
    const int128 k_hi = ends.m_b - (ends.r_b < G * q ? 1 : 0);
    if (k_lo > k_hi) return std::nullopt;

    // Mean: sigma = 72 q^4 (F(B) - F(A)), in 64 bits when they suffice.
    if (!steps_factor_) return std::nullopt;  // 18 q^4 overflows 128 bits
    std::deque<scaled_bump>& cache = scaled_bump_cache();
    if (cache.size() > 256) cache.clear();
    int128 sigma;
    try {
      sigma = scaled_bump_integral<std::int64_t>(r, q, *steps_factor_, ends);
    } catch (const overflow_error&) {
      sigma = scaled_bump_integral<int128>(r, q, *steps_factor_, ends);
    }
    // mean = S3/(6P) - sigma / (144 q^3 P (b - a)).
    rational mean;
    try {
      if (!mean_num_ || !mean_den_) beams::detail::throw_overflow("mean");
      mean = rational(to_big(checked_sub(checked_mul(*mean_num_, r.s3), sigma)),
                      to_big(checked_mul(*mean_den_, P)));
    } catch (const overflow_error&) {  // only the quotient's parts: exact in big integers
      const big_int big_span = to_big_int(b - a), big_q = to_big_int(q),
                    big_q3 = big_q * big_q * big_q;
      mean = rational(24 * big_q3 * big_span * to_big_int(r.s3) - to_big_int(sigma),
                      144 * big_q3 * to_big_int(P) * big_span);
    }
    return code_score{cached_worst(r.s3, P), std::move(mean)};
  } catch (const overflow_error&) {
    return std::nullopt;
  }
}

std::optional<code_score> fast_score(std::uint64_t bits, int length, symbol_ticks durations,
                                     const std::optional<window_range>& window) {
  return closed_form_scorer(length, durations, window)(bits);
}

// The closed forms before issue 19, unchanged: the baseline for the bench and the tests.

namespace {

/// bump_integral, remembered per thread (a search meets few gap-length pairs).
const bump_integral& cached_bump_integral(ticks gi, ticks gj) {
  thread_local std::vector<bump_integral> cache;
  for (const bump_integral& b : cache)
    if (b.gi == gi && b.gj == gj) return b;
  if (cache.size() > 64) cache.clear();
  cache.push_back(make_bump_integral(gi, gj));
  return cache.back();
}

/// 72 q^4 Hc(n / q), for -g_i q < n < g_j q.
int128 scaled_hc(const bump_integral& b, int128 n, int128 q, const std::array<int128, 5>& qpow) {
  std::size_t k = b.from.size() - 1;
  while (k > 0 && n < int128(b.from[k]) * q) --k;
  const poly& p = b.antider[k];
  // q^4 p(n/q) = sum p_j n^j q^(4-j).
  int128 at_n = 0;
  for (int j = 4; j >= 1; --j)
    at_n = checked_add(checked_mul(at_n, n), checked_mul(p.c[j], qpow[4 - j]));
  at_n = checked_mul(at_n, n);
  const int128 at_from = evaluate(p, b.from[k]);
  return checked_add(checked_mul(checked_sub(b.base[k], at_from), qpow[4]), at_n);
}

}  // namespace

std::optional<code_score> fast_score_baseline(std::uint64_t bits, int length,
                                              symbol_ticks durations,
                                              const std::optional<window_range>& window) {
  if (length < 2 || length > max_length) return std::nullopt;
  run_structure r;
  if (!read_runs(bits, length, durations, r)) return std::nullopt;
  const int128 P = r.period, G = r.longest_gap;
  try {
    code_score out;
    const bool on_covers_gap = r.shortest_on >= r.longest_gap;
    if (!window) {
      // One period [G, G + P]: X = 0 at W = G when every ON run is at least G.
      if (!on_covers_gap) return std::nullopt;
      out.worst = rational(to_big_int(r.s3), to_big_int(6 * P));
      out.mean = rational(to_big_int(checked_sub(checked_mul(4 * P, r.s3), 3 * r.s2 * r.s2)),
                          to_big_int(24 * P * P));
      return out;
    }
    const rational &from = window->from, &to = window->to;
    if (from < r.longest_gap || !(from < to)) return std::nullopt;
    // The curve engine's own range limits (it refuses what lies beyond them).
    if (to - from > rational(max_curve_periods) * r.period) return std::nullopt;
    const big_int q_big = boost::multiprecision::lcm(denominator(from), denominator(to));
    constexpr std::int64_t limit = std::int64_t{1} << 40;
    if (q_big > limit || to > limit / 4) return std::nullopt;
    const int128 q = static_cast<std::int64_t>(q_big);
    const big_int a_big = numerator(from) * (q_big / denominator(from)),
                  b_big = numerator(to) * (q_big / denominator(to));
    if (b_big > big_int(std::int64_t{1} << 62)) return std::nullopt;
    const int128 a = static_cast<std::int64_t>(a_big), b = static_cast<std::int64_t>(b_big);
    const int128 Pq = checked_mul(P, q);

    // Worst: some W in [A, B] congruent to a point of [G, shortest ON] modulo P.
    if (!on_covers_gap) return std::nullopt;
    const int128 k_lo = ceil_div(checked_sub(a, checked_mul(int128(r.shortest_on), q)), Pq);
    const int128 k_hi = floor_div(checked_sub(b, checked_mul(G, q)), Pq);
    if (k_lo > k_hi) return std::nullopt;
    out.worst = rational(to_big_int(r.s3), to_big_int(6 * P));

    // Mean: sigma = sum over pairs and ends of 72 q^4 sum_k Hc(x - f - kP), up to a constant
    // that cancels between the two ends.
    std::array<int128, 5> qpow{1, q, 0, 0, 0};
    for (int k = 2; k < 5; ++k) qpow[k] = checked_mul(qpow[k - 1], q);
    int128 sigma = 0;
    const bump_integral* shape_ptr = nullptr;
    for (int i = 0; i < r.ngaps; ++i) {
      for (int j = 0; j < r.ngaps; ++j) {
        if (!shape_ptr || shape_ptr->gi != r.length[i] || shape_ptr->gj != r.length[j])
          shape_ptr = &cached_bump_integral(r.length[i], r.length[j]);
        const bump_integral& shape = *shape_ptr;
        const ticks f0 = r.start[j] - r.start[i];
        const int128 fq = (f0 < 0 ? f0 + r.period : f0) * q;
        const int128 giq = r.length[i] * q, gjq = r.length[j] * q;
        const int128 total_q4 = checked_mul(shape.total, qpow[4]);
        for (int end = 0; end < 2; ++end) {
          const int128 x = end ? b : a;
          const int128 v0 = x - fq - gjq;
          const int128 count = floor_div(v0, Pq);
          int128 part = checked_mul(total_q4, count);
          for (int128 v = v0 - count * Pq + gjq - Pq; v > -giq; v -= Pq)
            part = checked_add(part, scaled_hc(shape, v, q, qpow));
          sigma = end ? checked_add(sigma, part) : checked_sub(sigma, part);
        }
      }
    }
    // mean = S3/(6P) - sigma / (144 q^3 P (b - a)).
    const big_int span = to_big_int(b - a), q3 = to_big_int(qpow[3]);
    out.mean = rational(24 * q3 * span * to_big_int(r.s3) - to_big_int(sigma),
                        144 * q3 * to_big_int(P) * span);
    return out;
  } catch (const overflow_error&) {
    return std::nullopt;
  }
}

}  // namespace beams::search::detail
