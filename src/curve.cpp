// The exact piecewise sigma^2(W) (docs/model.md section 4).
//
// With E[e] = 0 (always), sigma^2(W) = (S3(W)/3 + X(W)) / (2 D(W)) where, over the gaps g,
// S3 = sum min(g, W)^3 collects the squared errors of windows starting or ending in a gap,
// D = P - sum max(0, g - W) is the detected length, and X <= 0 is the integral of er * ef
// over windows that start in a gap i and end in a gap j. For one pair (i, j) whose starts
// lie d apart, X gets -h(W - d), a bump supported on (-g_i, g_j):
//   h(c) = integral of (g_i - s)(s + c) ds over s in [max(0, -c), min(g_i, g_j - c)],
// a piecewise cubic in c. So 6 * numerator is a sum of integer polynomials on intervals
// with integer ends. One sweep over the interval ends, in increasing W, carries the sum in
// coordinates local to the current end (y = W - x): adding a change is four additions, and
// moving on is one Taylor shift per distinct end. All in 128-bit integers, overflow checked.
#include "beams/curve.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "beams/analysis.hpp"
#include "beams/error.hpp"
#include "polynomial.hpp"

namespace beams {

namespace {

constexpr int label_kinds = 5;  // B, C, D, E, and "unequal gap lengths"
constexpr char label_letters[] = "BCDE?";

/// One polynomial piece of the curve on [from, to): with y = W - from,
/// sigma^2 = num6(y) / (12 (den0 + den1 y)).
struct raw_piece {
  ticks from, to;
  cubic num6;
  int128 den0, den1;
  std::array<int, label_kinds> active;  // slanted parts of each kind present inside
};

/// A change of the summed polynomials at some W = x, in local coordinates y = W - x.
struct change {
  cubic num6;
  int128 den0 = 0, den1 = 0;
};

/// The changes of one bump shape (a pair of gap lengths) at its interval ends c.
struct shape_point {
  ticks c;
  change delta;
  int negative_kind = 0, positive_kind = 0;  // slanted parts starting (+1) or ending (-1)
};

struct bump_copy {
  ticks d;
  bool same_gap;
};

struct bump_shape {
  ticks gi, gj;
  std::vector<shape_point> points;
  std::vector<bump_copy> copies;  // where this shape occurs in the range, sorted by d
};

/// 6 h(c) on the sub-intervals of (-g_i, g_j) where its integration limits are affine, turned
/// into the changes at the sub-interval ends.
std::vector<shape_point> bump_points(ticks gi, ticks gj) {
  std::array<ticks, 4> cuts{-gi, 0, gj - gi, gj};
  std::sort(cuts.begin(), cuts.end());
  const cubic c_var{{0, 1, 0, 0}}, gi_const{{gi, 0, 0, 0}};
  // F(s, c) = 6 * antiderivative in s of (g_i - s)(s + c) = 6 g_i c s + 3 (g_i - c) s^2 - 2 s^3.
  // gi <= 10^8, so 6 gi fits in ticks; the cubic arithmetic itself is checked.
  auto antiderivative = [&](const cubic& s) {
    return int128(6 * gi) * (c_var * s) + 3 * ((gi_const - c_var) * s * s) - 2 * (s * s * s);
  };
  std::vector<shape_point> points;
  cubic previous{};       // num6 contribution (-6h) on the sub-interval left of the current end
  int previous_kind = 0;  // -1: c < 0 part, +1: c >= 0 part, 0: outside the support
  for (int k = 0; k < 4; ++k) {
    ticks a = cuts[k];
    if (k + 1 < 4 && cuts[k + 1] == a) continue;
    cubic next{};
    int next_kind = 0;
    if (k + 1 < 4) {
      ticks b = cuts[k + 1], twice_mid = a + b;
      cubic lower = twice_mid < 0 ? cubic{{0, -1, 0, 0}} : cubic{};
      cubic upper = twice_mid < 2 * (gj - gi) ? gi_const : cubic{{gj, -1, 0, 0}};
      next = cubic{} - (antiderivative(upper) - antiderivative(lower));
      next_kind = twice_mid < 0 ? -1 : 1;
    }
    shape_point point{a, {shifted(next - previous, -a)}};
    point.negative_kind = (next_kind < 0) - (previous_kind < 0);
    point.positive_kind = (next_kind > 0) - (previous_kind > 0);
    points.push_back(point);
    previous = next;
    previous_kind = next_kind;
  }
  return points;
}

/// bump_points, remembered per thread: a search scores many codes with the same gap lengths.
const std::vector<shape_point>& cached_bump_points(ticks gi, ticks gj) {
  thread_local std::vector<std::pair<std::pair<ticks, ticks>, std::vector<shape_point>>> cache;
  for (const auto& [key, points] : cache)
    if (key.first == gi && key.second == gj) return points;
  if (cache.size() > 64) cache.clear();
  cache.emplace_back(std::pair{gi, gj}, bump_points(gi, gj));
  return cache.back().second;
}

ticks floor_div(ticks a, ticks b) {
  return a / b - ((a % b != 0) && ((a < 0) != (b < 0)));
}

/// An explicit change at W = at (the gaps' own terms S3 and D).
struct located_change {
  ticks at;
  change delta;
};

/// Sweeps the changes in increasing W and emits the pieces covering [lo, hi), lo < hi.
class sweep {
 public:
  sweep(ticks lo, ticks period) : at_(lo) {
    acc_.from = lo;
    acc_.num6 = cubic{};
    acc_.den0 = period;
    acc_.den1 = 0;
    acc_.active = {};
  }

