// Tests of the exact piecewise sigma^2(W): two engines agree, the report's curves, worst, mean.
#include "beams/curve.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include "beams/analysis.hpp"
#include "beams/code.hpp"
#include "beams/error.hpp"
#include "reference/brute_force.hpp"
#include "reference/random_codes.hpp"
#include "reference/report_formulas.hpp"

namespace {

using beams::code;
using beams::compute_curve;
using beams::curve_value;
using beams::exact_real;
using beams::rational;
namespace ref = beams_test::reference;
namespace report = beams_test::report;

/// sum(g^3)/(6P) - (sum(g^2))^2/(8P^2) from gaps counted on the tick pattern (fact 5).
rational uncorrelated_mean(const std::string& bits, long t1, long t0) {
  const auto ticks = ref::ticks_of(bits, t1, t0);
  rational squares = 0, cubes = 0;
  for (long g : ref::gap_lengths(ticks)) {
    squares += rational(g * g);
    cubes += rational(g * g * g);
  }
  const rational period(ticks.size());
  return cubes / (6 * period) - squares * squares / (8 * period * period);
}

/// The maximum of sigma^2 on a grid of step 1/steps over [from, to] (W > 0), by curve_value.
struct grid_maximum {
  rational value;
  rational at;
  rational largest_second_difference;  // |f(w+h) - 2f(w) + f(w-h)| over the grid
};
grid_maximum maximise_on_grid(const beams::variance_curve& curve, long steps) {
  grid_maximum best{-1, 0, 0};
  const rational h(1, steps);
  std::vector<rational> values;
  for (rational w = curve.from; w <= curve.to; w += h) {
    if (w == 0) continue;
    rational v = curve_value(curve, w);
    values.push_back(v);
    if (v > best.value) best = {v, w, best.largest_second_difference};
  }
  for (std::size_t k = 1; k + 1 < values.size(); ++k) {
    rational d = values[k + 1] - 2 * values[k] + values[k - 1];
    if (d < 0) d = -d;
    best.largest_second_difference = std::max(best.largest_second_difference, d);
  }
  return best;
}

rational rational_near(double x, long resolution) {
  return rational(static_cast<long long>(std::llround(x * resolution)), resolution);
}

}  // namespace

