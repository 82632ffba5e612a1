// Tests of the code model: bit strings, the report's codes, merging of runs, bad input.
#include "beams/code.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "beams/error.hpp"
#include "input_errors.hpp"
#include "reference/brute_force.hpp"
#include "reference/random_codes.hpp"

namespace {

using beams::code;
using beams::run;

using beams::testing::error_of;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_SUITE("code") {
  TEST_CASE("paper:I is the report's C_I = 1^I 0 1^(10-I) 0 and paper:I/NC uses 2 NC bits") {
    CHECK(code::parse("paper:1").bits() == "101111111110");
    CHECK(code::parse("paper:2").bits() == "110111111110");
    CHECK(code::parse("paper:3").bits() == "111011111110");
    CHECK(code::parse("paper:4").bits() == "111101111110");
    CHECK(code::parse("paper:5").bits() == "111110111110");
    CHECK(code::parse("paper:2/3").bits() == "11011110");
    CHECK(code::parse("paper:1/1").bits() == "1010");
    CHECK(code::parse("paper:7/7").bits() == "1111111011111110");
    for (int i = 1; i <= 5; ++i) {
      INFO("C_", i);
      const code c = code::paper(i, 5);
      CHECK(c.bits() == code::parse("paper:" + std::to_string(i) + "/5").bits());
      CHECK(c.period() == 12);
      CHECK(c.longest_gap() == 1);
      CHECK(c.gaps().size() == 2);
      CHECK(c.runs().size() == 4);
      CHECK(c.primitive_runs() == (i == 5 ? 2u : 4u));
    }
    const code big = code::paper(3, 5, 308, 308);
    CHECK(big.period() == 3696);
    CHECK(big.longest_gap() == 308);
  }

  TEST_CASE("a bit string becomes cyclic runs with t1/t0 durations, equal neighbours merged") {
    const code c = code::from_bits("1100111", 2, 3);
    // 11 00 111 -> cyclically ON(2) OFF(2) ON(3) -> ON(3 + 2) OFF(2): one ON run, one gap.
    CHECK(c.period() == 2 * 5 + 3 * 2);
    REQUIRE(c.runs().size() == 2);
    CHECK(c.gaps().size() == 1);
    CHECK(c.gaps()[0].start == 4);
    CHECK(c.gaps()[0].length == 6);
    CHECK(c.longest_gap() == 6);
    CHECK(c.bits() == "1100111");
    // The merged ON run starts where the trailing 111 starts: tick 4 + 6 = 10.
    CHECK(c.runs().front() == run{true, 10});
    CHECK(c.origin() == 10);
    CHECK(c.label() == "1100111 (t1=2, t0=3)");
    CHECK(code::from_bits("1100111").label() == "1100111");
  }

  TEST_CASE("on_at follows the bit string tick by tick, cyclically") {
    beams_test::random_source rng(0x5eed0301);
    for (int n = 0; n < 100; ++n) {
      const std::string bits = beams_test::random_bits(rng);
      const long t1 = rng.uniform(1, 5), t0 = rng.uniform(1, 5);
      const code c = code::from_bits(bits, t1, t0);
      const auto ticks = beams_test::reference::ticks_of(bits, t1, t0);
      INFO(bits, " t1=", t1, " t0=", t0);
      REQUIRE(c.period() == static_cast<long>(ticks.size()));
      for (long t = -c.period(); t < 2 * c.period(); ++t)
        CHECK(c.on_at(t) == ticks[((t % c.period()) + c.period()) % c.period()]);
    }
  }

  TEST_CASE("runs alternate, gaps match the OFF stretches counted tick by tick") {
    beams_test::random_source rng(0x5eed0302);
    for (int n = 0; n < 200; ++n) {
      const std::string bits = beams_test::random_bits(rng);
      const long t1 = rng.uniform(1, 5), t0 = rng.uniform(1, 5);
      const code c = code::from_bits(bits, t1, t0);
      INFO(bits, " t1=", t1, " t0=", t0);
      const auto& runs = c.runs();
      long total = 0, longest = 0;
      for (std::size_t k = 0; k < runs.size(); ++k) {
        CHECK(runs[k].duration >= 1);
        if (runs.size() > 1) CHECK(runs[k].on != runs[(k + 1) % runs.size()].on);
        total += runs[k].duration;
      }
      CHECK(total == c.period());
      auto expected =
          beams_test::reference::gap_lengths(beams_test::reference::ticks_of(bits, t1, t0));
      std::vector<long> got;
      for (const auto& g : c.gaps()) {
        got.push_back(g.length);
        longest = std::max<long>(longest, g.length);
        CHECK(g.start >= 0);
        CHECK(g.start < c.period());
        // The gap really is OFF from its start, and ON just before and just after.
        CHECK_FALSE(c.on_at(g.start));
        CHECK_FALSE(c.on_at(g.start + g.length - 1));
        CHECK(c.on_at(g.start - 1));
        CHECK(c.on_at(g.start + g.length));
      }
      std::sort(expected.begin(), expected.end());
      std::sort(got.begin(), got.end());
      CHECK(got == expected);
      CHECK(c.longest_gap() == longest);
    }
  }

  TEST_CASE("primitive_runs finds the shortest repeating block") {
    CHECK(code::from_bits("111110111110").primitive_runs() == 2);
    CHECK(code::from_bits("101010").primitive_runs() == 2);
    CHECK(code::from_bits("110100").primitive_runs() == 4);
    CHECK(code::from_bits("1101011010").primitive_runs() == 4);
    CHECK(code::from_bits("1111").primitive_runs() == 1);
  }

  TEST_CASE("from_runs merges equal neighbours, cyclically, and keeps the origin") {
    const code c = code::from_runs({{true, 2}, {true, 3}, {false, 4}, {true, 1}}, 5);
    // ON 5, OFF 4, ON 1 -> ON 1+5 starting at 5 - 1 = 4, then OFF 4 at 4 + 6 = 10.
    CHECK(c.period() == 10);
    REQUIRE(c.runs().size() == 2);
    CHECK(c.runs()[0] == run{true, 6});
    CHECK(c.runs()[1] == run{false, 4});
    CHECK(c.origin() == 4);
    REQUIRE(c.gaps().size() == 1);
    CHECK(c.gaps()[0].start == 0);  // 10 mod 10
    CHECK(c.bits().empty());
    CHECK(c.label() == "ON6 OFF4");
  }

  TEST_CASE("an all-ones code is valid: one ON run, no gap") {
    const code c = code::from_bits("1111", 3, 7);
    CHECK(c.period() == 12);
    CHECK(c.gaps().empty());
    CHECK(c.longest_gap() == 0);
    REQUIRE(c.runs().size() == 1);
    CHECK(c.runs()[0].on);
    CHECK(code::from_bits("1").period() == 1);
  }

  TEST_CASE("bad bit strings throw input_error naming the input") {
    CHECK(contains(error_of([] { code::from_bits(""); }), "''"));
    CHECK(contains(error_of([] { code::from_bits("10a1"); }), "'10a1'"));
    CHECK(contains(error_of([] { code::from_bits("1 0"); }), "'1 0'"));
    CHECK(contains(error_of([] { code::from_bits("0000"); }), "'0000'"));
    CHECK(contains(error_of([] { code::from_bits("0"); }), "'0'"));
    CHECK(contains(error_of([] { code::parse("1012"); }), "'1012'"));
    for (const char* bad :
         {"", "10a1", "0000", "2", "paper:0", "paper:6", "paper:x", "paper:", "paper:1/",
          "paper:2/1", "paper:1/0", "paper:-1", "paper:1/2/3", "paper: 1", "PAPER:1"})
      CHECK_THROWS_AS(code::parse(bad), beams::input_error);
    CHECK(contains(error_of([] { code::parse("paper:x"); }), "paper:x"));
    CHECK(contains(error_of([] { code::parse("paper:6"); }), "6"));
    CHECK(contains(error_of([] { code::parse("paper:1/0"); }), "0"));
  }

  TEST_CASE("zero, negative and huge durations are refused with their value") {
    CHECK(contains(error_of([] { code::from_bits("10", 0, 1); }), "'0'"));
    CHECK(contains(error_of([] { code::from_bits("10", 1, -3); }), "'-3'"));
    CHECK(contains(error_of([] { code::from_bits("10", beams::max_symbol_ticks + 1, 1); }),
                   "1000001"));
    CHECK(contains(error_of([] { code::from_bits("10", 1, 0); }), "t0"));
    CHECK(contains(error_of([] { code::from_bits("10", 0, 1); }), "t1"));
    CHECK_NOTHROW(code::from_bits("10", beams::max_symbol_ticks, beams::max_symbol_ticks));
    // The period limit: 101 symbols of 10^6 ticks exceed 10^8.
    CHECK_THROWS_AS(code::from_bits(std::string(100, '1') + "0", beams::max_symbol_ticks, 1),
                    beams::input_error);
    CHECK_NOTHROW(code::from_bits(std::string(100, '1'), beams::max_symbol_ticks, 1));
    CHECK(contains(error_of([] { beams::checked_symbol_ticks(0, "--t1"); }), "--t1"));
    CHECK(contains(error_of([] { beams::checked_symbol_ticks(-5, "--t0"); }), "'-5'"));
    CHECK(contains(error_of([] { beams::checked_symbol_ticks(99999999999LL, "--t0"); }),
                   "99999999999"));
    CHECK(beams::checked_symbol_ticks(308, "--t1") == 308);
  }

  TEST_CASE("from_runs refuses empty, all-OFF and non-positive runs") {
    CHECK_THROWS_AS(code::from_runs({}), beams::input_error);
    CHECK_THROWS_AS(code::from_runs({{false, 3}}), beams::input_error);
    CHECK_THROWS_AS(code::from_runs({{true, 0}, {false, 1}}), beams::input_error);
    CHECK_THROWS_AS(code::from_runs({{true, 2}, {false, -1}}), beams::input_error);
    CHECK_THROWS_AS(code::from_runs({{true, beams::max_period_ticks}, {false, 1}}),
                    beams::input_error);
    CHECK(contains(error_of([] { code::from_runs({{true, 0}, {false, 1}}); }), "0"));
  }

}  // TEST_SUITE
