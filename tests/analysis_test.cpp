// Tests of the exact one-window analysis against the report's closed forms and a brute force.
#include "beams/analysis.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "beams/code.hpp"
#include "beams/error.hpp"
#include "reference/brute_force.hpp"
#include "reference/random_codes.hpp"
#include "reference/report_formulas.hpp"

namespace {

using beams::analyze_window;
using beams::code;
using beams::rational;
using beams::support_kind;
namespace ref = beams_test::reference;
namespace report = beams_test::report;

bool is_integer(const rational& w) {
  return denominator(w) == 1;
}

/// sum g^k over the gaps, counted independently from the tick pattern.
rational gap_power_sum(const std::vector<long>& gaps, int k) {
  rational sum = 0;
  for (long g : gaps) {
    rational term = 1;
    for (int j = 0; j < k; ++j) term *= g;
    sum += term;
  }
  return sum;
}

/// Moments recomputed from the support alone: each part is uniform on its segment.
struct support_moments {
  rational total, e_er, e_ef, e_er2, e_ef2, e_cross;
};
support_moments integrate_support(const std::vector<beams::support_piece>& support) {
  support_moments m;
  for (const auto& p : support) {
    const rational &a1 = p.er_from, &b1 = p.ef_from, &a2 = p.er_to, &b2 = p.ef_to, &w = p.weight;
    m.total += w;
    m.e_er += w * (a1 + a2) / 2;
    m.e_ef += w * (b1 + b2) / 2;
    m.e_er2 += w * (a1 * a1 + a1 * a2 + a2 * a2) / 3;
    m.e_ef2 += w * (b1 * b1 + b1 * b2 + b2 * b2) / 3;
    m.e_cross += w * (2 * a1 * b1 + a1 * b2 + a2 * b1 + 2 * a2 * b2) / 6;
  }
  return m;
}

/// Windows k/q for the denominators of the fact-1 sweep, in (lo, hi].
std::vector<rational> rational_windows(long lo, long hi, std::initializer_list<long> denominators) {
  std::vector<rational> windows;
  for (long q : denominators)
    for (long k = lo * q + 1; k <= hi * q; ++k) windows.emplace_back(k, q);
  return windows;
}

}  // namespace