  /// Applies `delta`, given in coordinates local to `x`, where x <= the current position
  /// before the sweep starts, or x == the current position after moving there.
  void apply(ticks x, const change& delta) {
    const ticks back = x - at_;  // <= 0
    if (back == 0) {
      acc_.num6 += delta.num6;
    } else {
      acc_.num6 += shifted(delta.num6, back);
    }
    acc_.den0 =
        checked_add(acc_.den0, checked_add(delta.den0, checked_mul(delta.den1, int128(-back))));
    acc_.den1 += delta.den1;
  }
  void count(int kind, int change) { acc_.active[kind] += change; }

  /// Ends the current piece at x (> position) and moves there.
  void move_to(ticks x, std::vector<raw_piece>& out) {
    if (x == at_) return;
    acc_.to = x;
    out.push_back(acc_);
    const ticks step = x - at_;
    acc_.num6 = shifted(acc_.num6, -step);
    acc_.den0 = checked_add(acc_.den0, checked_mul(acc_.den1, int128(step)));
    acc_.from = x;
    at_ = x;
  }
  ticks position() const { return at_; }

 private:
  ticks at_;
  raw_piece acc_;
};

/// Refuses, before any work, a curve that would combine more than max_curve_gap_pairs gap
/// pairs: pair (i, j) has a copy for each period its bump (-g_i, g_j) meets [lo, hi), at most
/// (hi - lo + 2 G) / P + 1 of them (G the longest gap).
void check_curve_size(const code& c, ticks lo, ticks hi) {
  // gaps <= P / 2 <= 5 * 10^7 and copies <= max_curve_periods + 4 (hi - lo is checked by the
  // caller): gaps^2 < 2.5 * 10^15 and the comparison below never overflows.
  const std::int64_t gaps = static_cast<std::int64_t>(c.gaps().size());
  const std::int64_t copies = (hi - lo + 2 * c.longest_gap()) / c.period() + 1;
  if (gaps > 0 && gaps * gaps > max_curve_gap_pairs / copies)
    throw input_error(
        fmt::format("code of {} runs with {} gaps is too long for an exact curve over [{}, {}]: "
                    "{} gap pairs x {} copies, at most {} allowed (cost grows as gaps^2)",
                    c.runs().size(), gaps, lo, hi, gaps * gaps, copies, max_curve_gap_pairs));
}

/// The curve's polynomial pieces covering [lo, hi), lo < hi.
std::vector<raw_piece> build_pieces(const code& c, ticks lo, ticks hi) {
  check_curve_size(c, lo, hi);
  const ticks period = c.period();
  const auto& gaps = c.gaps();

  // The gaps' own terms: 2 min(g, W)^3 in num6 and -(g - W)^+ in D change at W = 0 and W = g.
  std::vector<located_change> explicit_changes;
  for (const gap& g : gaps) {
    const int128 len = g.length;
    explicit_changes.push_back({0, {cubic{{0, 0, 0, 2}}, -len, 1}});
    // At W = g: 2 W^3 becomes 2 g^3; in y = W - g that is a change of -(2 y^3 + 6 g y^2 + 6 g^2 y).
    explicit_changes.push_back({g.length,
                                {cubic{{0, checked_mul(int128(-6), checked_mul(len, len)),
                                        checked_mul(int128(-6), len), -2}},
                                 0, -1}});
  }
  std::sort(explicit_changes.begin(), explicit_changes.end(),
            [](const located_change& a, const located_change& b) { return a.at < b.at; });

  // The bumps, grouped by shape (pair of gap lengths), with their copies meeting (lo, hi).
  const std::size_t blocks = c.runs().size() / c.primitive_runs();
  const std::size_t block_gaps = std::max<std::size_t>(1, blocks == 0 ? 1 : gaps.size() / blocks);
  std::vector<bump_shape> shapes;
  for (std::size_t i = 0; i < gaps.size(); ++i) {
    for (std::size_t j = 0; j < gaps.size(); ++j) {
      const ticks gi = gaps[i].length, gj = gaps[j].length;
      auto shape = std::find_if(shapes.begin(), shapes.end(),
                                [&](const bump_shape& s) { return s.gi == gi && s.gj == gj; });
      if (shape == shapes.end()) {
        shapes.push_back({gi, gj, cached_bump_points(gi, gj), {}});
        shape = shapes.end() - 1;
      }
      // Gap starts lie in [0, P) and lo <= to < 2^61 (checked by the caller), so every tick
      // position below (first + k P, d - gi, d + c) stays below 2^62.
      const ticks first = ((gaps[j].start - gaps[i].start) % period + period) % period;
      const bool same_gap = i % block_gaps == j % block_gaps;
      ticks k = std::max<ticks>(i == j ? 1 : 0, floor_div(lo - gj - first, period) + 1);
      for (ticks d = first + k * period; d - gi < hi; d += period)
        shape->copies.push_back({d, same_gap});
    }
  }
  for (bump_shape& s : shapes)
    std::sort(s.copies.begin(), s.copies.end(),
              [](const bump_copy& a, const bump_copy& b) { return a.d < b.d; });

  // Merge the sorted streams: the explicit changes, and each (shape, point) over its copies.
  struct stream {
    const bump_shape* shape;
    const shape_point* point;
    std::size_t next;
  };
  std::vector<stream> streams;
  for (const bump_shape& s : shapes)
    for (const shape_point& p : s.points) streams.push_back({&s, &p, 0});
  std::size_t next_explicit = 0;
  const ticks none = std::numeric_limits<ticks>::max();
  auto stream_at = [&](const stream& s) {
    return s.next < s.shape->copies.size() ? s.shape->copies[s.next].d + s.point->c : none;
  };

  sweep state(lo, period);
  std::vector<raw_piece> pieces;
  while (true) {
    ticks x = next_explicit < explicit_changes.size() ? explicit_changes[next_explicit].at : none;
    for (const stream& s : streams) x = std::min(x, stream_at(s));
    if (x >= hi) break;
    if (x > state.position()) state.move_to(x, pieces);
    for (; next_explicit < explicit_changes.size() && explicit_changes[next_explicit].at == x;
         ++next_explicit)
      state.apply(x, explicit_changes[next_explicit].delta);
    for (stream& s : streams) {
      while (stream_at(s) == x) {
        const bump_copy& copy = s.shape->copies[s.next++];
        state.apply(x, s.point->delta);
        const bool equal = s.shape->gi == s.shape->gj;
        state.count(equal ? (copy.same_gap ? 2 : 0) : 4, s.point->negative_kind);
        state.count(equal ? (copy.same_gap ? 3 : 1) : 4, s.point->positive_kind);
      }
    }
  }
  state.move_to(hi, pieces);
  return pieces;
}

std::string case_label(const raw_piece& piece) {
  bool partial = piece.den1 != 0;  // some windows of this width lie inside a gap
  std::string kinds;
  for (int k = 0; k < label_kinds; ++k)
    if (piece.active[k] > 0) kinds += label_letters[k];
  return beams::case_label(kinds, partial);
}

// ---- worst case -------------------------------------------------------------------------

/// sigma^2 at local coordinate y of a piece.
rational value_at(const raw_piece& piece, const rational& y) {
  return evaluate(piece.num6, y) / (12 * (to_rational(piece.den0) + to_rational(piece.den1) * y));
}

long double value_at(const raw_piece& piece, long double y) {
  return evaluate(piece.num6, y) / (12.0L * (static_cast<long double>(piece.den0) +
                                             static_cast<long double>(piece.den1) * y));
}

/// A point where the maximum may be, known exactly or (cubic critical points) numerically.
/// Positions are local to the piece (y = W - piece.from).
struct candidate {
  enum class kind { rational_point, surd_point, numeric_point } type;
  long double approx;
  long double y_approx;
  std::size_t piece;
  rational y;  // rational_point
};

/// The maximising root of num6' on a constant-denominator piece: (-c2 - sqrt(D)) / (3 c3).
exact_real surd_root(const cubic& p) {
  big_int disc =
      to_big_int(p.c[2]) * to_big_int(p.c[2]) - 3 * to_big_int(p.c[3]) * to_big_int(p.c[1]);
  rational scale = rational(-1) / (3 * to_rational(p.c[3]));
  return exact_real(scale * to_rational(p.c[2]), scale, disc);
}

exact_real evaluate_exact(const cubic& p, const exact_real& x) {
  exact_real r = to_rational(p.c[3]);
  for (int k = 2; k >= 0; --k) r = r * x + exact_real(to_rational(p.c[k]));
  return r;
}

/// Local maxima of num6/den inside (u, v) when den is not constant: the roots where the
/// cubic slope numerator S = num6' den - num6 den' goes from + to -. The roots of S' split
/// (u, v) into intervals where S is monotone, so each sign change is found by bisection.
void numeric_maxima(const raw_piece& piece, long double u, long double v,
                    std::vector<long double>& out) {
  const long double d0 = static_cast<long double>(piece.den0),
                    d1 = static_cast<long double>(piece.den1);
  std::array<long double, 4> n;
  for (int k = 0; k < 4; ++k) n[k] = static_cast<long double>(piece.num6.c[k]);
  const std::array<long double, 4> slope_c{n[1] * d0 - n[0] * d1, 2 * n[2] * d0,
                                           3 * n[3] * d0 + n[2] * d1, 2 * n[3] * d1};
  auto slope = [&](long double y) {
    return slope_c[0] + y * (slope_c[1] + y * (slope_c[2] + y * slope_c[3]));
  };
  // S' = a y^2 + b y + c.
  const long double a = 3 * slope_c[3], b = 2 * slope_c[2], c = slope_c[1];
  std::vector<long double> ends{u};
  if (a != 0) {
    long double disc = b * b - 4 * a * c;
    if (disc > 0) {
      long double r1 = (-b - std::sqrt(disc)) / (2 * a), r2 = (-b + std::sqrt(disc)) / (2 * a);
      for (long double r : {std::min(r1, r2), std::max(r1, r2)})
        if (r > u && r < v) ends.push_back(r);
    }
  } else if (b != 0) {
    long double r = -c / b;
    if (r > u && r < v) ends.push_back(r);
  }
  ends.push_back(v);
  for (std::size_t k = 0; k + 1 < ends.size(); ++k) {
    long double lo = ends[k], hi = ends[k + 1];
    if (!(slope(lo) > 0 && slope(hi) < 0)) continue;
    for (int it = 0; it < 200 && lo < hi; ++it) {
      long double m = (lo + hi) / 2;
      if (m == lo || m == hi) break;
      (slope(m) > 0 ? lo : hi) = m;
    }
    out.push_back((lo + hi) / 2);
  }
}

curve_extreme find_worst(const std::vector<raw_piece>& pieces, const rational& from,
                         const rational& to) {
  // Piece ends with a constant denominator (every window detects, den = P) compare by num6
  // alone, exactly, in 128-bit integers. Everything else is a candidate checked exactly later.
  bool have_integer = false;
  int128 best_num6 = 0;
  ticks best_at = 0;
  std::size_t best_piece = 0;
  std::vector<candidate> others;
  std::vector<long double> roots;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const raw_piece& p = pieces[k];
    const bool first = k == 0, last = k + 1 == pieces.size();
    const bool clipped_lo = first && from != p.from, clipped_hi = last && to != p.to;
    const ticks length = p.to - p.from;
    auto consider_end = [&](bool clipped, const rational& clip, ticks local) {
      const ticks at = p.from + local;
      if (clipped ? clip == 0 : at == 0) return;  // W = 0 detects nothing
      if (!clipped && p.den1 == 0) {
        int128 value = local == 0 ? p.num6.c[0] : evaluate(p.num6, int128(local));
        if (!have_integer || value > best_num6) {
          have_integer = true;
          best_num6 = value;
          best_at = at;
          best_piece = k;
        }
        return;
      }
      rational y = clipped ? rational(clip - p.from) : rational(local);
      long double yl = to_double(y);
      others.push_back({candidate::kind::rational_point, value_at(p, yl), yl, k, y});
    };
    consider_end(clipped_lo, from, 0);
    if (last) consider_end(clipped_hi, to, length);
    // Interior critical points, in local coordinates within (u, v).
    const long double u = clipped_lo ? to_double(from - p.from) : 0.0L;
    const long double v = clipped_hi ? to_double(to - p.from) : static_cast<long double>(length);
    const cubic& n = p.num6;
    if (p.den1 == 0) {
      if (n.c[3] != 0) {
        int128 disc = checked_sub(checked_mul(n.c[2], n.c[2]),
                                  checked_mul(checked_mul(int128(3), n.c[3]), n.c[1]));
        if (disc > 0) {
          long double r =
              (-static_cast<long double>(n.c[2]) - std::sqrt(static_cast<long double>(disc))) /
              (3.0L * static_cast<long double>(n.c[3]));
          if (r > u && r < v)
            others.push_back({candidate::kind::surd_point, value_at(p, r), r, k, {}});
        }
      } else if (n.c[2] < 0) {
        long double r =
            -static_cast<long double>(n.c[1]) / (2.0L * static_cast<long double>(n.c[2]));
        if (r > u - 1 && r < v + 1) {
          rational ry = -to_rational(n.c[1]) / (2 * to_rational(n.c[2]));
          others.push_back({candidate::kind::rational_point, value_at(p, r), r, k, ry});
        }
      }
    } else {
      roots.clear();
      numeric_maxima(p, u, v, roots);
      for (long double r : roots)
        others.push_back({candidate::kind::numeric_point, value_at(p, r), r, k, {}});
    }
  }

