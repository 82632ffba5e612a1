// Tests for candidate generation: counts against Burnside/Lucas and brute force, limits, CLI.
#include "beams/search/candidates.hpp"

#include <doctest/doctest.h>

#include <numeric>

#include "beams/error.hpp"
#include "beams/json.hpp"
#include "beams/rational.hpp"
#include "search/search_test_util.hpp"

namespace {

using namespace beams;
using namespace beams::search;
using beams::search::testing::brute_candidates;
using beams::search::testing::run_cli;

big_int lucas(int n) {  // L_1 = 1, L_2 = 3, L_n = L_{n-1} + L_{n-2}
  big_int a = 2, b = 1;
  for (int k = 1; k < n; ++k) {
    big_int c = a + b;
    a = b;
    b = c;
  }
  return b;
}

int phi(int n) {
  int count = 0;
  for (int k = 1; k <= n; ++k) count += std::gcd(k, n) == 1;
  return count;
}

/// Necklaces by Burnside's lemma: (1/n) sum_{d | n} phi(n/d) fixed(d).
template <class F>
big_int burnside(int n, F fixed) {
  big_int sum = 0;
  for (int d = 1; d <= n; ++d)
    if (n % d == 0) sum += phi(n / d) * fixed(d);
  CHECK(sum % n == 0);
  return sum / n;
}

/// Cyclic no-00 strings of length d with at least one 0, every run of ones at most
/// `max_ones`: cut the cycle into blocks 1^a 0 (a in 1..max_ones, block length b = a + 1);
/// a cyclic string with a marked origin is a composition of d into such blocks plus the
/// origin's offset inside the first block, so the count is sum_b b * C(d - b), with C the
/// number of compositions into block lengths.
big_int no00_strings(int d, int max_ones) {
  std::vector<big_int> compositions(static_cast<std::size_t>(d) + 1, 0);
  compositions[0] = 1;
  for (int m = 1; m <= d; ++m)
    for (int b = 2; b <= std::min(m, max_ones + 1); ++b)
      compositions[static_cast<std::size_t>(m)] += compositions[static_cast<std::size_t>(m - b)];
  big_int total = 0;
  for (int b = 2; b <= std::min(d, max_ones + 1); ++b)
    total += b * compositions[static_cast<std::size_t>(d - b)];
  return total;
}

run_limits no00(int max_on) {
  return {1, max_on, 1, 1};
}

}  // namespace

