// Tests of identification: the facts of docs/design.md section 4, and agreement with an independent
// brute force on random families (tests/reference/identification_brute.hpp).
#include "beams/identification.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "beams/curve.hpp"
#include "beams/error.hpp"
#include "reference/identification_brute.hpp"
#include "reference/random_codes.hpp"

namespace {

using beams::code;
using beams::rational;

std::vector<code> family_of(const std::vector<std::string>& bits, beams::ticks t1 = 1,
                            beams::ticks t0 = 1) {
  std::vector<code> out;
  for (const std::string& b : bits) out.push_back(code::parse(b, t1, t0));
  return out;
}

std::vector<std::string> report_bits(int nc) {
  std::vector<std::string> out;
  for (int i = 1; i <= nc; ++i)
    out.push_back(std::string(i, '1') + "0" + std::string(2 * nc - i, '1') + "0");
  return out;
}

/// A random family of distinct codes that are not rotations of each other.
std::vector<std::string> random_family(beams_test::random_source& rng, int size, long max_len) {
  std::vector<std::string> out;
  while (static_cast<int>(out.size()) < size) {
    std::string b = beams_test::random_bits(rng, 3, max_len);
    if (b.find('0') == std::string::npos) continue;
    bool clash = false;
    for (const std::string& o : out) {
      if (o.size() != b.size()) continue;
      if ((o + o).find(b) != std::string::npos) clash = true;
    }
    if (!clash) out.push_back(b);
  }
  return out;
}

}  // namespace

namespace {
/// The reference's tolerance d (|a - b| <= d confusable, b_1 <= B + d) is the timing model's
/// absolute tolerance d/2: both measurements may be off by it (docs/design.md section 7).
beams::timing_model model_of(long d) { return beams::timing_model{rational(d, 2)}; }
}  // namespace