TEST_SUITE("analysis") {
  TEST_CASE(
      "var_error of C_1..C_5 equals the report's eqs. 114 and 115 at every sampled rational W in "
      "(0, 13]") {
    // Windows k/q for q in {1, 2, 3, 5, 7, 8}: integers (case boundaries), halves, and
    // denominators that share nothing with the period.
    const auto windows = rational_windows(0, 13, {1, 2, 3, 5, 7, 8});
    int checked = 0;
    for (int i = 1; i <= 5; ++i) {
      const code c = code::paper(i, 5);
      for (const rational& w : windows) {
        const beams::window_analysis a = analyze_window(c, w);
        INFO("C_", i, " at W = ", w);
        REQUIRE(a.detected());
        CHECK(a.moments.var_error == report::variance(i, w));
        ++checked;
      }
    }
    CHECK(checked == 5 * 26 * 13);
  }

  TEST_CASE(
      "the case label of C_1..C_5 is the report's case inside every interval of eqs. 114 and 115") {
    // At an interval's left end lambda = 0 and the slanted part has zero width, so the label
    // is checked at non-integer windows only.
    const auto windows = rational_windows(0, 25, {2, 3, 7});
    for (int i = 1; i <= 5; ++i) {
      const code c = code::paper(i, 5);
      for (const rational& w : windows) {
        if (is_integer(w)) continue;
        INFO("C_", i, " at W = ", w);
        CHECK(analyze_window(c, w).case_label == std::string(1, report::case_of(i, w).label));
      }
    }
  }

  TEST_CASE(
      "above 13 the variance of C_1..C_5 repeats with period 12 (6 for C_5) as eqs. 114 and 115 "
      "say") {
    // report::variance reduces W modulo the period exactly as eqs. 114/115 are written.
    const auto windows = rational_windows(13, 37, {2, 7});
    for (int i = 1; i <= 5; ++i) {
      const code c = code::paper(i, 5);
      for (const rational& w : windows) {
        INFO("C_", i, " at W = ", w);
        CHECK(analyze_window(c, w).moments.var_error == report::variance(i, w));
      }
    }
  }

  TEST_CASE(
      "Table 1: phi0 = 0.111 deg, the new bound sigma <= 0.0185 deg and the old bound 0.0245 deg") {
    // BeAMS: bit = 308 ticks of 0.1 us, turret period 99840 us, so one tick spans
    // 360 * 0.1 / 99840 degrees and phi0 = 308 ticks.
    const rational degrees_per_tick = rational(360) * rational(1, 10) / 99840;
    const rational phi0 = 308 * degrees_per_tick;
    CHECK(std::round(beams::to_double(phi0) * 1000) / 1000 == doctest::Approx(0.111));
    const rational p0(1, 6);
    for (int i = 1; i <= 5; ++i) {
      INFO("C_", i);
      const code c = code::paper(i, 5, 308, 308);
      // The report's expressions, exactly, in ticks^2.
      CHECK(beams::variance_bound(c) == p0 * 308 * 308 / 6);
      CHECK(beams::cauchy_schwarz_bound(c) == rational(308 * 308) * (p0 / 3 - p0 * p0 / 4));
      const double sigma_new = std::sqrt(beams::to_double(beams::variance_bound(c))) *
                               beams::to_double(degrees_per_tick);
      const double sigma_old = std::sqrt(beams::to_double(beams::cauchy_schwarz_bound(c))) *
                               beams::to_double(degrees_per_tick);
      CHECK(std::round(sigma_new * 1e4) / 1e4 == doctest::Approx(0.0185));
      CHECK(std::round(sigma_old * 1e4) / 1e4 == doctest::Approx(0.0245));
      // "a decrease of about 25%"
      CHECK(sigma_new / sigma_old == doctest::Approx(0.756).epsilon(0.01));
      // The analysis reports the same bound, and never exceeds it once every window detects.
      for (const rational& w :
           {rational(308), rational(1000), rational(3700, 3), rational(308 * 13)}) {
        const beams::window_analysis a = analyze_window(c, w);
        CHECK(a.bound == beams::variance_bound(c));
        CHECK(a.moments.var_error <= a.bound);
      }
    }
  }

  TEST_CASE(
      "the hand-computed case 10 at W = 1/2 is reproduced by the engine and by the reference") {
    // Code "10", P = 2, gap [1, 2). Windows [tau, tau + 1/2]: tau in (1, 3/2) sees nothing;
    // tau in [0, 1/2] is an atom, (1/2, 1) a leaving segment ef = 1/2 - tau, (3/2, 2) an
    // entering segment er = 2 - tau. So p = 3/4, E[er] = 1/12, var(er) = 1/48, cov = 1/144,
    // sigma^2 = 1/72 = (W^3 / 3) / (2 * 3/2).
    const code c = code::from_bits("10");
    const beams::window_analysis a = analyze_window(c, rational(1, 2));
    CHECK(a.p_detect == rational(3, 4));
    CHECK(a.moments.mean_entering == rational(1, 12));
    CHECK(a.moments.mean_leaving == rational(-1, 12));
    CHECK(a.moments.var_entering == rational(1, 48));
    CHECK(a.moments.var_leaving == rational(1, 48));
    CHECK(a.moments.covariance == rational(1, 144));
    CHECK(a.moments.var_error == rational(1, 72));
    CHECK(a.case_label == "0");
    REQUIRE(a.support.size() == 3);
    const auto s = ref::analyze(ref::ticks_of("10", 1, 1), rational(1, 2));
    CHECK(s.p_detect == rational(3, 4));
    CHECK(s.mean_entering == rational(1, 12));
    CHECK(s.var_entering == rational(1, 48));
    CHECK(s.covariance == rational(1, 144));
    CHECK(s.var_error == rational(1, 72));
    CHECK(s.weight_atom == rational(1, 3));
    CHECK(s.weight_slanted == 0);
  }

  TEST_CASE(
      "every statistic equals the exact brute-force phase reference on random codes and windows") {
    beams_test::random_source rng(0x5eed0001);
    int cases = 0, partial = 0, slanted = 0;
    for (int n = 0; n < 300; ++n) {
      const std::string bits = beams_test::random_bits(rng);
      const long t1 = rng.uniform(1, 5), t0 = rng.uniform(1, 5);
      const code c = code::from_bits(bits, t1, t0);
      const auto ticks = ref::ticks_of(bits, t1, t0);
      // Windows from below one tick to beyond two periods, so partial detection, all cases
      // and wrap-around are covered.
      const rational w = beams_test::random_window(rng, 0, 2 * c.period() + c.longest_gap());
      INFO(bits, " t1=", t1, " t0=", t0, " W=", w);
      const beams::window_analysis a = analyze_window(c, w);
      const ref::statistics s = ref::analyze(ticks, w);
      CHECK(a.p_detect == s.p_detect);
      CHECK(a.detected_length == s.p_detect * c.period());
      REQUIRE(a.detected() == s.detected);
      if (!s.detected) continue;
      ++cases;
      partial += s.p_detect < 1;
      slanted += s.weight_slanted > 0;
      CHECK(a.moments.mean_entering == s.mean_entering);
      CHECK(a.moments.mean_leaving == s.mean_leaving);
      CHECK(a.moments.mean_error == s.mean_error);
      CHECK(a.moments.var_entering == s.var_entering);
      CHECK(a.moments.var_leaving == s.var_leaving);
      CHECK(a.moments.covariance == s.covariance);
      CHECK(a.moments.var_error == s.var_error);
      // The support's weight by kind is the measure of phases of each shape.
      rational by_kind[4];
      for (const auto& p : a.support) by_kind[static_cast<int>(p.kind)] += p.weight;
      CHECK(by_kind[static_cast<int>(support_kind::atom)] == s.weight_atom);
      CHECK(by_kind[static_cast<int>(support_kind::entering)] == s.weight_entering);
      CHECK(by_kind[static_cast<int>(support_kind::leaving)] == s.weight_leaving);
      CHECK(by_kind[static_cast<int>(support_kind::slanted)] == s.weight_slanted);
    }
    // The sample really exercises partial detection and slanted parts.
    CHECK(cases > 250);
    CHECK(partial > 10);
    CHECK(slanted > 50);
  }

  TEST_CASE(
      "the support is a probability mixture whose segments integrate to the reported moments") {
    beams_test::random_source rng(0x5eed0002);
    for (int n = 0; n < 200; ++n) {
      const std::string bits = beams_test::random_bits(rng);
      const long t1 = rng.uniform(1, 5), t0 = rng.uniform(1, 5);
      const code c = code::from_bits(bits, t1, t0);
      const rational w = beams_test::random_window(rng, 0, 2 * c.period());
      INFO(bits, " t1=", t1, " t0=", t0, " W=", w);
      const beams::window_analysis a = analyze_window(c, w);
      if (!a.detected()) continue;
      const rational longest(c.longest_gap());
      for (const auto& p : a.support) {
        CHECK(p.weight > 0);
        CHECK(p.er_from >= 0);
        CHECK(p.er_to >= 0);
        CHECK(p.er_from <= longest);
        CHECK(p.er_to <= longest);
        CHECK(p.ef_from <= 0);
        CHECK(p.ef_to <= 0);
        CHECK(p.ef_from >= -longest);
        CHECK(p.ef_to >= -longest);
        switch (p.kind) {
          case support_kind::atom:
            CHECK((p.er_from == 0 && p.er_to == 0 && p.ef_from == 0 && p.ef_to == 0));
            break;
          case support_kind::entering:
            CHECK((p.ef_from == 0 && p.ef_to == 0 && p.er_from != p.er_to));
            break;
          case support_kind::leaving:
            CHECK((p.er_from == 0 && p.er_to == 0 && p.ef_from != p.ef_to));
            break;
          case support_kind::slanted:
            CHECK(p.er_from - p.ef_from == p.er_to - p.ef_to);  // er - ef constant
            CHECK(p.er_from != p.er_to);
            break;
        }
      }
      const support_moments m = integrate_support(a.support);
      CHECK(m.total == 1);
      CHECK(m.e_er == a.moments.mean_entering);
      CHECK(m.e_ef == a.moments.mean_leaving);
      CHECK(m.e_er2 - m.e_er * m.e_er == a.moments.var_entering);
      CHECK(m.e_ef2 - m.e_ef * m.e_ef == a.moments.var_leaving);
      CHECK(m.e_cross - m.e_er * m.e_ef == a.moments.covariance);
    }
  }

  TEST_CASE("the estimator is unbiased: E[e | detected] = 0 for every code and window") {
    beams_test::random_source rng(0x5eed0003);
    for (int n = 0; n < 300; ++n) {
      const std::string bits = beams_test::random_bits(rng, 2, 24);
      const long t1 = rng.uniform(1, 5), t0 = rng.uniform(1, 5);
      const code c = code::from_bits(bits, t1, t0);
      const rational w = beams_test::random_window(rng, 0, 3 * c.period(), 9);
      INFO(bits, " t1=", t1, " t0=", t0, " W=", w);
      const beams::window_analysis a = analyze_window(c, w);
      if (!a.detected()) continue;
      CHECK(a.moments.mean_error == 0);
      CHECK(a.moments.mean_entering == -a.moments.mean_leaving);
    }
  }

  TEST_CASE(
      "generalised Theorem 1: above the longest gap sigma^2 <= sum g^3 / (6P), equal exactly "
      "without slanted parts") {
    beams_test::random_source rng(0x5eed0004);
    int equal = 0, below = 0;
    for (int n = 0; n < 300; ++n) {
      const std::string bits = beams_test::random_bits(rng);
      const long t1 = rng.uniform(1, 5), t0 = rng.uniform(1, 5);
      const code c = code::from_bits(bits, t1, t0);
      const auto ticks = ref::ticks_of(bits, t1, t0);
      const auto gaps = ref::gap_lengths(ticks);
      const long longest = gaps.empty() ? 0 : *std::max_element(gaps.begin(), gaps.end());
      const rational bound = gap_power_sum(gaps, 3) / (6 * rational(ticks.size()));
      // W >= longest gap: integers (where slanted parts often vanish) and random rationals.
      rational w = rng.chance(40)
                       ? rational(rng.uniform(std::max(longest, 1L), longest + 2 * c.period()))
                       : beams_test::random_window(rng, longest, longest + 2 * c.period());
      INFO(bits, " t1=", t1, " t0=", t0, " W=", w);
      const beams::window_analysis a = analyze_window(c, w);
      CHECK(a.bound == bound);
      CHECK(beams::variance_bound(c) == bound);
      CHECK(a.p_detect == 1);
      CHECK(a.moments.var_error <= bound);
      // "no window of that width can start and end in gaps", measured by the reference.
      const bool can_span_two_gaps = ref::analyze(ticks, w).weight_slanted > 0;
      const bool has_slanted = std::any_of(a.support.begin(), a.support.end(), [](const auto& p) {
        return p.kind == support_kind::slanted;
      });
      CHECK(has_slanted == can_span_two_gaps);
      CHECK((a.moments.var_error == bound) == !can_span_two_gaps);
      (a.moments.var_error == bound ? equal : below)++;
    }
    CHECK(equal > 30);
    CHECK(below > 30);
  }

  TEST_CASE("for isolated one-tick gaps the bound is p0 * phi0^2 / 6") {
    // C_i with t1 = t0 = phi0: two gaps of phi0 in 12 phi0, p0 = 1/6.
    for (long phi0 : {1L, 7L, 308L})
      for (int i = 1; i <= 5; ++i)
        CHECK(beams::variance_bound(code::paper(i, 5, phi0, phi0)) == rational(phi0 * phi0, 36));
  }

  TEST_CASE(
      "the old bound is eq. 20, var(er) above the longest gap; both bounds hold, the new one is "
      "tighter for p0 <= 2/3") {
    // sigma^2 = (var er + var ef + 2 cov) / 4 <= var(er) (Cauchy-Schwarz, var er = var ef), and
    // sigma^2 <= sum g^3 / (6P) (E[er ef] <= 0). Which one is smaller depends on the code:
    // old - new = sum g^3 / (6P) - (sum g^2)^2 / (4P^2); for one-tick gaps p0/6 - p0^2/4.
    beams_test::random_source rng(0x5eed0005);
    int old_tighter = 0;
    for (int n = 0; n < 150; ++n) {
      const std::string bits = beams_test::random_bits(rng);
      const long t1 = rng.uniform(1, 5), t0 = rng.uniform(1, 5);
      const code c = code::from_bits(bits, t1, t0);
      const auto ticks = ref::ticks_of(bits, t1, t0);
      const auto gaps = ref::gap_lengths(ticks);
      const rational period(ticks.size());
      const rational mean = gap_power_sum(gaps, 2) / (2 * period);
      INFO(bits, " t1=", t1, " t0=", t0);
      const rational old_bound = beams::cauchy_schwarz_bound(c);
      CHECK(old_bound == gap_power_sum(gaps, 3) / (3 * period) - mean * mean);
      CHECK(old_bound - beams::variance_bound(c) ==
            gap_power_sum(gaps, 3) / (6 * period) -
                gap_power_sum(gaps, 2) * gap_power_sum(gaps, 2) / (4 * period * period));
      old_tighter += old_bound < beams::variance_bound(c);
      const rational w =
          beams_test::random_window(rng, c.longest_gap(), c.longest_gap() + c.period());
      const beams::window_analysis a = analyze_window(c, w);
      CHECK(a.moments.var_entering == old_bound);
      CHECK(a.moments.var_leaving == old_bound);
      CHECK(a.moments.var_error <= old_bound);
      CHECK(a.moments.var_error <= beams::variance_bound(c));
    }
    CHECK(old_tighter > 0);  // codes that are mostly OFF
    // One-tick isolated gaps with p0 <= 2/3: the report's situation, the new bound is tighter.
    for (const char* bits : {"10", "110", "101111111110", "1101101110"})
      CHECK(beams::cauchy_schwarz_bound(code::from_bits(bits)) >=
            beams::variance_bound(code::from_bits(bits)));
  }

  TEST_CASE("the analysis is invariant under rotation and time reversal and scales with the tick") {
    beams_test::random_source rng(0x5eed0006);
    for (int n = 0; n < 100; ++n) {
      const std::string bits = beams_test::random_bits(rng, 2, 16);
      const long t1 = rng.uniform(1, 4), t0 = rng.uniform(1, 4), s = rng.uniform(2, 9);
      const code c = code::from_bits(bits, t1, t0);
      const rational w = beams_test::random_window(rng, 0, 2 * c.period());
      INFO(bits, " t1=", t1, " t0=", t0, " W=", w, " scale=", s);
      const beams::window_analysis a = analyze_window(c, w);
      std::string rotated = bits.substr(1) + bits[0];
      std::string reversed(bits.rbegin(), bits.rend());
      const beams::window_analysis r = analyze_window(code::from_bits(rotated, t1, t0), w);
      const beams::window_analysis b = analyze_window(code::from_bits(reversed, t1, t0), w);
      const beams::window_analysis z = analyze_window(code::from_bits(bits, s * t1, s * t0), s * w);
      CHECK(r.p_detect == a.p_detect);
      CHECK(b.p_detect == a.p_detect);
      CHECK(z.p_detect == a.p_detect);
      if (!a.detected()) continue;
      CHECK(r.moments.var_error == a.moments.var_error);
      CHECK(r.case_label == a.case_label);
      CHECK(b.moments.var_error == a.moments.var_error);
      // Time reversal swaps the roles: er becomes -ef.
      CHECK(b.moments.var_entering == a.moments.var_leaving);
      CHECK(b.moments.mean_entering == -a.moments.mean_leaving);
      CHECK(z.moments.var_error == rational(s * s) * a.moments.var_error);
      CHECK(z.moments.covariance == rational(s * s) * a.moments.covariance);
      CHECK(z.case_label == a.case_label);
    }
  }

  TEST_CASE(
      "W = 0 detects nothing and a negative window is refused with its value in the message") {
    const code c = code::paper(1, 5);
    const beams::window_analysis a = analyze_window(c, 0);
    CHECK_FALSE(a.detected());
    CHECK(a.p_detect == 0);
    CHECK(a.support.empty());
    CHECK(a.case_label == "none");
    CHECK(a.bound == rational(1, 36));
    CHECK_THROWS_AS(analyze_window(c, rational(-1, 3)), beams::input_error);
    CHECK_THROWS_WITH(analyze_window(c, rational(-1, 3)), doctest::Contains("-1/3"));
  }

  TEST_CASE("a window inside a long gap may detect nothing, and then there are no statistics") {
    // 1 followed by five zeros: with W = 1/2 some windows see nothing, and p < 1.
    const code c = code::from_bits("100000");
    const beams::window_analysis a = analyze_window(c, rational(1, 2));
    CHECK(a.p_detect == rational(3, 2) / 6);  // only tau in (-1/2, 1) detects
    CHECK(a.case_label == "0");
  }

  TEST_CASE("an all-ones code is detected at every W > 0 with variance 0 and bound 0") {
    for (const char* bits : {"1", "11", "1111111"}) {
      const code c = code::from_bits(bits, 3, 2);
      for (const rational& w : {rational(1, 5), rational(1), rational(22, 7), rational(50)}) {
        INFO(std::string(bits), " W=", w);
        const beams::window_analysis a = analyze_window(c, w);
        CHECK(a.p_detect == 1);
        CHECK(a.moments.var_error == 0);
        CHECK(a.moments.mean_error == 0);
        CHECK(a.bound == 0);
        CHECK(a.case_label == "A");
        REQUIRE(a.support.size() == 1);
        CHECK(a.support[0].kind == support_kind::atom);
        CHECK(a.support[0].weight == 1);
      }
    }
    CHECK(beams::cauchy_schwarz_bound(code::from_bits("111")) == 0);
  }

  TEST_CASE("unequal gaps spanned by one window are labelled mixed") {
    // Gaps of 1 and 2 ticks: at W = 7/2 in 1 0 1 00 the window can start in one and end in
    // the other.
    const code c = code::from_bits("10100");
    bool saw_mixed = false;
    for (long k = 1; k <= 40; ++k) {
      const rational w(k, 4);
      const beams::window_analysis a = analyze_window(c, w);
      const bool has_slanted = std::any_of(a.support.begin(), a.support.end(), [](const auto& p) {
        return p.kind == support_kind::slanted;
      });
      // At integer W a part can have zero length; the label is then the one of [W, W + 1).
      if (!has_slanted && denominator(w) != 1) CHECK((a.case_label == "0" || a.case_label == "A"));
      saw_mixed |= a.case_label == "mixed";
    }
    CHECK(saw_mixed);
  }

  TEST_CASE("to_string names every support kind") {
    CHECK(std::string(beams::to_string(support_kind::atom)) == "atom");
    CHECK(std::string(beams::to_string(support_kind::entering)) == "entering");
    CHECK(std::string(beams::to_string(support_kind::leaving)) == "leaving");
    CHECK(std::string(beams::to_string(support_kind::slanted)) == "slanted");
  }

}  // TEST_SUITE
