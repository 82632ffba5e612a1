// Tests for the search's scoring: the closed forms on the runs (search/fast_score.cpp) give
// the same rationals as the full exact curve (score_reference) on every candidate tried.
#include "beams/search/scoring.hpp"

#include <doctest/doctest.h>

#include <cstdint>
#include <optional>
#include <vector>

#include "../../search/fast_score.hpp"
#include "beams/error.hpp"
#include "beams/search/candidates.hpp"

namespace {

using namespace beams;
using namespace beams::search;

struct tally {
  long codes = 0, closed_form = 0;
};

/// On every candidate of `length`: the pool's closed forms (one closed_form_scorer, as
/// score_candidates uses them) and score both equal score_reference, the full exact curve;
/// the closed forms answer exactly where the version before issue 19 did. Counts how many
/// the closed forms answered (so a test can require that they are the path actually taken).
void compare_all(int length, const run_limits& limits, symbol_ticks d,
                 const std::optional<window_range>& window, tally& t) {
  const search::detail::closed_form_scorer pool_scorer(length, d, window);
  for_each_candidate(length, limits, [&](std::uint64_t bits) {
    const code c = to_code(bits, length, d);
    if (window && window->from < c.longest_gap()) return true;
    const code_score ref = search::detail::score_reference(bits, length, d, window);
    INFO("code ", to_bits(bits, length), " length ", length);
    const std::optional<code_score> closed = pool_scorer(bits);
    if (closed) {
      CHECK(closed->worst == ref.worst);
      CHECK(closed->mean == ref.mean);
      ++t.closed_form;
    }
    CHECK(closed.has_value() ==
          search::detail::fast_score_baseline(bits, length, d, window).has_value());
    const code_score s = score(bits, length, d, window);
    CHECK(s.worst == ref.worst);
    CHECK(s.mean == ref.mean);
    ++t.codes;
    return true;
  });
}

const run_limits default_limits = to_run_limits(receiver_limits{});
const symbol_ticks bits_308{308, 308};

/// [1 / 3600 s, 10 / 3600 s] in 0.1 us ticks: 1..10 degrees at 10 rev/s.
const window_range one_to_ten_degrees{rational(25000, 9), rational(250000, 9)};

}  // namespace

TEST_SUITE("scoring") {
  TEST_CASE("one period: the closed forms equal the exact curve on every candidate, L = 16..24") {
    tally t;
    for (int length = 16; length <= 24; ++length)
      compare_all(length, default_limits, bits_308, std::nullopt, t);
    CHECK(t.codes == 12009);          // every candidate of the default limits
    CHECK(t.closed_form == t.codes);  // t1 = t0, no 00: every ON run covers the only gap length
  }

  TEST_CASE("1..10 degrees at 10 rev/s: the closed forms equal the exact curve, L = 16..24") {
    tally t;
    for (int length = 16; length <= 24; ++length)
      compare_all(length, default_limits, bits_308, one_to_ten_degrees, t);
    CHECK(t.codes == 12009);
    CHECK(t.closed_form == t.codes);
  }

  TEST_CASE("t1 != t0, and ranges inside one period, from the gap, or ending in a bump") {
    // 33 us ones and 30.8 us zeros: P depends on the weight, ON runs still cover the gaps.
    tally t;
    for (int length = 16; length <= 24; ++length) {
      compare_all(length, default_limits, {330, 308}, std::nullopt, t);
      compare_all(length, default_limits, {330, 308},
                  window_range{rational(2000, 3), rational(25000, 3)}, t);
      // Starting at the longest gap, ending inside the first period, a denominator of 7.
      compare_all(length, default_limits, bits_308, window_range{rational(308), rational(9001, 7)},
                  t);
    }
    CHECK(t.codes == 3 * 12009);
    CHECK(t.closed_form == t.codes);
    // A short range that meets no width free of gap-to-gap windows: the curve engine's worst.
    tally short_range;
    for (int length = 16; length <= 20; ++length)
      compare_all(length, default_limits, bits_308,
                  window_range{rational(1000), rational(1000) + rational(1, 3)}, short_range);
    CHECK(short_range.codes == 142 + 210 + 327 + 491 + 763);
    CHECK(short_range.closed_form < short_range.codes);
  }

  TEST_CASE("a range starting below the longest gap is refused by every path") {
    const window_range below{rational(200), rational(25000)};
    for_each_candidate(20, default_limits, [&](std::uint64_t bits) {
      CHECK_FALSE(search::detail::fast_score(bits, 20, bits_308, below));
      CHECK_THROWS_AS(score(bits, 20, bits_308, below), input_error);
      return true;
    });
  }

  TEST_CASE("unequal symbols, runs of zeros and short ranges: identical, or the curve engine") {
    // t1 < t0 makes some ON runs shorter than the gaps (no closed-form worst: fallback);
    // zero runs of 1..3 bits give unequal gap lengths and all bump shapes.
    const run_limits zeros_to_three{1, max_length, 1, 3};
    tally t;
    for (int length = 6; length <= 13; ++length) {
      compare_all(length, zeros_to_three, {3, 2}, std::nullopt, t);
      compare_all(length, zeros_to_three, {2, 3}, std::nullopt, t);
      compare_all(length, zeros_to_three, {5, 5}, std::nullopt, t);
      // Ranges with different denominators, shorter and longer than a period.
      compare_all(length, zeros_to_three, {5, 5}, window_range{rational(31, 2), rational(200, 3)},
                  t);
      compare_all(length, zeros_to_three, {3, 2}, window_range{rational(16), rational(17)}, t);
      compare_all(length, zeros_to_three, {5, 5}, window_range{rational(15), rational(1001, 7)}, t);
      compare_all(length, zeros_to_three, {4, 1},
                  window_range{rational(40, 3), rational(40, 3) + rational(1, 1000)}, t);
      // Codes like 111000, a gap as long as its ON run (the bump spans the whole period), and
      // a denominator of 4099: the scaled bumps (about 18 g^4 q^4) exceed 64 bits, so the
      // 128-bit arithmetic answers.
      compare_all(length, zeros_to_three, {7, 7},
                  window_range{rational(21), rational(500) + rational(1, 4099)}, t);
    }
    CHECK(t.closed_form > 1000);
    CHECK(t.closed_form < t.codes);  // the fallback is exercised as well
  }

  TEST_CASE("the closed forms match the report's one-period formulas") {
    // C_2 of the report: two isolated zeros in 12 bits, unit symbols: worst 1/36 (the bound
    // sum g^3/(6P)), mean sum g^3/(6P) - (sum g^2)^2/(8P^2).
    const auto s = search::detail::fast_score(0b110111111110, 12, {1, 1}, std::nullopt);
    REQUIRE(s);
    CHECK(s->worst == exact_real(rational(1, 36)));
    CHECK(s->mean == rational(2, 72) - rational(4, 8 * 144));
    // 100: a 2-tick gap beside a 1-tick ON run, so no width in the range is free of
    // gap-to-gap windows at the start: the closed forms step aside for the curve engine.
    CHECK_FALSE(search::detail::fast_score(0b100, 3, {1, 1}, std::nullopt));
    CHECK(search::score(0b100, 3, {1, 1}, std::nullopt).mean ==
          search::detail::score_reference(0b100, 3, {1, 1}, std::nullopt).mean);
  }
}
