// The exact piecewise sigma^2(W) (DESIGN.md section 3, as a function of W).
//
// With E[e] = 0 (always), sigma^2(W) = (S3(W)/3 + X(W)) / (2 D(W)) where, over the gaps g,
// S3 = sum min(g, W)^3 collects the squared errors of windows starting or ending in a gap,
// D = P - sum max(0, g - W) is the detected length, and X <= 0 is the integral of er * ef
// over windows that start in a gap i and end in a gap j. For one pair (i, j) whose starts
// lie d apart, X gets -h(W - d), a bump supported on (-g_i, g_j):
//   h(c) = integral of (g_i - s)(s + c) ds over s in [max(0, -c), min(g_i, g_j - c)],
// a piecewise cubic in c. Every contribution is a polynomial on an interval of W with
// integer ends, and 6 * numerator has integer coefficients, so the curve is assembled by one
// sweep over sorted interval events in exact 128-bit arithmetic, overflow checked.
#include "beams/curve.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "beams/error.hpp"
#include "polynomial.hpp"

namespace beams {

namespace {

constexpr int label_kinds = 5;            // B, C, D, E, and "unequal gap lengths"
constexpr char label_letters[] = "BCDE?";

/// One polynomial piece of the curve, sigma^2 = num6 / (12 (den0 + den1 W)).
struct raw_piece {
  ticks from, to;
  cubic num6;
  int128 den0, den1;
  std::array<int, label_kinds> active;  // slanted parts of each kind present inside
};

struct contribution {
  cubic num6;
  int128 den0 = 0, den1 = 0;
  int label = -1;
};

struct event {
  ticks at;
  int sign;
  std::uint32_t index;
};

/// 6 h(c) on the sub-intervals of (-g_i, g_j) where its integration limits are affine.
struct bump_piece {
  ticks c_from, c_to;
  cubic six_h;
  bool negative_c;
};

std::vector<bump_piece> bump_shape(ticks gi, ticks gj) {
  std::array<ticks, 4> cuts{-gi, 0, gj - gi, gj};
  std::sort(cuts.begin(), cuts.end());
  const cubic c_var{{0, 1, 0, 0}}, gi_const{{gi, 0, 0, 0}};
  // F(s, c) = 6 * antiderivative in s of (g_i - s)(s + c) = 6 g_i c s + 3 (g_i - c) s^2 - 2 s^3.
  auto antiderivative = [&](const cubic& s) {
    return int128(6 * gi) * (c_var * s) + 3 * ((gi_const - c_var) * s * s) - 2 * (s * s * s);
  };
  std::vector<bump_piece> shape;
  for (int k = 0; k + 1 < 4; ++k) {
    ticks a = cuts[k], b = cuts[k + 1];
    if (a == b) continue;
    ticks twice_mid = a + b;
    cubic lower = twice_mid < 0 ? cubic{{0, -1, 0, 0}} : cubic{};
    cubic upper = twice_mid < 2 * (gj - gi) ? gi_const : cubic{{gj, -1, 0, 0}};
    shape.push_back({a, b, antiderivative(upper) - antiderivative(lower), twice_mid < 0});
  }
  return shape;
}

ticks floor_div(ticks a, ticks b) { return a / b - ((a % b != 0) && ((a < 0) != (b < 0))); }

/// The curve's polynomial pieces covering [lo, hi), lo < hi.
std::vector<raw_piece> build_pieces(const code& c, ticks lo, ticks hi) {
  const ticks period = c.period();
  const auto& gaps = c.gaps();
  std::vector<contribution> parts;
  std::vector<event> events;
  auto add = [&](ticks from, ticks to, contribution part) {
    if (to <= lo || from >= hi) return;
    auto index = static_cast<std::uint32_t>(parts.size());
    parts.push_back(part);
    events.push_back({std::max(from, lo), +1, index});
    if (to < hi) events.push_back({to, -1, index});
  };

  const cubic w_cubed{{0, 0, 0, 2}};
  for (const gap& g : gaps) {
    add(0, g.length, {w_cubed, -g.length, 1});
    int128 g3 = checked_mul(checked_mul(int128(g.length), int128(g.length)), int128(g.length));
    add(g.length, std::numeric_limits<ticks>::max(), {cubic{{2 * g3, 0, 0, 0}}});
  }

  const std::size_t blocks = c.runs().size() / c.primitive_runs();
  const std::size_t block_gaps = blocks == 0 ? 1 : std::max<std::size_t>(1, gaps.size() / blocks);
  std::vector<std::pair<std::pair<ticks, ticks>, std::vector<bump_piece>>> shapes;
  auto shape_of = [&](ticks gi, ticks gj) -> const std::vector<bump_piece>& {
    for (const auto& [key, shape] : shapes)
      if (key == std::pair{gi, gj}) return shape;
    shapes.emplace_back(std::pair{gi, gj}, bump_shape(gi, gj));
    return shapes.back().second;
  };
  for (std::size_t i = 0; i < gaps.size(); ++i) {
    for (std::size_t j = 0; j < gaps.size(); ++j) {
      const ticks gi = gaps[i].length, gj = gaps[j].length;
      const ticks first = ((gaps[j].start - gaps[i].start) % period + period) % period;
      const bool same_gap = i % block_gaps == j % block_gaps;
      const auto& shape = shape_of(gi, gj);
      ticks k = std::max<ticks>(i == j ? 1 : 0, floor_div(lo - gj - first, period) + 1);
      for (ticks d = first + k * period; d - gi < hi; d += period) {
        for (const bump_piece& piece : shape) {
          int label = gi != gj ? 4 : (same_gap ? 2 : 0) + (piece.negative_c ? 0 : 1);
          contribution part{cubic{} - shifted(piece.six_h, d), 0, 0, label};
          add(d + piece.c_from, d + piece.c_to, part);
        }
      }
    }
  }

  std::sort(events.begin(), events.end(), [](const event& a, const event& b) { return a.at < b.at; });
  raw_piece acc{lo, lo, cubic{}, period, 0, {}};
  auto apply = [&](const event& e) {
    const contribution& part = parts[e.index];
    if (e.sign > 0) {
      acc.num6 += part.num6;
      acc.den0 = checked_add(acc.den0, part.den0);
      acc.den1 += part.den1;
    } else {
      acc.num6 -= part.num6;
      acc.den0 = checked_sub(acc.den0, part.den0);
      acc.den1 -= part.den1;
    }
    if (part.label >= 0) acc.active[part.label] += e.sign;
  };
  std::vector<raw_piece> pieces;
  std::size_t next = 0;
  ticks at = lo;
  while (true) {
    while (next < events.size() && events[next].at == at) apply(events[next++]);
    ticks until = next < events.size() ? events[next].at : hi;
    if (at >= hi) break;
    acc.from = at;
    acc.to = until;
    pieces.push_back(acc);
    at = until;
  }
  return pieces;
}

std::string case_label(const raw_piece& piece) {
  bool partial = piece.den1 != 0;  // some windows of this width lie inside a gap
  std::string kinds;
  for (int k = 0; k < label_kinds; ++k)
    if (piece.active[k] > 0) kinds += label_letters[k];
  if (kinds.empty()) return partial ? "0" : "A";
  if (kinds.size() == 1 && kinds != "?" && !partial) return kinds;
  return "mixed";
}

// ---- worst case -------------------------------------------------------------------------

rational value_at(const raw_piece& piece, const rational& w) {
  return evaluate(piece.num6, w) / (12 * (to_rational(piece.den0) + to_rational(piece.den1) * w));
}

long double value_at(const raw_piece& piece, long double w) {
  return evaluate(piece.num6, w) /
         (12.0L * (static_cast<long double>(piece.den0) + static_cast<long double>(piece.den1) * w));
}

/// A point where the maximum may be, known exactly or (cubic critical points) numerically.
struct candidate {
  enum class kind { rational_point, surd_point, numeric_point } type;
  long double approx;
  long double where_approx;
  std::size_t piece;
  rational at;  // rational_point
};

/// The maximising root of num6' on a constant-denominator piece: (-c2 - sqrt(D)) / (3 c3).
exact_real surd_root(const cubic& p) {
  big_int disc = to_big_int(p.c[2]) * to_big_int(p.c[2]) - 3 * to_big_int(p.c[3]) * to_big_int(p.c[1]);
  rational scale = rational(-1) / (3 * to_rational(p.c[3]));
  return exact_real(scale * to_rational(p.c[2]), scale, disc);
}

exact_real evaluate_exact(const cubic& p, const exact_real& x) {
  exact_real r = to_rational(p.c[3]);
  for (int k = 2; k >= 0; --k) r = r * x + exact_real(to_rational(p.c[k]));
  return r;
}

/// Local maxima of num6/den inside (u, v) when den is not constant: roots of the cubic
/// num6' den - num6 den' where its sign goes from + to -. Found numerically.
void numeric_maxima(const raw_piece& piece, long double u, long double v, std::vector<long double>& out) {
  const cubic& n = piece.num6;
  const long double d0 = static_cast<long double>(piece.den0), d1 = static_cast<long double>(piece.den1);
  std::array<long double, 4> nc;
  for (int k = 0; k < 4; ++k) nc[k] = static_cast<long double>(n.c[k]);
  auto slope = [&](long double w) {
    long double num = nc[0] + w * (nc[1] + w * (nc[2] + w * nc[3]));
    long double dnum = nc[1] + w * (2 * nc[2] + w * 3 * nc[3]);
    return dnum * (d0 + d1 * w) - num * d1;
  };
  constexpr int samples = 64;
  long double prev_w = u, prev_s = slope(u);
  for (int k = 1; k <= samples; ++k) {
    long double w = u + (v - u) * k / samples, s = slope(w);
    if (prev_s > 0 && s < 0) {
      long double a = prev_w, b = w;
      for (int it = 0; it < 200; ++it) {
        long double m = (a + b) / 2;
        (slope(m) > 0 ? a : b) = m;
      }
      out.push_back((a + b) / 2);
    }
    prev_w = w;
    prev_s = s;
  }
}

curve_extreme find_worst(const std::vector<raw_piece>& pieces, const rational& from, const rational& to) {
  // Integer points of constant-denominator pieces compare by num6 alone (den = P): fast, exact.
  bool have_integer = false;
  int128 best_num6 = 0;
  ticks best_at = 0;
  std::size_t best_piece = 0;
  std::vector<candidate> others;
  std::vector<long double> roots;
  const long double from_ld = to_double(from), to_ld = to_double(to);
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const raw_piece& p = pieces[k];
    const bool first = k == 0, last = k + 1 == pieces.size();
    rational u = first ? from : rational(p.from), v = last ? to : rational(p.to);
    // Endpoints: the left one of each piece, and the right one of the last piece.
    auto consider_point = [&](const rational& w, bool integral, ticks w_int) {
      if (w == 0) return;  // W = 0 detects nothing
      if (integral && p.den1 == 0) {
        int128 value = evaluate(p.num6, int128(w_int));
        if (!have_integer || value > best_num6) {
          have_integer = true;
          best_num6 = value;
          best_at = w_int;
          best_piece = k;
        }
        return;
      }
      long double wl = to_double(w);
      others.push_back({candidate::kind::rational_point, value_at(p, wl), wl, k, w});
    };
    consider_point(u, !first || from == p.from, p.from);
    if (last) consider_point(v, to == p.to, p.to);
    // Interior critical points.
    const long double ul = first ? from_ld : p.from, vl = last ? to_ld : p.to;
    const cubic& n = p.num6;
    if (p.den1 == 0) {
      if (n.c[3] != 0) {
        int128 disc = checked_sub(checked_mul(n.c[2], n.c[2]), checked_mul(3 * n.c[3], n.c[1]));
        if (disc > 0) {
          long double r = (-static_cast<long double>(n.c[2]) - std::sqrt(static_cast<long double>(disc))) /
                          (3.0L * static_cast<long double>(n.c[3]));
          if (r > ul && r < vl) others.push_back({candidate::kind::surd_point, value_at(p, r), r, k, {}});
        }
      } else if (n.c[2] < 0) {
        rational r = -to_rational(n.c[1]) / (2 * to_rational(n.c[2]));
        if (r > u && r < v) others.push_back({candidate::kind::rational_point, value_at(p, to_double(r)), to_double(r), k, r});
      }
    } else {
      roots.clear();
      numeric_maxima(p, ul, vl, roots);
      for (long double r : roots) others.push_back({candidate::kind::numeric_point, value_at(p, r), r, k, {}});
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
    take(to_rational(best_num6) / (12 * to_rational(pieces[best_piece].den0)), rational(best_at));
  long double best_approx = have_best ? static_cast<long double>(worst.value.to_double())
                                      : -std::numeric_limits<long double>::infinity();
  for (const candidate& cand : others) best_approx = std::max(best_approx, cand.approx);
  const long double tolerance = 1e-9L * std::fabs(best_approx) + 1e-300L;
  long double numeric_best = -std::numeric_limits<long double>::infinity(), numeric_where = 0;
  for (const candidate& cand : others) {
    if (cand.approx < best_approx - tolerance) continue;
    const raw_piece& p = pieces[cand.piece];
    switch (cand.type) {
      case candidate::kind::rational_point: take(value_at(p, cand.at), cand.at); break;
      case candidate::kind::surd_point: {
        exact_real r = surd_root(p.num6);
        rational u = cand.piece == 0 ? from : rational(p.from);
        rational v = cand.piece + 1 == pieces.size() ? to : rational(p.to);
        if (r <= exact_real(u) || r >= exact_real(v)) break;
        take(evaluate_exact(p.num6, r) * exact_real(1 / (12 * to_rational(p.den0))), r);
        break;
      }
      case candidate::kind::numeric_point:
        if (cand.approx > numeric_best) {
          numeric_best = cand.approx;
          numeric_where = cand.where_approx;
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
  }
  return worst;
}

// ---- mean -------------------------------------------------------------------------------

curve_mean find_mean(const std::vector<raw_piece>& pieces, const rational& from, const rational& to) {
  curve_mean mean;
  if (from == to) {
    mean.value = value_at(pieces.front(), from);
    mean.approx = to_double(mean.value);
    return mean;
  }
  int128 whole_sum = 0;  // 12 * integral of num6 over whole constant-denominator pieces
  int128 whole_den = 0;
  rational exact_sum = 0;
  long double numeric_sum = 0;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const raw_piece& p = pieces[k];
    const bool clipped_lo = k == 0 && from != p.from, clipped_hi = k + 1 == pieces.size() && to != p.to;
    rational u = k == 0 ? from : rational(p.from), v = k + 1 == pieces.size() ? to : rational(p.to);
    if (p.den1 == 0) {
      if (!clipped_lo && !clipped_hi) {
        assert(whole_den == 0 || whole_den == p.den0);
        whole_den = p.den0;
        whole_sum = checked_add(whole_sum, twelve_times_integral(p.num6, p.from, p.to));
      } else {
        exact_sum += integral(p.num6, u, v) / (12 * to_rational(p.den0));
      }
      continue;
    }
    // num6 / (12 (d0 + d1 W)): divide by the linear denominator, integrate, keep the log.
    mean.exact = false;
    const long double d0 = static_cast<long double>(p.den0), d1 = static_cast<long double>(p.den1);
    std::array<long double, 4> n;
    for (int j = 0; j < 4; ++j) n[j] = static_cast<long double>(p.num6.c[j]);
    // With t = W - a, a = -d0/d1: den = d1 t and num6 = sum q_j t^j (Taylor shift).
    const long double a = -d0 / d1;
    std::array<long double, 4> q = n;
    for (int i = 0; i < 3; ++i)
      for (int j = 2; j >= i; --j) q[j] += a * q[j + 1];
    const long double tu = to_double(u) - a, tv = to_double(v) - a;
    long double integral_t = q[0] * std::log(tv / tu);
    for (int j = 1; j < 4; ++j) integral_t += q[j] * (std::pow(tv, j) - std::pow(tu, j)) / j;
    numeric_sum += integral_t / (12.0L * d1);
  }
  if (whole_den != 0) exact_sum += to_rational(whole_sum) / (144 * to_rational(whole_den));
  rational length = to - from;
  mean.value = exact_sum / length;
  mean.approx = static_cast<double>((static_cast<long double>(to_double(exact_sum)) + numeric_sum) /
                                    static_cast<long double>(to_double(length)));
  if (mean.exact) mean.approx = to_double(mean.value);
  return mean;
}

}  // namespace

window_range default_window_range(const code& c) {
  return {rational(c.longest_gap()), rational(c.longest_gap() + c.period())};
}

variance_curve compute_curve(const code& c, const rational& from, const rational& to) {
  if (from < 0) throw input_error(fmt::format("invalid --from '{}': must be >= 0", to_string(from)));
  if (to < from)
    throw input_error(fmt::format("invalid range: --from {} is above --to {}", to_string(from), to_string(to)));
  if (to == 0) throw input_error("invalid range: --to 0 contains only W = 0, which detects nothing");
  if (to - from > rational(max_curve_periods) * c.period())
    throw input_error(fmt::format("invalid range [{}, {}]: longer than {} code periods ({} ticks each); "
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
    for (int j = 0; j < 4; ++j) out.numerator[j] = to_rational(p.num6.c[j]) / 12;
    out.denominator = {to_rational(p.den0), to_rational(p.den1)};
    out.case_label = case_label(p);
    curve.pieces.push_back(std::move(out));
  }
  curve.worst = find_worst(kept, from, to);
  curve.mean = find_mean(kept, from, to);
  return curve;
}

rational curve_value(const variance_curve& curve, const rational& window) {
  assert(window >= curve.from && window <= curve.to && window > 0);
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
  std::vector<raw_piece> pieces = build_pieces(c, lo, hi);
  code_score score;
  score.worst = find_worst(pieces, rational(lo), rational(hi)).value;
  score.mean = find_mean(pieces, rational(lo), rational(hi)).value;
  return score;
}

}  // namespace beams
