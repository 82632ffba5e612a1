// Tests of the turret simulator against a tick-by-tick simulation written here, the exact engine
// and the report.
#include "beams/simulation.hpp"

#include <doctest/doctest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "beams/analysis.hpp"
#include "beams/code.hpp"
#include "beams/error.hpp"
#include "beams/json.hpp"
#include "cli_runner.hpp"
#include "input_errors.hpp"

namespace {

using beams::code;
using beams::rational;

/// The carrier tick by tick over one period, from the bit string alone (shares nothing with
/// src/): ticks[t] is true when tick [t, t + 1) carries the beacon.
std::vector<bool> expand(const std::string& bits, long t1, long t0) {
  std::vector<bool> ticks;
  for (char b : bits)
    for (long k = 0; k < (b == '1' ? t1 : t0); ++k) ticks.push_back(b == '1');
  return ticks;
}

struct direct_turn {
  bool detected = false;
  rational er, ef;
};

/// The receiver by hand: walk the ticks the window [tau, tau + W] covers (tau an integer);
/// a tick counts when the window covers a positive length of it.
direct_turn direct_observe(const std::vector<bool>& ticks, long tau, const rational& w) {
  const long p = static_cast<long>(ticks.size());
  direct_turn out;
  rational end = rational(tau) + w;
  long first_on = -1, last_on = -1;
  for (long t = tau; rational(t) < end; ++t) {
    if (ticks[static_cast<std::size_t>(((t % p) + p) % p)]) {
      if (first_on < 0) first_on = t;
      last_on = t;
    }
  }
  if (first_on < 0) return out;
  out.detected = true;
  out.er = rational(first_on - tau);
  rational last_instant = rational(last_on + 1) < end ? rational(last_on + 1) : end;
  out.ef = last_instant - end;
  return out;
}

struct direct_stats {
  long turns = 0, detections = 0, distinct = 0;
  rational bias, variance;
};

direct_stats direct_lattice(const std::vector<bool>& ticks, long turret_period, long offset,
                            long turns, const rational& w) {
  const long p = static_cast<long>(ticks.size());
  direct_stats s;
  s.turns = turns;
  std::set<long> phases;
  rational sum = 0, sum2 = 0;
  for (long k = 0; k < turns; ++k) {
    long tau = static_cast<long>((offset + static_cast<__int128>(k) * turret_period) % p);
    phases.insert(tau);
    direct_turn t = direct_observe(ticks, tau, w);
    if (!t.detected) continue;
    ++s.detections;
    rational e = (t.er + t.ef) / 2;
    sum += e;
    sum2 += e * e;
  }
  s.distinct = static_cast<long>(phases.size());
  if (s.detections > 0) {
    s.bias = sum / s.detections;
    s.variance = sum2 / s.detections - s.bias * s.bias;
  }
  return s;
}

/// The receiver by hand at any rational phase: the ticks the window [tau, tau + W] overlaps
/// with positive length, walked one by one (shares nothing with src/).
direct_turn direct_observe_at(const std::vector<bool>& ticks, const rational& tau,
                              const rational& w) {
  const long p = static_cast<long>(ticks.size());
  const rational end = tau + w;
  direct_turn out;
  bool seen = false;
  rational first_instant, last_instant;
  for (long t = static_cast<long>(beams::floor(tau)); rational(t) < end; ++t) {
    if (!ticks[static_cast<std::size_t>(((t % p) + p) % p)]) continue;
    const rational lo = std::max(rational(t), tau), hi = std::min(rational(t + 1), end);
    if (!(lo < hi)) continue;
    if (!seen) first_instant = lo;
    seen = true;
    last_instant = hi;
  }
  if (!seen) return out;
  out.detected = true;
  out.er = first_instant - tau;
  out.ef = last_instant - end;
  return out;
}

/// A random big integer with exactly `bits` bits.
beams::big_int random_big(std::mt19937_64& rng, unsigned bits) {
  beams::big_int v = 1;
  for (unsigned k = 1; k < bits; ++k) v = 2 * v + static_cast<int>(rng() & 1);
  return v;
}

using outcome = beams::testing::cli_outcome;
using beams::testing::run_cli;

using beams::testing::error_of;

}  // namespace

