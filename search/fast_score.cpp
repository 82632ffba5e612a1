// Closed-form exact scores on the run structure (docs/model.md section 5), no curve pieces.
//
// Above the longest gap G every window detects, so sigma^2(W) = S3/(6P) + X(W)/(2P) with
// S3 = sum g^3 and X(W) = -sum over gap pairs (i, j) and periods k of h_ij(W - f_ij - kP) <= 0,
// f_ij = (start_j - start_i) mod P, h_ij the bump of curve.cpp supported on (-g_i, g_j).
// - Worst: S3/(6P) is an upper bound, attained where X = 0. If every ON run is at least G
//   long, X = 0 on [G, shortest ON run] (a window that wide starting in a gap ends in the ON
//   run after it), and on its translates by kP.
// - Mean over [A, B]: the integral of h(W - d) over [A, B] is Hc(B - d) - Hc(A - d), Hc the
//   antiderivative of h from -g_i (0 left of the support, g_i^2 g_j^2 / 4 right of it), so
//   summing over k needs one floor division per pair and end, and Hc only at the few
//   arguments inside a support. Over one period this is sum g^3/(6P) - (sum g^2)^2/(8P^2).
// Every value is an integer polynomial in the scaled positions (A, B over a common
// denominator q), overflow checked; anything outside these cases returns nullopt and the
// caller uses the curve engine.
#include "fast_score.hpp"

#include <algorithm>
#include <array>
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
    if (level) {
      r.shortest_on = std::min(r.shortest_on, dur);
    } else {
      r.start[r.ngaps] = at;
      r.length[r.ngaps] = dur;
      ++r.ngaps;
      r.longest_gap = std::max(r.longest_gap, dur);
      const int128 g = dur;
      r.s2 += g * g;
      r.s3 += g * g * g;
    }
    at += dur;
  }
  r.period = at;
  return true;
}

}  // namespace

std::optional<code_score> fast_score(std::uint64_t bits, int length, symbol_ticks durations,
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