  curve_extreme worst;
  bool have_best = false;
  auto take = [&](const exact_real& value, const exact_real& where) {
    int cmp = have_best ? compare(value, worst.value) : 1;
    if (cmp > 0 || (cmp == 0 && where < worst.where)) {
      worst.value = value;
      worst.where = where;
      have_best = true;
    }
  };
  if (have_integer)
    take(rational(to_big_int(best_num6), 12 * to_big_int(pieces[best_piece].den0)),
         rational(best_at));
  long double best_approx = have_best ? static_cast<long double>(worst.value.to_double())
                                      : -std::numeric_limits<long double>::infinity();
  for (const candidate& cand : others) best_approx = std::max(best_approx, cand.approx);
  const long double tolerance = 1e-9L * std::fabs(best_approx) + 1e-300L;
  long double numeric_best = -std::numeric_limits<long double>::infinity(), numeric_where = 0;
  for (const candidate& cand : others) {
    if (cand.approx < best_approx - tolerance) continue;
    const raw_piece& p = pieces[cand.piece];
    // The exact local range of the piece, for checking that an interior point is inside.
    const rational u = cand.piece == 0 ? rational(from - p.from) : rational(0);
    const rational v =
        cand.piece + 1 == pieces.size() ? rational(to - p.from) : rational(p.to - p.from);
    switch (cand.type) {
      case candidate::kind::rational_point:
        if (cand.y >= u && cand.y <= v) take(value_at(p, cand.y), rational(cand.y + p.from));
        break;
      case candidate::kind::surd_point: {
        exact_real r = surd_root(p.num6);
        if (r <= exact_real(u) || r >= exact_real(v)) break;
        take(evaluate_exact(p.num6, r) * exact_real(1 / (12 * to_rational(p.den0))),
             r + exact_real(rational(p.from)));
        break;
      }
      case candidate::kind::numeric_point:
        if (cand.approx > numeric_best) {
          numeric_best = cand.approx;
          numeric_where = cand.y_approx + p.from;
        }
        break;
    }
  }
  assert(have_best || numeric_best > -std::numeric_limits<long double>::infinity());
  worst.approx = worst.value.to_double();
  worst.where_approx = worst.where.to_double();
  if (numeric_best > -std::numeric_limits<long double>::infinity() &&
      (!have_best || numeric_best > static_cast<long double>(worst.approx) - tolerance)) {
    worst.exact = false;
    worst.approx = static_cast<double>(numeric_best);
    worst.where_approx = static_cast<double>(numeric_where);
    // As the header says: value and where are then the rationals nearest the numeric maximum
    // (the doubles' exact values), not the best exact candidate found elsewhere.
    worst.value = rational(worst.approx);
    worst.where = rational(worst.where_approx);
  }
  return worst;
}

// ---- mean -------------------------------------------------------------------------------

curve_mean find_mean(const std::vector<raw_piece>& pieces, const rational& from,
                     const rational& to) {
  curve_mean mean;
  if (from == to) {
    mean.value = value_at(pieces.front(), rational(from - pieces.front().from));
    mean.approx = to_double(mean.value);
    return mean;
  }
  int128 whole_sum = 0;  // 12 * integral of num6 over whole constant-denominator pieces
  int128 whole_den = 0;
  rational exact_sum = 0;
  long double numeric_sum = 0;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const raw_piece& p = pieces[k];
    const bool clipped_lo = k == 0 && from != p.from,
               clipped_hi = k + 1 == pieces.size() && to != p.to;
    if (p.den1 == 0 && !clipped_lo && !clipped_hi) {
      assert(whole_den == 0 || whole_den == p.den0);
      whole_den = p.den0;
      whole_sum = checked_add(whole_sum, twelve_times_integral(p.num6, p.to - p.from));
      continue;
    }
    const rational u = clipped_lo ? rational(from - p.from) : rational(0);
    const rational v = clipped_hi ? rational(to - p.from) : rational(p.to - p.from);
    if (p.den1 == 0) {
      exact_sum += integral(p.num6, u, v) / (12 * to_rational(p.den0));
      continue;
    }
    // num6 / (12 (d0 + d1 y)): with t = y - a, a = -d0/d1, den = d1 t and num6 = sum q_j t^j.
    mean.exact = false;
    const long double d0 = static_cast<long double>(p.den0), d1 = static_cast<long double>(p.den1);
    std::array<long double, 4> q;
    for (int j = 0; j < 4; ++j) q[j] = static_cast<long double>(p.num6.c[j]);
    const long double a = -d0 / d1;
    for (int i = 0; i < 3; ++i)
      for (int j = 2; j >= i; --j) q[j] += a * q[j + 1];
    const long double tu = to_double(u) - a, tv = to_double(v) - a;
    long double integral_t = q[0] * std::log(tv / tu);
    for (int j = 1; j < 4; ++j) integral_t += q[j] * (std::pow(tv, j) - std::pow(tu, j)) / j;
    numeric_sum += integral_t / (12.0L * d1);
  }
  const rational length = to - from;
  if (mean.exact && exact_sum == 0 && whole_den != 0 &&
      denominator(length) == 1) {  // the search's case: one division
    mean.value = rational(to_big_int(whole_sum), 144 * to_big_int(whole_den) * numerator(length));
    mean.approx = to_double(mean.value);
    return mean;
  }
  if (whole_den != 0) exact_sum += rational(to_big_int(whole_sum), 144 * to_big_int(whole_den));
  mean.value = exact_sum / length;
  mean.approx =
      mean.exact
          ? to_double(mean.value)
          : static_cast<double>((static_cast<long double>(to_double(exact_sum)) + numeric_sum) /
                                static_cast<long double>(to_double(length)));
  return mean;
}

