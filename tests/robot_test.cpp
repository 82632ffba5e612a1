// Tests for the robot side (robot.hpp): exact conversion of measured doubles, load_family,
// decode_measured and identified_variance against independent references.
#include "beams/robot.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

#include "beams/analysis.hpp"
#include "beams/error.hpp"

using namespace beams;

TEST_SUITE("robot") {
  TEST_CASE("a measured double converts to ticks as its exact binary value") {
    const symbol_timing t;  // 0.1 us ticks
    // 0.5 and 1.25 are doubles exactly: 5 and 12.5 ticks.
    CHECK(ticks_from_measured_us(0.5, t) == rational(5));
    CHECK(ticks_from_measured_us(1.25, t) == rational(25, 2));
    // 30.8 is not: the double is round(30.8 * 2^48) / 2^48 (30.8 lies in [16, 32), where a
    // double's last bit is 2^-48), and 30.8 * 2^48 = 8669429282688204.8.
    const rational expected = rational(big_int(8669429282688205LL), big_int(big_int(1) << 48)) * 10;
    CHECK(ticks_from_measured_us(30.8, t) == expected);
    CHECK(ticks_from_measured_us(30.8, t) != rational(308));
    CHECK(ticks_from_measured_us(std::ldexp(1.0, -1074), t) ==
          rational(big_int(10), big_int(big_int(1) << 1074)));
    for (double bad : {0.0, -1.0, std::numeric_limits<double>::infinity(),
                       std::numeric_limits<double>::quiet_NaN()})
      CHECK_THROWS_AS(ticks_from_measured_us(bad, t), input_error);
  }

  TEST_CASE("load_family, decode_measured and identified_variance") {
    const std::string path = "/tmp/beams_robot_test_family.json";
    {
      std::ofstream file(path);
      file << R"({"format": "beams-family", "version": 1,
        "timing": {"tick_us": "0.5", "t1_ticks": 2, "t0_ticks": 2},
        "beacons": [{"id": 4, "bits": "1100"}, {"id": 9, "bits": "111010"}]})";
    }
    const family_file f = load_family(path);
    std::remove(path.c_str());
    REQUIRE(f.beacons.size() == 2);
    CHECK_THROWS_AS(load_family("/nonexistent/family.json"), input_error);
    // One tick is 0.5 us, a bit 1 us. "111010": bursts 3 and 1 bits, gaps 1 and 1 bit.
    // b_1 = 1 bit, g = 1 bit, b_2 = 3 bits fits only it (1100 has a 2-bit gap).
    beacon_decoding d = decode_measured(f, {1.0, 3.0}, {1.0});
    REQUIRE(d.id);
    CHECK(*d.id == 9);
    CHECK(*d.index == 1);
    CHECK(!d.ambiguous());
    // One burst only: both fit, no gap seen: ambiguous.
    d = decode_measured(f, {1.0}, {});
    CHECK(d.ambiguous());
    CHECK(d.consistent == std::vector<int>{4, 9});
    // A 1.5-bit gap fits nothing at tolerance 0; at 1 tick (0.5 us) it fits both gaps.
    CHECK(decode_measured(f, {1.0, 1.0}, {1.5}).none());
    CHECK(decode_measured(f, {1.0, 1.0}, {1.5}, timing_model{rational(1)}).consistent.size() == 2);
    CHECK_THROWS_AS(decode_measured(f, {1.0, 1.0}, {}), input_error);
    // From a wide window on, every phase identifies, and sigma_id^2 is the plain sigma^2.
    const rational wide(40);
    const identified_variance_value v =
        identified_variance(f, 0, wide, turret_from_rps(rational(10)));
    CHECK(v.p_identify == 1);
    REQUIRE(v.ticks2);
    CHECK(*v.ticks2 == analyze_window(f.codes()[0], wide).moments.var_error);
    // 10 rev/s: 100000 us a turn, 0.5 us a tick: 360 * 0.5 / 100000 degrees a tick.
    const rational per_tick = rational(360) * rational(1, 2) / 100000;
    REQUIRE(v.deg2);
    CHECK(*v.deg2 == *v.ticks2 * per_tick * per_tick);
    CHECK(!identified_variance(f, 0, wide).deg2);
    CHECK(!identified_variance(f, 1, rational(1)).ticks2);  // a 1-tick window shows no gap
    CHECK_THROWS_AS(identified_variance(f, 2, wide), input_error);
  }
}