TEST_SUITE("candidates") {
  TEST_CASE(
      "the block count of cyclic no-00 strings is the Lucas number minus the all-ones string") {
    for (int d = 1; d <= 64; ++d) CHECK(no00_strings(d, 64) == lucas(d) - 1);
  }

  TEST_CASE("no-00 necklace counts agree with Burnside over Lucas numbers for every L up to 40") {
    // Unlimited bursts: necklaces of cyclic no-00 strings, minus the all-ones necklace.
    for (int length = 1; length <= 40; ++length) {
      CAPTURE(length);
      const big_int expected = burnside(length, [](int d) { return lucas(d); }) - 1;
      const run_limits limits = no00(max_length);
      CHECK(big_int(count_candidates(length, limits)) == expected);
      CHECK(big_int(for_each_candidate(length, limits, [](std::uint64_t) { return true; })) ==
            expected);
    }
  }

  TEST_CASE(
      "default-limit counts (no 00, at most 16 ones in a row) agree with Burnside for every L up "
      "to 40") {
    for (int length = 1; length <= 40; ++length) {
      CAPTURE(length);
      const big_int expected = burnside(length, [](int d) { return no00_strings(d, 16); });
      const run_limits limits = to_run_limits(receiver_limits{});
      CHECK(limits == no00(16));
      CHECK(big_int(count_candidates(length, limits)) == expected);
      CHECK(big_int(for_each_candidate(length, limits, [](std::uint64_t) { return true; })) ==
            expected);
    }
    CHECK(count_candidates(12, no00(16)) == 30);  // the report's length for Nc = 5
  }

  TEST_CASE("counts up to 64 bits agree with Burnside without enumerating") {
    for (int length : {48, 57, 63, 64}) {
      CAPTURE(length);
      CHECK(big_int(count_candidates(length, no00(16))) ==
            burnside(length, [](int d) { return no00_strings(d, 16); }));
      CHECK(big_int(count_candidates(length, no00(max_length))) ==
            burnside(length, [](int d) { return lucas(d); }) - 1);
    }
    // All binary necklaces of 64 bits but the two constant ones.
    CHECK(big_int(count_candidates(64, {1, max_length, 1, max_length})) ==
          burnside(64, [](int d) { return big_int(1) << d; }) - 2);
  }

  TEST_CASE("the generator lists exactly the brute-force necklaces under other limits") {
    const std::vector<run_limits> cases = {
        {1, 16, 1, 1},         {1, max_length, 1, 2},          {2, 4, 2, 3},
        {3, 3, 1, 2},          {1, max_length, 1, max_length}, {1, 2, 1, max_length},
        {4, max_length, 2, 2}, {1, 5, 3, max_length}};
    for (const run_limits& limits : cases) {
      for (int length = 1; length <= 16; ++length) {
        CAPTURE(length);
        CAPTURE(limits.min_on);
        CAPTURE(limits.max_on);
        CAPTURE(limits.min_off);
        CAPTURE(limits.max_off);
        const std::vector<std::string> expected = brute_candidates(length, limits);
        std::vector<std::string> listed;
        for (std::uint64_t bits : list_candidates(length, limits))
          listed.push_back(to_bits(bits, length));
        CHECK(listed == expected);  // same necklaces, same (lexicographic) order
        CHECK(count_candidates(length, limits) == expected.size());
      }
    }
  }

  TEST_CASE(
      "each listed candidate is its least rotation and meets the limits; periodic ones are kept") {
    const run_limits limits = no00(16);
    const std::vector<std::uint64_t> list = list_candidates(12, limits);
    for (std::size_t k = 0; k < list.size(); ++k) {
      CHECK(canonical_rotation(list[k], 12) == list[k]);
      CHECK(meets_limits(list[k], 12, limits));
      if (k > 0) CHECK(list[k - 1] < list[k]);
    }
    auto listed = [&](const char* bits) {
      return std::find(list.begin(), list.end(), from_bits(bits)) != list.end();
    };
    CHECK(listed("010101010101"));  // (01)^6
    CHECK(listed("011111011111"));  // the report's C_5 = (1^5 0)^2, as a necklace
    CHECK(!listed("001111111111"));
    CHECK(canonical_rotation(from_bits("101111111110"), 12) == from_bits("010111111111"));
  }

  TEST_CASE("microsecond limits become run lengths in bits, and every limit can be lifted") {
    receiver_limits limits;
    CHECK(to_run_limits(limits) == run_limits{1, 16, 1, 1});  // 16 * 30.8 = 492.8 <= 500 < 523.6
    CHECK(to_ticks(limits).t1 == 308);
    CHECK(to_ticks(limits).t0 == 308);
    limits.burst_us = parse_us_range("22:", "--burst-us");
    CHECK(to_run_limits(limits).max_on == max_length);
    limits.burst_us = parse_us_range("62:200", "--burst-us");  // 2 bits = 61.6 us is too short
    CHECK(to_run_limits(limits).min_on == 3);
    CHECK(to_run_limits(limits).max_on == 6);
    limits.max_zero_run = std::nullopt;
    limits.gap_us = parse_us_range("26:100", "--gap-us");
    CHECK(to_run_limits(limits).max_off == 3);
    limits.gap_us = parse_us_range(":", "--gap-us");
    CHECK(to_run_limits(limits).max_off == max_length);
    limits.t0_us = rational(1, 5);  // 0.2 us zeros: 2 ticks
    CHECK(to_ticks(limits).t0 == 2);
  }

  TEST_CASE("bad limits are refused with a message naming the input") {
    receiver_limits limits;
    limits.burst_us = parse_us_range("40:50", "--burst-us");  // 30.8 < 40, 61.6 > 50
    CHECK_THROWS_WITH_AS(to_run_limits(limits), doctest::Contains("burst_us 40:50"), input_error);
    CHECK_THROWS_WITH_AS(parse_us_range("500:22", "--burst-us"),
                         doctest::Contains("contradictory --burst-us '500:22'"), input_error);
    CHECK_THROWS_AS(parse_us_range("22", "--burst-us"), input_error);
    CHECK_THROWS_AS(parse_us_range("-1:", "--gap-us"), input_error);
    CHECK_THROWS_AS(parse_max_zero_run("0"), input_error);
    CHECK(!parse_max_zero_run("none"));
    limits = receiver_limits{};
    limits.t1_us = rational(3085, 100);
    CHECK_THROWS_WITH_AS(to_ticks(limits), doctest::Contains("t1_us '30.85'"), input_error);
    CHECK_THROWS_WITH_AS(checked_length(65, "--length"), doctest::Contains("--length '65'"),
                         input_error);
    CHECK_THROWS_AS(checked_length(0, "--length"), input_error);
  }

  TEST_CASE("beams-design candidates lists, counts, and refuses bad input with exit status 2") {
    auto r = run_cli("candidates --length 12 --count --format json");
    CHECK(r.status == 0);
    CHECK(json::parse(r.out).at("count").number_text() == "30");
    r = run_cli("candidates --length 8");
    CHECK(r.status == 0);
    CHECK(r.out == "01010101\n01010111\n01011011\n01011111\n01101111\n01110111\n01111111\n");
    r = run_cli("candidates --length 10 --format json");
    CHECK(r.status == 0);
    const json doc = json::parse(r.out);
    CHECK(doc.at("codes").size() == 14);
    CHECK(doc.at("count").number_text() == "14");
    r = run_cli("candidates --length 64 --count");
    CHECK(r.status == 0);
    CHECK(r.out == std::to_string(count_candidates(64, no00(16))) + "\n");
    r = run_cli("candidates --length 12 --count --burst-us 22: --max-zero-run none --gap-us :");
    CHECK(r.out == "350\n");  // 352 binary necklaces of 12 bits, minus the two constant ones
    r = run_cli("candidates --length 65 --count");
    CHECK(r.status == 2);
    CHECK(r.err.find("--length '65'") != std::string::npos);
    r = run_cli("candidates --length 12 --burst-us 40:50");
    CHECK(r.status == 2);
    CHECK(r.err.find("impossible limits") != std::string::npos);
    r = run_cli("candidates --length 12 --format xml");
    CHECK(r.status == 2);
    CHECK(r.err.find("xml") != std::string::npos);
  }
}