TEST_SUITE("identification") {
  TEST_CASE("every code of the report's Nc = 5 family has W_id = 11 bits (3388 ticks)") {
    const auto family = family_of(report_bits(5), 308, 308);
    for (std::size_t i = 0; i < family.size(); ++i) {
      CAPTURE(i);
      auto w = beams::identification_window(family, i);
      REQUIRE(w);
      CHECK(*w == 3388);
    }
    CHECK(*beams::family_identification_window(family) == 11 * 308);
  }

  TEST_CASE("the family {1^11 0, C_1..C_4} has W_id = 13 bits") {
    std::vector<std::string> bits{"111111111110"};
    for (int i = 1; i <= 4; ++i) bits.push_back(report_bits(5)[i - 1]);
    const auto family = family_of(bits, 308, 308);
    CHECK(*beams::family_identification_window(family) == 13 * 308);
    CHECK(*beams::identification_window(family, 0) == 13 * 308);
  }

  TEST_CASE("W_id(i | {i}) is the largest gap + burst + gap, by the closed form") {
    // 1101000: bursts 2 and 1, gaps 1 and 3 -> max(3 + 2 + 1, 1 + 1 + 3) = 6.
    CHECK(*beams::self_identification_window(code::from_bits("1101000")) == 6);
    CHECK(*beams::identification_window(family_of({"1101000"}), 0) == 6);
    // With t1 = 2, t0 = 3: gaps 3, 9, bursts 4, 2 -> max(9 + 4 + 3, 3 + 2 + 9) = 16.
    CHECK(*beams::self_identification_window(code::from_bits("1101000", 2, 3)) == 16);
    CHECK_FALSE(beams::self_identification_window(code::from_bits("111")));
    beams_test::random_source rng(91);
    for (int trial = 0; trial < 12; ++trial) {
      const auto bits = random_family(rng, 1, 9);
      const long t1 = rng.uniform(1, 3), t0 = rng.uniform(1, 3);
      const code c = code::from_bits(bits[0], t1, t0);
      CAPTURE(bits[0]);
      const rational w = *beams::self_identification_window(c);
      beams_test::reference::id_family f{bits, t1, t0};
      CHECK(beams_test::reference::analyze_identification(f, 0, w, 0).p_identify == 1);
      CHECK(beams_test::reference::analyze_identification(f, 0, w - rational(1, 2), 0).p_identify <
            1);
    }
  }

  TEST_CASE("P_id is 0 while no window can show a gap") {
    const auto family = family_of({"1101000", "1001110", "10"}, 2, 3);
    for (std::size_t i = 0; i < family.size(); ++i) {
      beams::ticks shortest = family[i].longest_gap();
      for (const auto& g : family[i].gaps()) shortest = std::min(shortest, g.length);
      for (const rational& w : {rational(1, 3), rational(shortest) / 2, rational(shortest)})
        CHECK(beams::analyze_identification(family, i, w).p_identify == 0);
    }
  }

  TEST_CASE("P_id is nondecreasing in W and reaches 1 at W_id, where sigma^2_id = sigma^2") {
    const auto family = family_of({"1101000", "1001110", "1110010"}, 2, 1);
    for (std::size_t i = 0; i < family.size(); ++i) {
      CAPTURE(i);
      const auto found = beams::identification_window(family, i);
      REQUIRE(found);
      const rational w_id = *found;
      const rational top = w_id + family[i].period();
      const auto curve = beams::compute_identification_curve(family, i, 0, top);
      rational previous = -1;
      for (rational w = rational(1, 4); w <= top; w += rational(5, 7)) {
        const auto v = beams::identification_value_at(curve, w);
        CHECK(v.p_identify >= previous);
        previous = v.p_identify;
      }
      for (const auto& p : curve.pieces) CHECK(p.length[1] >= 0);
      CHECK(beams::identification_value_at(curve, w_id).p_identify == 1);
      CHECK(beams::identification_value_at(curve, w_id - rational(1, 3)).p_identify < 1);
      const auto plain = beams::compute_curve(family[i], 1, top);
      for (rational w = w_id; w <= top; w += rational(3, 5)) {
        const auto v = beams::identification_value_at(curve, w);
        CHECK(v.p_identify == 1);
        CHECK(*v.bias == 0);
        CHECK(*v.variance == beams::curve_value(plain, w));
      }
    }
  }

  TEST_CASE("W_id(i | F) is the max over j of W_id(i | {i, j}), and exact against brute force") {
    beams_test::random_source rng(2026);
    for (int trial = 0; trial < 14; ++trial) {
      const int size = static_cast<int>(rng.uniform(2, 3));
      const auto bits = random_family(rng, size, 8);
      const long t1 = rng.uniform(1, 3), t0 = rng.uniform(1, 3);
      const long tolerance = rng.chance(40) ? rng.uniform(1, 2) : 0;
      const auto family = family_of(bits, t1, t0);
      beams_test::reference::id_family f{bits, t1, t0};
      for (std::size_t i = 0; i < family.size(); ++i) {
        CAPTURE(bits[0]);
        CAPTURE(bits[1]);
        CAPTURE(i);
        CAPTURE(tolerance);
        auto w = beams::identification_window(family, i, model_of(tolerance));
        rational pairwise_max = 0;
        bool never = false;
        for (std::size_t j = 0; j < family.size(); ++j) {
          if (j == i) continue;
          auto p = beams::pairwise_identification_window(family[i], family[j], model_of(tolerance));
          if (!p) never = true;
          if (p) pairwise_max = std::max(pairwise_max, rational(*p));
          // The pairwise value is itself W_id in the two-code family.
          if (p) {
            beams_test::reference::id_family pair{{bits[i], bits[j]}, t1, t0};
            CHECK(
                beams_test::reference::analyze_identification(pair, 0, *p, tolerance).p_identify ==
                1);
          }
        }
        CHECK(bool(w) == !never);
        if (!w) {
          // Some phase is never identified: even 3 periods beyond the self window fail.
          const rational far = *beams::self_identification_window(family[i]) +
                               3 * rational(family[i].period()) * family.size();
          CHECK(beams_test::reference::analyze_identification(f, i, far, tolerance).p_identify < 1);
          continue;
        }
        CHECK(*w == pairwise_max);
        CHECK(beams_test::reference::analyze_identification(f, i, *w, tolerance).p_identify == 1);
        CHECK(beams_test::reference::analyze_identification(f, i, *w - rational(1, 2), tolerance)
                  .p_identify < 1);
      }
    }
  }

  TEST_CASE("P_id, bias and sigma^2_id agree with the brute force on random families") {
    beams_test::random_source rng(77);
    for (int trial = 0; trial < 10; ++trial) {
      const auto bits = random_family(rng, static_cast<int>(rng.uniform(2, 3)), 8);
      const long t1 = rng.uniform(1, 3), t0 = rng.uniform(1, 3);
      const long tolerance = trial % 3 == 2 ? 1 : 0;
      const auto family = family_of(bits, t1, t0);
      beams_test::reference::id_family f{bits, t1, t0};
      const std::size_t i =
          static_cast<std::size_t>(rng.uniform(0, static_cast<long>(family.size()) - 1));
      const rational top = 3 * rational(family[i].period());
      const auto curve = beams::compute_identification_curve(family, i, 0, top, model_of(tolerance));
      for (int k = 0; k < 5; ++k) {
        const rational w =
            beams_test::random_window(rng, 0, static_cast<long>(3 * family[i].period()), 3);
        CAPTURE(bits[0]);
        CAPTURE(i);
        CAPTURE(beams::to_string(w));
        const auto ref = beams_test::reference::analyze_identification(f, i, w, tolerance);
        const auto exact = beams::analyze_identification(family, i, w, model_of(tolerance));
        CHECK(exact.p_identify == ref.p_identify);
        const auto v = beams::identification_value_at(curve, w);
        CHECK(v.p_identify == ref.p_identify);
        if (ref.identified) {
          CHECK(exact.identified.moments.mean_error == ref.mean_error);
          CHECK(exact.identified.moments.var_error == ref.var_error);
          CHECK(*v.bias == ref.mean_error);
          CHECK(*v.variance == ref.var_error);
        }
      }
    }
  }

  TEST_CASE("decode round trip: identifying windows decode to their own code, no other does") {
    beams_test::random_source rng(5);
    for (int trial = 0; trial < 8; ++trial) {
      const auto bits = random_family(rng, 3, 7);
      const long t1 = rng.uniform(1, 2), t0 = rng.uniform(1, 3);
      const long tolerance = trial % 2;
      const auto family = family_of(bits, t1, t0);
      beams_test::reference::id_family f{bits, t1, t0};
      for (std::size_t i = 0; i < family.size(); ++i) {
        const long q = 2, r = 2 * q;  // windows and phases on a half-tick grid
        const long width_chars = rng.uniform(1, 3 * family[i].period() * r / 2) * 2;
        const rational w(width_chars, r);
        for (long start = 1; start < family[i].period() * r; start += 2) {
          const rational tau(start, r);
          const auto d = beams::decode(family, beams::observe_window(family[i], tau, w), beams::timing_model{tolerance});
          const bool brute =
              beams_test::reference::identifies_at(f, i, r, start, width_chars, tolerance);
          CAPTURE(bits[i]);
          CAPTURE(beams::to_string(tau));
          CAPTURE(beams::to_string(w));
          CHECK((d.identified && *d.identified == i) == brute);
          // i itself is always consistent with its own observation, when it shows anything.
          if (!d.consistent.empty())
            CHECK(std::find(d.consistent.begin(), d.consistent.end(), i) != d.consistent.end());
        }
      }
    }
  }

  TEST_CASE("observation: bursts cut at the window ends, gaps exact, decoded by the family") {
    const code c = code::from_bits("110111110", 1, 1);           // bursts 2, 5; gaps 1, 1
    const auto o = beams::observe_window(c, rational(3, 2), 6);  // [1.5, 7.5]
    REQUIRE(o.bursts.size() == 2);
    CHECK(o.bursts[0] == rational(1, 2));
    CHECK(o.gaps[0] == 1);
    CHECK(o.bursts[1] == rational(9, 2));
    const auto family = family_of({"110111110", "101111110"});
    const auto d = beams::decode(family, o);
    // 1/2, 1, 9/2 fits 2,1,5 and 1,1,6 (first and last bursts are lower bounds).
    CHECK(d.consistent == std::vector<std::size_t>{0, 1});
    CHECK_FALSE(d.identified);
    beams::observed_durations longer{{rational(2), rational(5), rational(1)},
                                     {rational(1), rational(1)}};
    CHECK(*beams::decode(family, longer).identified == 0);
  }

  TEST_CASE("bad inputs are refused naming them") {
    const auto family = family_of({"110", "100"});
    CHECK_THROWS_AS(beams::analyze_identification(family, 2, 1), beams::input_error);
    CHECK_THROWS_AS(beams::make_timing_model(-1, 0, 0, 1), beams::input_error);
    CHECK_THROWS_AS(beams::make_timing_model(0, 1, 0, 1), beams::input_error);
    beams::observed_durations bad{{rational(1)}, {rational(1)}};
    CHECK_THROWS_AS(beams::decode(family, bad), beams::input_error);
  }

  TEST_CASE("a rotation of i in the family means i is never identified") {
    const auto family = family_of({"1101000", "0001101"});
    CHECK_FALSE(beams::pairwise_identification_window(family[0], family[1]));
    CHECK_FALSE(beams::identification_window(family, 0));
    CHECK(beams::analyze_identification(family, 0, 50).p_identify == 0);
  }

  TEST_CASE("a code ON throughout is one burst in every window, never a gap of 0") {
    // Found by tests/fuzz/identification_fuzz.cpp: the copies of its one run touch.
    const auto family = family_of({"111", "110"}, 2, 1);
    for (const rational& tau : {rational(0), rational(1, 2), rational(5)})
      for (const rational& w : {rational(1), rational(6), rational(25, 2)}) {
        const beams::observed_durations o = beams::observe_window(family[0], tau, w);
        REQUIRE(o.bursts.size() == 1);
        CHECK(o.gaps.empty());
        CHECK(o.bursts.front() == w);
        const beams::decoding d = beams::decode(family, o);
        CHECK_FALSE(d.identified);  // no gap seen: not enough to identify
      }
  }
}