TEST_SUITE("simulation") {
  TEST_CASE("observe sees only ON time of positive length at the window ends") {
    // 1^3 0^2 1^1 0^1 with one-tick symbols: ON [0,3), OFF [3,5), ON [5,6), OFF [6,7).
    code c = code::from_bits("1110010");
    auto o = beams::observe(c, 3, 2);  // [3, 5]: the ON run starting at 5 touches only the end
    CHECK_FALSE(o.detected);
    o = beams::observe(c, 3, rational(5, 2));  // [3, 5.5]: first ON at 5, still ON at the end
    REQUIRE(o.detected);
    CHECK(o.entering_error == 2);
    CHECK(o.leaving_error == 0);
    o = beams::observe(c, 2, 3);  // [2, 5]: ON [2,3), then a gap up to the end
    REQUIRE(o.detected);
    CHECK(o.entering_error == 0);
    CHECK(o.leaving_error == -2);
    o = beams::observe(c, 3, 4);  // [3, 7]: starts in a gap, ends in the next gap's first tick
    REQUIRE(o.detected);
    CHECK(o.entering_error == 2);
    CHECK(o.leaving_error == -1);
    o = beams::observe(c, rational(-1, 2), 1);  // phases are taken modulo the period
    REQUIRE(o.detected);
    CHECK(o.entering_error == rational(1, 2));
    CHECK(o.leaving_error == 0);
    CHECK(beams::observe(c, 0, 0).detected == false);
  }

  TEST_CASE("the lattice matches a tick-by-tick simulation of the receiver") {
    struct setup {
      std::string bits;
      long t1, t0;
    };
    const setup setups[] = {{"101111111110", 4, 4}, {"110111111110", 3, 3}, {"111110111110", 4, 4},
                            {"1100101110", 3, 2},   {"10001", 2, 3},        {"1", 1, 1}};
    const rational windows[] = {rational(0),  rational(1),  rational(5, 2),
                                rational(4),  rational(7),  rational(29, 3),
                                rational(13), rational(40), rational(101, 2)};
    for (const setup& s : setups) {
      code c = code::from_bits(s.bits, s.t1, s.t0);
      std::vector<bool> ticks = expand(s.bits, s.t1, s.t0);
      const long p = static_cast<long>(ticks.size());
      REQUIRE(p == c.period());
      for (long turret_period : {1L, 7L, 12L, 18L, 998400L, 998401L}) {
        for (long offset : std::set<long>{0L, 1L % p, p - 1}) {
          for (long turns_wanted : {0L, 5L, 2 * p + 3}) {  // 0: the default full cycle
            beams::turret_lattice lattice{turret_period, offset, {}};
            long turns = p / std::gcd(p, turret_period);
            if (turns_wanted > 0) {
              lattice.turns = turns_wanted;
              turns = turns_wanted;
            }
            for (const rational& w : windows) {
              CAPTURE(s.bits);
              CAPTURE(turret_period);
              CAPTURE(offset);
              CAPTURE(turns);
              CAPTURE(beams::to_string(w));
              beams::lattice_statistics got = beams::simulate_lattice(c, lattice, w);
              direct_stats want = direct_lattice(ticks, turret_period, offset, turns, w);
              CHECK(got.turns == want.turns);
              CHECK(got.detections == want.detections);
              CHECK(got.distinct_phases == want.distinct);
              if (want.detections > 0) {
                CHECK(got.bias == want.bias);
                CHECK(got.variance == want.variance);
                CHECK(got.mean_square == want.variance + want.bias * want.bias);
              }
            }
          }
        }
      }
    }
  }

  TEST_CASE("issue 7: a window inside an ON run is detected whatever its denominator") {
    // The reproduction: 0^50 1^50 with 10^6-tick symbols, phase 9 * 10^7 in the ON half,
    // W = 1 / (2 * 10^30 + 1). 128-bit products tau * den wrapped and printed 0 detections.
    const std::string bits = std::string(50, '0') + std::string(50, '1');
    const code c = code::from_bits(bits, 1'000'000, 1'000'000);
    const rational w(beams::big_int(1), beams::big_int("2000000000000000000000000000001"));
    beams::lattice_statistics s =
        beams::simulate_lattice(c, beams::turret_lattice{1, 90'000'000, 1}, w);
    CHECK(s.detections == 1);
    CHECK(s.bias == 0);
    CHECK(s.variance == 0);
    beams::observation o = beams::observe(c, 90'000'000, w);
    CHECK(o.detected);
    CHECK(o.entering_error == 0);
    CHECK(o.leaving_error == 0);
    const outcome r =
        run_cli({"simulate", "--code", bits, "--t1", "1000000", "--t0", "1000000",
                 "--turret-period", "1", "--turns", "1", "--offset", "90000000", "--window",
                 "1/2000000000000000000000000000001", "--format", "json"});
    REQUIRE(r.status == 0);
    CHECK(beams::json::parse(r.out).at("detections").number_text() == "1");
  }

  TEST_CASE("the lattice is exact for window denominators far beyond 128 bits") {
    // Differential test against the tick walker, with denominators across 2^60..2^140 (the
    // old engine was wrong from about 1.7e30 on) and integer parts up to three periods.
    std::mt19937_64 rng(7);
    for (int trial = 0; trial < 120; ++trial) {
      std::string bits;
      const int length = 2 + static_cast<int>(rng() % 10);
      for (int k = 0; k < length; ++k) bits += (rng() % 3 == 0) ? '0' : '1';
      if (bits.find('1') == std::string::npos) bits[0] = '1';
      const long t1 = 1 + static_cast<long>(rng() % 40), t0 = 1 + static_cast<long>(rng() % 40);
      const code c = code::from_bits(bits, t1, t0);
      const std::vector<bool> ticks = expand(bits, t1, t0);
      const long p = static_cast<long>(ticks.size());
      const beams::big_int den = random_big(rng, 60 + static_cast<unsigned>(rng() % 81));
      const beams::big_int whole = static_cast<long>(rng() % static_cast<unsigned long>(3 * p + 2));
      const beams::big_int frac = trial % 5 == 0 ? beams::big_int(0) : random_big(rng, 40) % den;
      const rational w(whole * den + frac, den);
      const long turret_period = 1 + static_cast<long>(rng() % 50);
      const long offset = static_cast<long>(rng() % static_cast<unsigned long>(p));
      const long turns = 1 + static_cast<long>(rng() % 6);
      CAPTURE(bits);
      CAPTURE(t1);
      CAPTURE(t0);
      CAPTURE(beams::to_string(w));
      CAPTURE(turret_period);
      CAPTURE(offset);
      const beams::lattice_statistics got =
          beams::simulate_lattice(c, beams::turret_lattice{turret_period, offset, turns}, w);
      const direct_stats want = direct_lattice(ticks, turret_period, offset, turns, w);
      CHECK(got.detections == want.detections);
      if (want.detections > 0) {
        CHECK(got.bias == want.bias);
        CHECK(got.variance == want.variance);
      }
      // One observation at a rational phase with a huge denominator too.
      const rational tau(random_big(rng, 30) % (beams::big_int(p) * den), den);
      const beams::observation o = beams::observe(c, tau, w);
      const direct_turn d = direct_observe_at(ticks, tau, w);
      CHECK(o.detected == d.detected);
      if (d.detected) {
        CHECK(o.entering_error == d.er);
        CHECK(o.leaving_error == d.ef);
      }
    }
  }

  TEST_CASE("Monte Carlo with huge window denominators matches the same draws observed by hand") {
    // The phases are k / 2^32 with k from the documented generator, so the test draws them
    // itself and observes each with the tick walker; detections and moments must agree.
    std::mt19937_64 rng(11);
    for (int trial = 0; trial < 12; ++trial) {
      const std::string bits = trial % 2 ? "1101110" : "1011";
      const long t1 = 3, t0 = 2 + trial % 3;
      const code c = code::from_bits(bits, t1, t0);
      const std::vector<bool> ticks = expand(bits, t1, t0);
      const long p = static_cast<long>(ticks.size());
      const beams::big_int den = random_big(rng, 40 + static_cast<unsigned>(trial * 12));
      const rational w(beams::big_int(static_cast<long>(rng() % 8)) * den + random_big(rng, 20),
                       den);
      const beams::random_phases phases{60, static_cast<std::uint64_t>(trial)};
      CAPTURE(beams::to_string(w));
      const beams::random_statistics got = beams::simulate_random(c, phases, w);
      beams::random_generator draws(phases.seed);
      long detections = 0;
      rational sum = 0, sum2 = 0;
      for (long i = 0; i < phases.samples; ++i) {
        const rational tau(beams::big_int(draws.below(static_cast<std::uint64_t>(p) << 32)),
                           beams::big_int(1) << 32);
        const direct_turn t = direct_observe_at(ticks, tau, w);
        if (!t.detected) continue;
        ++detections;
        const rational e = (t.er + t.ef) / 2;
        sum += e;
        sum2 += e * e;
      }
      CHECK(got.detections == detections);
      if (detections > 1) {
        const rational mean = sum / detections;
        const rational variance = (sum2 - detections * mean * mean) / (detections - 1);
        CHECK(got.bias == doctest::Approx(beams::to_double(mean)).epsilon(1e-12));
        CHECK(got.variance == doctest::Approx(beams::to_double(variance)).epsilon(1e-9));
      }
    }
  }

  TEST_CASE("a sweep gives the single-window results, with the stationary value and ratios") {
    code c = code::paper(3, 5, 5, 5);
    beams::turret_lattice lattice{48, 2, {}};
    auto rows = beams::simulate_lattice(
        c, lattice, beams::window_sweep{rational(0), rational(70), rational(7, 2)});
    REQUIRE(rows.size() == 21);
    for (const auto& row : rows) {
      auto one = beams::simulate_lattice(c, lattice, row.window);
      CHECK(row.detections == one.detections);
      CHECK(row.variance == one.variance);
      CHECK(row.stationary == one.stationary);
      if (row.window == 0) {
        CHECK(row.detections == 0);
        CHECK_FALSE(row.stationary.has_value());
        continue;
      }
      beams::window_analysis a = beams::analyze_window(c, row.window);
      REQUIRE(row.stationary.has_value());
      CHECK(*row.stationary == a.moments.var_error);
      CHECK(row.bound == beams::variance_bound(c));
      REQUIRE(row.ratio_to_bound.has_value());
      CHECK(*row.ratio_to_bound == row.variance / row.bound);
    }
  }

  TEST_CASE("eq. 116: turns to cover every phase for the report's turret periods") {
    const code c3 = code::paper(3, 5, 308, 308);
    REQUIRE(c3.period() == 3696);
    const std::pair<long, long> report[] = {
        {998400, 77}, {999000, 154}, {999200, 231}, {999300, 308}, {998401, 3696}};
    for (auto [t, n] : report) {
      CAPTURE(t);
      CHECK(beams::full_cycle_turns(3696, t) == n);
      auto s = beams::simulate_lattice(c3, beams::turret_lattice{t, 0, {}}, rational(500));
      CHECK(s.turns == n);
      CHECK(s.distinct_phases == n);
      // More turns revisit the same phases: the distinct count stays at n.
      auto longer =
          beams::simulate_lattice(c3, beams::turret_lattice{t, 0, 3 * n + 1}, rational(500));
      CHECK(longer.distinct_phases == n);
    }
  }

  TEST_CASE("a coprime turret period matches the exact engine up to the tick discretisation") {
    // T = 998401 is coprime with P = 3696: every integer phase is seen once. Integer phases
    // make the gap errors take the values 1..308 instead of the continuum (0, 308], which
    // moves sigma^2 by at most 3/(2*308) ~ 0.49% of the bound, at every window (every third
    // W here, which keeps 1848 and 3696 where the largest differences are).
    for (int i = 1; i <= 5; ++i) {
      const code c = code::paper(i, 5, 308, 308);
      const rational bound = beams::variance_bound(c);
      auto rows =
          beams::simulate_lattice(c, beams::turret_lattice{998401, 0, {}},
                                  beams::window_sweep{rational(3), rational(4004), rational(3)});
      rational worst_gap = 0, worst_ratio = 0;
      for (const auto& row : rows) {
        REQUIRE(row.stationary.has_value());
        rational gap = row.variance - *row.stationary;
        if (gap < 0) gap = -gap;
        if (gap > worst_gap) worst_gap = gap;
        if (row.window >= 308) {
          rational off = *row.ratio_to_stationary - 1;
          if (off < 0) off = -off;
          if (off > worst_ratio) worst_ratio = off;
        }
      }
      CAPTURE(i);
      CHECK(worst_gap / bound < rational(5, 1000));
      CHECK(worst_ratio < rational(12, 1000));  // relative to small case-E values: still ~1%
    }
  }

  TEST_CASE("section 4.5: T = 998400 exceeds the bound by up to ~14% for codes 2 and 4") {
    // The report's setting: start offset 0, 77 turns, W over one period above the longest gap.
    std::vector<double> worst(6, 0);
    for (int i = 1; i <= 5; ++i) {
      const code c = code::paper(i, 5, 308, 308);
      auto rows =
          beams::simulate_lattice(c, beams::turret_lattice{998400, 0, {}},
                                  beams::window_sweep{rational(308), rational(4004), rational(1)});
      rational best = 0;
      for (const auto& row : rows) best = std::max(best, *row.ratio_to_bound);
      worst[i] = beams::to_double(best) - 1;
    }
    CHECK(worst[2] == doctest::Approx(0.1377).epsilon(0.001));
    CHECK(worst[4] == doctest::Approx(0.1377).epsilon(0.001));
    CHECK(worst[2] > 0.13);
    CHECK(worst[2] < 0.145);
    for (int i : {1, 3, 5}) CHECK(worst[i] < worst[2]);
    // The exact value at the worst window of code 2.
    auto s = beams::simulate_lattice(code::paper(2, 5, 308, 308),
                                     beams::turret_lattice{998400, 0, {}}, rational(336));
    CHECK(s.variance == rational(362760, 121));
    CHECK(*s.ratio_to_bound == rational(816210, 717409));
  }

  TEST_CASE("xoshiro256** seeded by splitmix64 gives the reference stream") {
    // splitmix64 from 1234567 gives these four words (published reference values); the
    // generator's state is exactly them, and xoshiro256** then steps as below.
    std::uint64_t s[4] = {6457827717110365317ULL, 3203168211198807973ULL, 9817491932198370423ULL,
                          4593380528125082431ULL};
    auto rotl = [](std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); };
    beams::random_generator rng(1234567);
    for (int k = 0; k < 20; ++k) {
      const std::uint64_t want = rotl(s[1] * 5, 7) * 9;
      const std::uint64_t t = s[1] << 17;
      s[2] ^= s[0];
      s[3] ^= s[1];
      s[1] ^= s[2];
      s[0] ^= s[3];
      s[2] ^= t;
      s[3] = rotl(s[3], 45);
      CHECK(rng.next() == want);
    }
    beams::random_generator a(7), b(7);
    for (int k = 0; k < 1000; ++k) {
      std::uint64_t x = a.below(3696);
      CHECK(x < 3696);
      CHECK(x == b.below(3696));
    }
    CHECK(beams::random_generator(1).next() != beams::random_generator(2).next());
  }

  TEST_CASE("Monte Carlo is reproducible and its interval covers the exact value") {
    const code c = code::paper(2, 5, 308, 308);
    beams::random_phases phases{20000, 42};
    for (const rational& w : {rational(200), rational(336), rational(1000), rational(7393, 2)}) {
      CAPTURE(beams::to_string(w));
      auto r = beams::simulate_random(c, phases, w);
      auto again = beams::simulate_random(c, phases, w);
      CHECK(r.variance == again.variance);
      CHECK(r.variance_low == again.variance_low);
      CHECK(r.samples == 20000);
      REQUIRE(r.has_interval);
      REQUIRE(r.stationary.has_value());
      const double exact = beams::to_double(*r.stationary);
      CHECK(r.variance_low < r.variance);
      CHECK(r.variance < r.variance_high);
      // A fixed seed makes this deterministic; the margin is the 95% interval, widened 2x.
      const double half = (r.variance_high - r.variance_low) / 2;
      CHECK(std::abs(r.variance - exact) < 2 * half);
      CHECK(std::abs(r.bias) < 2 * (r.bias_high - r.bias_low));
      CHECK(r.p_detect ==
            doctest::Approx(beams::to_double(beams::analyze_window(c, w).p_detect)).epsilon(0.02));
    }
    auto other = beams::simulate_random(c, beams::random_phases{20000, 43}, rational(336));
    CHECK(other.variance != beams::simulate_random(c, phases, rational(336)).variance);
  }

  TEST_CASE("bad simulation input is refused and names the input") {
    const code c = code::paper(1, 5, 308, 308);
    CHECK(error_of([&] {
            beams::simulate_lattice(c, beams::turret_lattice{0, 0, {}}, rational(400));
          }).find("invalid turret_period '0'") != std::string::npos);
    CHECK(error_of([&] {
            beams::simulate_lattice(c, beams::turret_lattice{-5, 0, {}}, rational(400));
          }).find("invalid turret_period '-5'") != std::string::npos);
    CHECK(error_of([&] {
            beams::simulate_lattice(c, beams::turret_lattice{998400, 0, 0}, rational(400));
          }).find("invalid turns '0'") != std::string::npos);
    CHECK(error_of([&] {
            beams::simulate_lattice(c, beams::turret_lattice{998400, 0, beams::max_turns + 1},
                                    rational(400));
          }).find("turns") != std::string::npos);
    CHECK(error_of([&] {
            beams::simulate_lattice(c, beams::turret_lattice{998400, 3696, {}}, rational(400));
          }).find("invalid offset '3696'") != std::string::npos);
    CHECK(error_of([&] {
            beams::simulate_lattice(c, beams::turret_lattice{998400, -1, {}}, rational(400));
          }).find("invalid offset '-1'") != std::string::npos);
    CHECK(error_of([&] {
            beams::simulate_lattice(c, beams::turret_lattice{998400, 0, {}}, rational(-1, 2));
          }).find("window '-1/2'") != std::string::npos);
    CHECK(error_of([&] {
            beams::simulate_lattice(c, beams::turret_lattice{998400, 0, {}},
                                    beams::window_sweep{rational(1), rational(5), rational(0)});
          }).find("invalid step '0'") != std::string::npos);
    CHECK(error_of([&] {
            beams::simulate_lattice(c, beams::turret_lattice{998400, 0, {}},
                                    beams::window_sweep{rational(-1), rational(5), rational(1)});
          }).find("invalid from '-1'") != std::string::npos);
    CHECK(error_of([&] {
            beams::simulate_lattice(
                c, beams::turret_lattice{998400, 0, {}},
                beams::window_sweep{rational(0), rational(1'000'000), rational(1, 10)});
          }).find("invalid step '1/10'") != std::string::npos);
    CHECK(error_of([&] {
            beams::simulate_lattice(
                c, beams::turret_lattice{998401, 0, {}},
                beams::window_sweep{rational(0), rational(999'999), rational(1)});
          }).find("too much work: 3696 distinct phases x 1000000 windows") != std::string::npos);
    CHECK(error_of([&] {
            beams::simulate_random(c, beams::random_phases{0, 1}, rational(400));
          }).find("invalid random '0'") != std::string::npos);
    CHECK(error_of([&] {
            beams::simulate_random(c, beams::random_phases{beams::max_random_samples + 1, 1},
                                   rational(400));
          }).find("invalid random '100000001'") != std::string::npos);
  }

  TEST_CASE("the simulate command: JSON keys, exact values, and exit 2 on bad input") {
    outcome o = run_cli({"simulate", "--code", "paper:2", "--t1", "308", "--t0", "308",
                         "--turret-period", "998400", "--window", "336", "--format", "json"});
    REQUIRE(o.status == 0);
    beams::json j = beams::json::parse(o.out);
    CHECK(j.at("turns").number_text() == "77");
    CHECK(j.at("detections").number_text() == "77");
    CHECK(j.at("distinct_phases").number_text() == "77");
    CHECK(j.at("variance").as_string() == "362760/121");
    CHECK(j.at("bound").as_string() == "23716/9");
    CHECK(j.at("ratio_to_bound").as_string() == "816210/717409");
    CHECK(j.at("stationary").as_string() == "23716/9");
    CHECK(j.at("ratio_to_stationary").as_string() == "816210/717409");
    CHECK(j.at("ratio_to_bound_approx").as_double() == doctest::Approx(1.13772).epsilon(1e-5));
    CHECK(j.at("turns_default").as_bool());

    o = run_cli({"simulate", "--code", "paper:3", "--t1", "308", "--t0", "308", "--turret-period",
                 "998400", "--window", "400"});
    REQUIRE(o.status == 0);
    CHECK(o.out.find("77 (default: P/gcd(P, T) = 3696/48, eq. 116") != std::string::npos);

    o = run_cli({"simulate", "--code",          "paper:3", "--t1",     "1",   "--t0",
                 "1",        "--turret-period", "7",       "--from",   "0",   "--to",
                 "13",       "--step",          "1/2",     "--random", "500", "--seed",
                 "3",        "--format",        "csv"});
    REQUIRE(o.status == 0);
    CHECK(std::count(o.out.begin(), o.out.end(), '\n') == 28);  // header + 27 windows

    o = run_cli({"simulate", "--code", "paper:3", "--t1", "1", "--t0", "1", "--random", "1000",
                 "--window", "9", "--format", "json"});
    REQUIRE(o.status == 0);
    j = beams::json::parse(o.out);
    CHECK(j.at("random").at("floating_point").as_bool());
    CHECK(j.at("random").at("samples").number_text() == "1000");

    const std::vector<std::pair<std::vector<std::string>, std::string>> bad = {
        {{"--turret-period", "0", "--window", "5"}, "--turret-period '0'"},
        {{"--turret-period=-3", "--window", "5"}, "--turret-period '-3'"},
        {{"--turret-period", "7", "--turns", "0", "--window", "5"}, "--turns '0'"},
        {{"--turret-period", "7", "--offset", "12", "--window", "5"}, "--offset '12'"},
        {{"--turret-period", "7", "--window=-1"}, "--window '-1'"},
        {{"--turret-period", "7", "--from", "0", "--to", "5", "--step", "0"}, "--step '0'"},
        {{"--random", "1000000000", "--window", "5"}, "--random '1000000000'"},
        {{"--window", "5"}, "--turret-period T"},
        {{"--turret-period", "7"}, "--window W"},
        {{"--turret-period", "x", "--window", "5"}, "turret-period"},
    };
    for (const auto& [args, message] : bad) {
      std::vector<std::string> full{"simulate", "--code", "paper:3", "--t1", "1", "--t0", "1"};
      full.insert(full.end(), args.begin(), args.end());
      outcome r = run_cli(full);
      CAPTURE(message);
      CHECK(r.status == 2);
      CHECK(r.err.find("beams-design: error:") == 0);
      CHECK(r.err.find(message) != std::string::npos);
    }
  }

  TEST_CASE("simulate gives us and degrees beside ticks: ticks * tick_us, ticks * 360 / T") {
    // 0.2 us ticks: the BeAMS 30.8 us bits are 154 ticks; the turret turns in T = 499200 ticks.
    const rational tick(1, 5), turret(499200);
    auto q = [](const beams::json& v) { return beams::parse_rational(v.as_string(), "json"); };
    outcome o = run_cli({"simulate", "--code", "paper:2", "--tick-us", "0.2", "--turret-period",
                         "499200", "--window", "168", "--format", "json"});
    REQUIRE(o.status == 0);
    beams::json j = beams::json::parse(o.out);
    CHECK(q(j.at("units").at("tick_us")) == tick);
    CHECK(j.at("units").at("t1_ticks").number_text() == "154");
    const rational period = beams::parse_rational(j.at("period").number_text(), "json");
    CHECK(q(j.at("period_units").at("us")) == period * tick);
    const rational window = q(j.at("window"));
    CHECK(window == 168);
    CHECK(q(j.at("window_units").at("us")) == window * tick);
    CHECK(q(j.at("window_units").at("deg")) == window * 360 / turret);
    CHECK(q(j.at("turret_period_units").at("us")) == turret * tick);
    CHECK(q(j.at("turret_period_units").at("deg")) == 360);
    const rational variance = q(j.at("variance")), stationary = q(j.at("stationary"));
    CHECK(q(j.at("variance_units").at("variance_us2")) == variance * tick * tick);
    CHECK(q(j.at("variance_units").at("variance_deg2")) ==
          variance * (rational(360) / turret) * (rational(360) / turret));
    CHECK(j.at("variance_units").at("sigma_us_approx").as_double() ==
          doctest::Approx(std::sqrt(beams::to_double(variance)) * 0.2));
    CHECK(q(j.at("stationary_units").at("variance_us2")) == stationary * tick * tick);

    o = run_cli({"simulate", "--code", "paper:2", "--tick-us", "0.2", "--turret-period", "499200",
                 "--window", "168"});
    REQUIRE(o.status == 0);
    CHECK(o.out.find("W = 168 ticks = " + beams::to_decimal(168 * tick) + " us = ") !=
          std::string::npos);
    CHECK(o.out.find("T = 499200 ticks = " + beams::to_decimal(turret * tick) + " us = 360 deg") !=
          std::string::npos);
    CHECK(o.out.find("units       1 tick = 0.2 us") != std::string::npos);

    // A Monte Carlo sweep has no turret speed: us beside every window, no degrees.
    o = run_cli({"simulate", "--code", "paper:2", "--tick-us", "0.2", "--random", "200", "--from",
                 "100", "--to", "110", "--step", "5/2", "--format", "json"});
    REQUIRE(o.status == 0);
    j = beams::json::parse(o.out);
    REQUIRE(j.at("windows").size() == 5);
    for (const beams::json& row : j.at("windows").items()) {
      CHECK(q(row.at("window_units").at("us")) == q(row.at("window")) * tick);
      CHECK_FALSE(row.at("window_units").contains("deg"));
    }
    CHECK(j.at("units").at("turret_period_us").is_null());
  }
}