/// Coefficients of p(W - d) in W, exactly (the public pieces are written in W).
std::array<rational, 4> in_window_coordinates(const cubic& p, const rational& d) {
  std::array<rational, 4> q;
  for (int k = 0; k < 4; ++k) q[k] = to_rational(p.c[k]);
  // Horner-style Taylor shift by -d.
  for (int i = 0; i < 3; ++i)
    for (int j = 2; j >= i; --j) q[j] -= d * q[j + 1];
  return q;
}

}  // namespace

window_range default_window_range(const code& c) {
  return {rational(c.longest_gap()), rational(c.longest_gap() + c.period())};
}

namespace {

/// Runs `work`, naming the code and range in an overflow error (the exact integers of the
/// fast engine have a limit; the message must say which input reached it).
template <class Work>
auto naming_overflow(const code& c, const rational& from, const rational& to, Work&& work) {
  try {
    return work();
  } catch (const overflow_error& e) {
    throw overflow_error(fmt::format("code '{}' on W in [{}, {}]: {}", c.label(), to_string(from),
                                     to_string(to), e.what()));
  }
}

variance_curve compute_curve_unchecked(const code& c, const rational& from, const rational& to) {
  if (from < 0)
    throw input_error(fmt::format("invalid {} '{}': must be >= 0", param("from"), to_string(from)));
  if (to < from)
    throw input_error(fmt::format("invalid range: {} {} is above {} {}", param("from"),
                                  to_string(from), param("to"), to_string(to)));
  if (to == 0)
    throw input_error(
        fmt::format("invalid range: {} 0 contains only W = 0, which detects nothing", param("to")));
  // The sweep works on integer tick positions: keep floor(to) + 1 far from the ticks limit.
  if (to > rational(std::numeric_limits<ticks>::max() / 4))
    throw input_error(fmt::format("invalid {} '{}': windows above {} ticks are not supported",
                                  param("to"), to_string(to),
                                  std::numeric_limits<ticks>::max() / 4));
  if (to - from > rational(max_curve_periods) * c.period())
    throw input_error(
        fmt::format("invalid range [{}, {}]: longer than {} code periods ({} ticks each); "
                    "sigma^2 repeats with period P above the longest gap",
                    to_string(from), to_string(to), max_curve_periods, c.period()));
  const ticks lo = static_cast<ticks>(floor(from));
  ticks hi = static_cast<ticks>(floor(to));
  if (rational(hi) != to || hi == lo) ++hi;
  std::vector<raw_piece> raw = build_pieces(c, lo, hi);
  // Keep the pieces that meet [from, to]; the first and last are clipped below.
  std::vector<raw_piece> kept;
  for (const raw_piece& p : raw)
    if (rational(p.to) > from && rational(p.from) <= to) kept.push_back(p);
  if (from == to) kept.resize(1);

  variance_curve curve;
  curve.from = from;
  curve.to = to;
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const raw_piece& p = kept[k];
    curve_piece out;
    out.from = k == 0 ? from : rational(p.from);
    out.to = k + 1 == kept.size() ? to : rational(p.to);
    out.numerator = in_window_coordinates(p.num6, rational(p.from));
    for (rational& coefficient : out.numerator) coefficient /= 12;
    out.denominator = {to_rational(p.den0) - to_rational(p.den1) * p.from, to_rational(p.den1)};
    out.case_label = case_label(p);
    curve.pieces.push_back(std::move(out));
  }
  curve.worst = find_worst(kept, from, to);
  curve.mean = find_mean(kept, from, to);
  return curve;
}

}  // namespace

variance_curve compute_curve(const code& c, const rational& from, const rational& to) {
  return naming_overflow(c, from, to, [&] { return compute_curve_unchecked(c, from, to); });
}

rational curve_value(const variance_curve& curve, const rational& window) {
  if (window < curve.from || window > curve.to || window <= 0)
    throw input_error(
        fmt::format("window {} is outside the curve's range [{}, {}] (or detects nothing)",
                    to_string(window), to_string(curve.from), to_string(curve.to)));
  for (const curve_piece& p : curve.pieces) {
    if (window < p.to || &p == &curve.pieces.back()) {
      rational num = 0;
      for (int j = 3; j >= 0; --j) num = num * window + p.numerator[j];
      return num / (p.denominator[0] + p.denominator[1] * window);
    }
  }
  return 0;
}

code_score score_code(const code& c) {
  const ticks lo = c.longest_gap(), hi = c.longest_gap() + c.period();
  return naming_overflow(c, lo, hi, [&] {
    std::vector<raw_piece> pieces = build_pieces(c, lo, hi);
    code_score score;
    score.worst = find_worst(pieces, rational(lo), rational(hi)).value;
    score.mean = find_mean(pieces, rational(lo), rational(hi)).value;
    return score;
  });
}

}  // namespace beams