TEST_SUITE("curve") {
  TEST_CASE(
      "curve_value of C_1..C_5 equals the report's eqs. 114 and 115 at every sampled rational W in "
      "(0, 25]") {
    for (int i = 1; i <= 5; ++i) {
      const code c = code::paper(i, 5);
      const beams::variance_curve curve = compute_curve(c, 0, 25);
      for (long q : {1L, 2L, 3L, 5L, 7L, 8L})
        for (long k = 1; k <= 25 * q; ++k) {
          const rational w(k, q);
          INFO("C_", i, " at W = ", w);
          CHECK(curve_value(curve, w) == report::variance(i, w));
        }
    }
  }

  TEST_CASE("the curve's pieces of C_1..C_5 carry the report's case labels") {
    for (int i = 1; i <= 5; ++i) {
      const beams::variance_curve curve = compute_curve(code::paper(i, 5), 0, 25);
      for (const auto& p : curve.pieces) {
        const rational mid = (p.from + p.to) / 2;
        INFO("C_", i, " piece [", p.from, ", ", p.to, ")");
        CHECK(p.case_label == std::string(1, report::case_of(i, mid).label));
      }
    }
  }

  TEST_CASE("the report codes' worst case over [1, 13] is the bound 1/36, first reached at W = 1") {
    for (int i = 1; i <= 5; ++i) {
      INFO("C_", i);
      const beams::variance_curve curve = compute_curve(code::paper(i, 5), 1, 13);
      CHECK(curve.worst.exact);
      CHECK(curve.worst.value == exact_real(rational(1, 36)));
      CHECK(curve.worst.where == exact_real(rational(1)));
      // Over [0, 13] too: case 0 rises to the bound at W = 1 and never above it.
      CHECK(compute_curve(code::paper(i, 5), 0, 13).worst.value == exact_real(rational(1, 36)));
    }
  }

  TEST_CASE("the report codes' mean over one period is 7/288, the integral of eqs. 114 and 115") {
    // On each unit interval [n, n + 1) eqs. 114/115 are one case polynomial of lambda in [0, 1),
    // a cubic, so Simpson's rule (P(0) + 4 P(1/2) + P(1)) / 6 integrates it exactly.
    for (int i = 1; i <= 5; ++i) {
      INFO("C_", i);
      rational integral = 0;
      for (long n = 1; n < 13; ++n) {
        rational (*poly)(const rational&) = nullptr;
        switch (report::case_of(i, rational(2 * n + 1, 2)).label) {
          case 'A':
            poly = report::P_A;
            break;
          case 'B':
            poly = report::P_B;
            break;
          case 'C':
            poly = report::P_C;
            break;
          case 'D':
            poly = report::P_D;
            break;
          case 'E':
            poly = report::P_E;
            break;
        }
        REQUIRE(static_cast<bool>(poly));
        integral += report::p0 / 6 * (poly(0) + 4 * poly(rational(1, 2)) + poly(1)) / 6;
      }
      CHECK(integral / 12 == rational(7, 288));
      const code c = code::paper(i, 5);
      const beams::variance_curve curve = compute_curve(c, 1, 13);
      CHECK(curve.mean.exact);
      CHECK(curve.mean.value == rational(7, 288));
      CHECK(beams::score_code(c).mean == rational(7, 288));
    }
  }

  TEST_CASE(
      "the mean over [0, 13] of C_1..C_5, logarithm included, matches a fine Simpson integration") {
    for (int i = 1; i <= 5; ++i) {
      INFO("C_", i);
      const beams::variance_curve curve = compute_curve(code::paper(i, 5), 0, 13);
      CHECK_FALSE(curve.mean.exact);
      // Case 0 on [0, 1): lambda^3 / (p1 + p0 lambda) / 36, smooth; Simpson with 2000 steps has
      // error below max|f''''| h^4 / 180 ~ 1e-15. The rest is a sum of cubics, integrated above.
      const long steps = 2000;
      double case0 = 0;
      for (long k = 0; k <= steps; ++k) {
        const double l = double(k) / steps, f = l * l * l / (5.0 / 6 + l / 6) / 36;
        case0 += f * (k == 0 || k == steps ? 1 : (k % 2 ? 4 : 2));
      }
      case0 /= 3.0 * steps;
      const double expected = (case0 + 12 * 7.0 / 288) / 13;
      CHECK(curve.mean.approx == doctest::Approx(expected).epsilon(1e-12));
    }
  }

  TEST_CASE(
      "curve_value equals analyze_window exactly on random codes, below and above the longest "
      "gap") {
    beams_test::random_source rng(0x5eed0101);
    for (int n = 0; n < 80; ++n) {
      const std::string bits = beams_test::random_bits(rng);
      const long t1 = rng.uniform(1, 5), t0 = rng.uniform(1, 5);
      const code c = code::from_bits(bits, t1, t0);
      const rational to(c.longest_gap() + 2 * c.period());
      const beams::variance_curve curve = compute_curve(c, 0, to);
      INFO(bits, " t1=", t1, " t0=", t0);
      for (int k = 0; k < 8; ++k) {
        const rational w = beams_test::random_window(
            rng, 0, static_cast<long>(c.longest_gap() + 2 * c.period()), 7);
        INFO("W = ", w);
        const beams::window_analysis a = beams::analyze_window(c, w);
        REQUIRE(a.detected());
        CHECK(curve_value(curve, w) == a.moments.var_error);
      }
      // Integer W are piece boundaries: both sides must agree with the analysis.
      const long g = c.longest_gap();
      for (long w : {1L, g, g + 1, g + c.period()}) {
        if (w == 0) continue;  // all-ones code: W = 0 detects nothing and has no value
        INFO("W = ", w);
        CHECK(curve_value(curve, rational(w)) == beams::analyze_window(c, w).moments.var_error);
      }
    }
  }

  TEST_CASE("curve_value equals the brute-force reference on random codes") {
    beams_test::random_source rng(0x5eed0102);
    for (int n = 0; n < 80; ++n) {
      const std::string bits = beams_test::random_bits(rng, 2, 14);
      const long t1 = rng.uniform(1, 5), t0 = rng.uniform(1, 5);
      const code c = code::from_bits(bits, t1, t0);
      const long hi = c.longest_gap() + c.period();
      const beams::variance_curve curve = compute_curve(c, 0, hi);
      const auto ticks = ref::ticks_of(bits, t1, t0);
      for (int k = 0; k < 3; ++k) {
        const rational w = beams_test::random_window(rng, 0, hi, 5);
        INFO(bits, " t1=", t1, " t0=", t0, " W=", w);
        CHECK(curve_value(curve, w) == ref::analyze(ticks, w).var_error);
      }
    }
  }

  TEST_CASE(
      "curve pieces tile the range, have integer inner ends, and the label of analyze_window at "
      "their midpoints") {
    beams_test::random_source rng(0x5eed0103);
    for (int n = 0; n < 40; ++n) {
      const std::string bits = beams_test::random_bits(rng);
      const long t1 = rng.uniform(1, 5), t0 = rng.uniform(1, 5);
      const code c = code::from_bits(bits, t1, t0);
      const rational from =
          rng.chance(50) ? rational(0) : beams_test::random_window(rng, 0, c.period(), 3);
      const rational to = from + beams_test::random_window(rng, 0, c.period() + c.longest_gap(), 3);
      INFO(bits, " t1=", t1, " t0=", t0, " [", from, ", ", to, "]");
      const beams::variance_curve curve = compute_curve(c, from, to);
      REQUIRE_FALSE(curve.pieces.empty());
      CHECK(curve.from == from);
      CHECK(curve.to == to);
      CHECK(curve.pieces.front().from == from);
      CHECK(curve.pieces.back().to == to);
      for (std::size_t k = 0; k < curve.pieces.size(); ++k) {
        const auto& p = curve.pieces[k];
        CHECK(p.from < p.to);
        if (k > 0) {
          CHECK(p.from == curve.pieces[k - 1].to);
          CHECK(denominator(p.from) == 1);
        }
        // Above the longest gap every window detects: a cubic over the period.
        if (p.from >= c.longest_gap()) {
          CHECK(p.denominator[1] == 0);
          CHECK(p.denominator[0] == c.period());
        }
        const rational mid = (p.from + p.to) / 2;
        INFO("piece [", p.from, ", ", p.to, ") mid ", mid);
        CHECK(p.case_label == beams::analyze_window(c, mid).case_label);
      }
    }
  }

  TEST_CASE("above the longest gap sigma^2 is periodic in W with the code period") {
    beams_test::random_source rng(0x5eed0104);
    for (int n = 0; n < 60; ++n) {
      const std::string bits = beams_test::random_bits(rng);
      const long t1 = rng.uniform(1, 5), t0 = rng.uniform(1, 5);
      const code c = code::from_bits(bits, t1, t0);
      const rational g(c.longest_gap()), p(c.period());
      const beams::variance_curve curve = compute_curve(c, g, g + 2 * p);
      for (int k = 0; k < 5; ++k) {
        const rational w = g + beams_test::random_window(rng, 0, c.period(), 7);
        INFO(bits, " t1=", t1, " t0=", t0, " W=", w);
        CHECK(curve_value(curve, w) == curve_value(curve, w + p));
      }
    }
  }

  TEST_CASE(
      "the mean over one period above the longest gap is sum g^3/(6P) - (sum g^2)^2/(8P^2), for "
      "curve and score") {
    beams_test::random_source rng(0x5eed0105);
    for (int n = 0; n < 200; ++n) {
      const std::string bits = beams_test::random_bits(rng);
      const long t1 = rng.uniform(1, 5), t0 = rng.uniform(1, 5);
      const code c = code::from_bits(bits, t1, t0);
      const rational g(c.longest_gap());
      INFO(bits, " t1=", t1, " t0=", t0);
      const rational expected = uncorrelated_mean(bits, t1, t0);
      const beams::variance_curve curve = compute_curve(c, g, g + c.period());
      CHECK(curve.mean.exact);
      CHECK(curve.mean.value == expected);
      CHECK(beams::score_code(c).mean == expected);
      // Any window of one period length gives the same mean (periodicity), e.g. shifted by 1/3.
      const beams::variance_curve shifted =
          compute_curve(c, g + rational(1, 3), g + rational(1, 3) + c.period());
      CHECK(shifted.mean.value == expected);
    }
  }

  TEST_CASE(
      "the mean over a partial range is the exact integral of curve_value divided by the length") {
    // Above the longest gap the pieces are cubics on unit intervals: Simpson's rule on each
    // unit (and clipped) interval is exact, so this is an independent exact integration.
    beams_test::random_source rng(0x5eed0106);
    for (int n = 0; n < 40; ++n) {
      const std::string bits = beams_test::random_bits(rng, 2, 12);
      const long t1 = rng.uniform(1, 4), t0 = rng.uniform(1, 4);
      const code c = code::from_bits(bits, t1, t0);
      const rational from = c.longest_gap() + beams_test::random_window(rng, 0, c.period(), 4);
      const rational to = from + beams_test::random_window(rng, 0, c.period(), 4);
      INFO(bits, " t1=", t1, " t0=", t0, " [", from, ", ", to, "]");
      const beams::variance_curve curve = compute_curve(c, from, to);
      std::vector<rational> cuts{from};
      for (long k = static_cast<long>(beams::floor(from)) + 1; rational(k) < to; ++k)
        cuts.emplace_back(k);
      cuts.push_back(to);
      rational integral = 0;
      for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
        const rational a = cuts[k], b = cuts[k + 1];
        // Values at the ends are the same cubic's (sigma^2 is continuous above the longest gap).
        integral +=
            (b - a) *
            (curve_value(curve, a) + 4 * curve_value(curve, (a + b) / 2) + curve_value(curve, b)) /
            6;
      }
      CHECK(curve.mean.exact);
      CHECK(curve.mean.value == integral / (to - from));
    }
  }

  TEST_CASE("the mean below the longest gap matches a fine numerical integration of the curve") {
    beams_test::random_source rng(0x5eed0107);
    for (int n = 0; n < 12; ++n) {
      const std::string bits = beams_test::random_bits(rng, 4, 10);
      const code c = code::from_bits(bits, 1, 1);
      const long hi = c.longest_gap() + c.period();
      const beams::variance_curve curve = compute_curve(c, 0, hi);
      INFO(bits);
      // Composite Simpson with 32 steps per unit interval (breakpoints are integers; values are
      // curve_value, itself checked against analyze_window above). On a piece sigma^2 is a cubic
      // over an affine denominator bounded away from 0 (at least one ON tick): the error per
      // unit is ~ max|f''''| / (180 * 32^4), far below the 1e-6 checked. The engine integrates
      // with a logarithm instead.
      const long per_unit = 32;
      double integral = 0;
      for (long u = 0; u < hi; ++u) {
        double unit = 0;
        for (long k = 0; k <= per_unit; ++k) {
          const rational w = rational(u) + rational(k, per_unit);
          const double f =
              w == 0 ? 0.0 : beams::to_double(curve_value(curve, w));  // sigma^2 -> 0 as W -> 0
          unit += f * (k == 0 || k == per_unit ? 1 : (k % 2 ? 4 : 2));
        }
        integral += unit / (3.0 * per_unit);
      }
      CHECK_FALSE(curve.mean.exact);
      CHECK(curve.mean.approx == doctest::Approx(integral / hi).epsilon(1e-6));
    }
  }

  TEST_CASE(
      "the worst case is never exceeded on a dense grid and is attained where it is reported") {
    beams_test::random_source rng(0x5eed0108);
    for (int n = 0; n < 60; ++n) {
      const std::string bits = beams_test::random_bits(rng, 2, 14);
      const long t1 = rng.uniform(1, 4), t0 = rng.uniform(1, 4);
      const code c = code::from_bits(bits, t1, t0);
      const rational g(c.longest_gap());
      INFO(bits, " t1=", t1, " t0=", t0);
      const beams::variance_curve curve = compute_curve(c, g, g + c.period());
      REQUIRE(curve.worst.exact);
      const exact_real worst = curve.worst.value;
      // Grid of step h = 1/32: breakpoints (integers) are on it, so the grid misses the
      // maximum only inside a piece, by at most |f''| (h/2)^2 / 2 ~ |second difference| / 8;
      // the check allows twice that.
      const grid_maximum grid = maximise_on_grid(curve, 32);
      CHECK(exact_real(grid.value) <= worst);
      const double gap = worst.to_double() - beams::to_double(grid.value);
      CHECK(gap <= beams::to_double(grid.largest_second_difference) / 4 + 1e-15);
      // The reported place: exact value there, or (surd) values next to it approach the worst.
      CHECK(curve.worst.where >= exact_real(curve.from));
      CHECK(curve.worst.where <= exact_real(curve.to));
      if (curve.worst.where.is_rational()) {
        CHECK(exact_real(curve_value(curve, curve.worst.where.rational_part())) == worst);
      } else {
        const rational near = rational_near(curve.worst.where.to_double(), 1000000000);
        const rational v = curve_value(curve, near);
        CHECK(exact_real(v) <= worst);
        CHECK(beams::to_double(v) == doctest::Approx(worst.to_double()).epsilon(1e-12));
      }
      CHECK(curve.worst.approx == doctest::Approx(worst.to_double()));
      // The search's fast path gives the same exact worst and mean.
      const beams::code_score score = beams::score_code(c);
      CHECK(score.worst == worst);
      CHECK(score.mean == curve.mean.value);
    }
  }

  TEST_CASE(
      "a worst case strictly inside a cubic piece is an exact quadratic surd and the true "
      "maximum") {
    // Codes whose worst over [G, G + P] is not at a piece end (rare: found by a scan of random
    // codes; only the inputs come from it, every expectation below is recomputed).
    struct probe {
      const char* bits;
      long t1, t0;
    };
    for (const probe& p :
         {probe{"01111001101100010010", 2, 3}, probe{"001100010011011", 2, 5},
          probe{"0100010101101110101", 2, 3}, probe{"1110110111010110010", 3, 5}}) {
      INFO(std::string(p.bits), " t1=", p.t1, " t0=", p.t0);
      const code c = code::from_bits(p.bits, p.t1, p.t0);
      const rational g(c.longest_gap());
      const beams::variance_curve curve = compute_curve(c, g, g + c.period());
      REQUIRE(curve.worst.exact);
      CHECK_FALSE(curve.worst.where.is_rational());
      CHECK_FALSE(curve.worst.value.is_rational());
      CHECK(curve.worst.where.radicand() == curve.worst.value.radicand());
      // Not beaten anywhere on a grid of 1/64, attained next to `where`, and strictly above
      // both integer neighbours (the piece ends).
      const grid_maximum grid = maximise_on_grid(curve, 64);
      CHECK(exact_real(grid.value) < curve.worst.value);
      const double where = curve.worst.where.to_double();
      for (long k = -3; k <= 3; ++k) {
        const rational near = rational_near(where, 1000000000) + rational(k, 1000000000);
        CHECK(exact_real(curve_value(curve, near)) < curve.worst.value);
        CHECK(beams::to_double(curve_value(curve, near)) ==
              doctest::Approx(curve.worst.value.to_double()).epsilon(1e-13));
      }
      const rational left = beams::floor(rational_near(where, 1000000000)), right = left + 1;
      CHECK(exact_real(curve_value(curve, left)) < curve.worst.value);
      CHECK(exact_real(curve_value(curve, right)) < curve.worst.value);
      CHECK(beams::score_code(c).worst == curve.worst.value);
      // The one-window analysis next to the point does not exceed it either.
      const beams::window_analysis a = beams::analyze_window(c, rational_near(where, 1000000000));
      CHECK(exact_real(a.moments.var_error) <= curve.worst.value);
    }
  }

  TEST_CASE("below the longest gap a numeric worst case says so and is the real maximum") {
    // sigma^2 is a cubic over an affine denominator there; its critical points are roots of a
    // cubic, so the maximum is only known numerically (exact = false, value nearest rational).
    struct probe {
      const char* bits;
      long t1, t0;
      long to;
    };
    for (const probe& p :
         {probe{"000110001000010001", 4, 4, 17}, probe{"0010010001001", 3, 4, 13}}) {
      INFO(std::string(p.bits), " t1=", p.t1, " t0=", p.t0, " to=", p.to);
      const code c = code::from_bits(p.bits, p.t1, p.t0);
      const beams::variance_curve curve = compute_curve(c, 0, p.to);
      REQUIRE_FALSE(curve.worst.exact);
      CHECK(curve.worst.where_approx < c.longest_gap());
      CHECK(curve.worst.value.to_double() == doctest::Approx(curve.worst.approx).epsilon(1e-15));
      CHECK(curve.worst.where.to_double() ==
            doctest::Approx(curve.worst.where_approx).epsilon(1e-15));
      const grid_maximum grid = maximise_on_grid(curve, 64);
      CHECK(beams::to_double(grid.value) <= curve.worst.approx * (1 + 1e-12));
      CHECK(curve.worst.approx - beams::to_double(grid.value) <=
            beams::to_double(grid.largest_second_difference) / 4 + 1e-12);
      const rational near = rational_near(curve.worst.where_approx, 1000000000);
      const double there = beams::to_double(beams::analyze_window(c, near).moments.var_error);
      CHECK(there == doctest::Approx(curve.worst.approx).epsilon(1e-12));
      CHECK(there <= curve.worst.approx * (1 + 1e-13));
    }
  }

  TEST_CASE("the worst case over a range reaching below the longest gap bounds a dense grid") {
    beams_test::random_source rng(0x5eed0109);
    for (int n = 0; n < 40; ++n) {
      const std::string bits = beams_test::random_bits(rng, 2, 12);
      const long t1 = rng.uniform(1, 4), t0 = rng.uniform(1, 4);
      const code c = code::from_bits(bits, t1, t0);
      INFO(bits, " t1=", t1, " t0=", t0);
      const beams::variance_curve curve = compute_curve(c, 0, c.longest_gap() + c.period());
      const grid_maximum grid = maximise_on_grid(curve, 16);
      const double worst = curve.worst.approx;
      CHECK(beams::to_double(grid.value) <= worst * (1 + 1e-12));
      CHECK(worst - beams::to_double(grid.value) <=
            beams::to_double(grid.largest_second_difference) / 4 + 1e-12);
      if (curve.worst.exact) CHECK(exact_real(grid.value) <= curve.worst.value);
    }
  }

  TEST_CASE("score_code's worst equals compute_curve's on [G, G + P] for random codes") {
    beams_test::random_source rng(0x5eed010a);
    for (int n = 0; n < 200; ++n) {
      const std::string bits = beams_test::random_bits(rng, 2, 24);
      const long t1 = rng.uniform(1, 5), t0 = rng.uniform(1, 5);
      const code c = code::from_bits(bits, t1, t0);
      INFO(bits, " t1=", t1, " t0=", t0);
      const beams::window_range range = beams::default_window_range(c);
      CHECK(range.from == c.longest_gap());
      CHECK(range.to == c.longest_gap() + c.period());
      const beams::variance_curve curve = compute_curve(c, range.from, range.to);
      const beams::code_score score = beams::score_code(c);
      CHECK(score.worst == curve.worst.value);
      CHECK(score.mean == curve.mean.value);
      CHECK(score.worst <= exact_real(beams::variance_bound(c)));
    }
  }

  TEST_CASE("an all-ones code has a zero curve, worst and mean") {
    const code c = code::from_bits("111", 2, 5);
    const beams::variance_curve curve = compute_curve(c, 0, 20);
    for (const auto& p : curve.pieces)
      for (const rational& k : p.numerator) CHECK(k == 0);
    CHECK(curve.worst.value == exact_real(rational(0)));
    CHECK(curve.mean.value == 0);
    CHECK(beams::score_code(c).worst == exact_real(rational(0)));
    CHECK(beams::score_code(c).mean == 0);
  }

  TEST_CASE("a range of one point is the value there") {
    const code c = code::paper(2, 5);
    const beams::variance_curve curve = compute_curve(c, rational(5, 2), rational(5, 2));
    CHECK(curve_value(curve, rational(5, 2)) == report::variance(2, rational(5, 2)));
    CHECK(curve.worst.value == exact_real(report::variance(2, rational(5, 2))));
    CHECK(curve.mean.value == report::variance(2, rational(5, 2)));
  }

  TEST_CASE(
      "scaling every duration by s scales W by s and sigma^2 by s^2, up to the largest symbol") {
    for (long s : {7L, 308L, 1000000L}) {
      for (const char* bits : {"10", "110100", "111101111110", "1000111"}) {
        INFO(std::string(bits), " s=", s);
        const code small = code::from_bits(bits), big = code::from_bits(bits, s, s);
        const beams::code_score a = beams::score_code(small), b = beams::score_code(big);
        CHECK(b.worst == a.worst * exact_real(rational(s * s)));
        CHECK(b.mean == a.mean * s * s);
      }
    }
  }

  TEST_CASE(
      "inputs too large for the fast engine give overflow_error or the exact scaled result, never "
      "a wrong number") {
    // 100 symbols of 10^6 ticks: the largest accepted period. sigma^2 scales with s^2 = 10^12.
    const std::string bits =
        "001011110010110110010000101001101001101001011011110101101101001110101100000011111010010110"
        "1111101101";
    const long s = beams::max_symbol_ticks;
    const code small = code::from_bits(bits), big = code::from_bits(bits, s, s);
    const beams::code_score expected = beams::score_code(small);
    int overflowed = 0;
    try {
      const beams::code_score got = beams::score_code(big);
      CHECK(got.worst == expected.worst * exact_real(rational(s) * s));
      CHECK(got.mean == expected.mean * s * s);
    } catch (const beams::overflow_error&) {
      ++overflowed;
    }
    try {
      const rational g(big.longest_gap());
      const beams::variance_curve curve = compute_curve(big, g, g + 3 * s);
      for (long k = 0; k < 3; ++k) {  // W inside [g, g + 3s]
        const rational w = g + rational(k * s) + rational(1, 3);
        CHECK(curve_value(curve, w) == beams::analyze_window(big, w).moments.var_error);
      }
    } catch (const beams::overflow_error&) {
      ++overflowed;
    }
    // Far windows: W^3 outgrows 128 bits somewhere; below that the value must be exact.
    for (const char* far : {"100000000000", "1000000000000000", "3000000000000000000"}) {
      const rational w = beams::parse_rational(far, "W") + rational(1, 3);
      INFO("W = ", w);
      try {
        const beams::variance_curve curve = compute_curve(small, w, w + 5);
        CHECK(curve_value(curve, w + 2) == beams::analyze_window(small, w + 2).moments.var_error);
      } catch (const beams::overflow_error&) {
        ++overflowed;
      } catch (const beams::input_error& e) {
        CHECK(std::string(e.what()).find("not supported") !=
              std::string::npos);  // refused up front
      }
    }
    // overflow_error is an input_error: the command line reports it on one line, status 2.
    static_assert(std::is_base_of_v<beams::input_error, beams::overflow_error>);
    (void)overflowed;  // either outcome is acceptable; a wrong number is not
  }

  TEST_CASE("bad ranges are refused with the values in the message") {
    const code c = code::paper(1, 5);
    CHECK_THROWS_AS(compute_curve(c, -1, 3), beams::input_error);
    CHECK_THROWS_WITH(compute_curve(c, -1, 3), doctest::Contains("-1"));
    CHECK_THROWS_AS(compute_curve(c, 5, 3), beams::input_error);
    CHECK_THROWS_WITH(compute_curve(c, rational(11, 2), 3), doctest::Contains("11/2"));
    CHECK_THROWS_AS(compute_curve(c, 0, 0), beams::input_error);
    CHECK_THROWS_AS(compute_curve(c, 0, rational(beams::max_curve_periods) * c.period() + 1),
                    beams::input_error);
    CHECK_NOTHROW(compute_curve(c, 0, rational(beams::max_curve_periods) * c.period()));
    const rational huge = beams::parse_rational("90000000000000000000", "W");
    CHECK_THROWS_AS(compute_curve(c, huge, huge), beams::input_error);
    CHECK_THROWS_WITH(compute_curve(c, huge, huge + 1), doctest::Contains("90000000000000000001"));
  }

  TEST_CASE("a code with too many gaps for an exact curve is refused before any work") {
    // Issue 7: a 20,000-bit code took 57 s and 2.1 GB, 40,000 bits ran out of memory. The
    // cost is G^2 (K + 2) gap pairs; 2 * 10^4 gaps over one period is 1.2 * 10^9 of them.
    std::string bits;
    for (int k = 0; k < 20'000; ++k) bits += "10";
    const beams::code c = beams::code::from_bits(bits);
    const beams::window_range r = beams::default_window_range(c);
    try {
      beams::compute_curve(c, r.from, r.to);
      FAIL("the curve of a 40,000-bit code was computed");
    } catch (const beams::input_error& e) {
      const std::string m = e.what();
      CHECK(m.find("20000 gaps") != std::string::npos);
      CHECK(m.find("at most 2000000") != std::string::npos);
      CHECK(m.size() < 300);  // the message does not quote the 40,000 bits
    }
    CHECK_THROWS_AS(beams::score_code(c), beams::input_error);
    // Well inside the limit the curve is computed.
    bits.clear();
    for (int k = 0; k < 200; ++k) bits += "110";
    const beams::code ok = beams::code::from_bits(bits);
    const beams::window_range ok_range = beams::default_window_range(ok);
    CHECK_NOTHROW(beams::compute_curve(ok, ok_range.from, ok_range.to));
  }
}  // TEST_SUITE
