// A consumer of the installed package: checks the report's Theorem 1 bound and docs/model.md's
// period average through the public headers of beams::beams and beams::search, and the robot
// side's three calls (load_family, decode_measured, identified_variance).
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "beams/analysis.hpp"
#include "beams/code.hpp"
#include "beams/exact_real.hpp"
#include "beams/rational.hpp"
#include "beams/robot.hpp"
#include "beams/search/scoring.hpp"

namespace {

int failures = 0;

void expect_equal(const char* what, const beams::rational& got, const beams::rational& expected) {
  if (got != expected) {
    std::printf("FAIL %s: got %s, expected %s\n", what, got.str().c_str(), expected.str().c_str());
    ++failures;
  } else {
    std::printf("ok   %s = %s\n", what, got.str().c_str());
  }
}

}  // namespace

int main() {
  // The report's C_2 = 1^2 0 1^8 0 (Nc = 5) with 308-tick bits: two isolated one-bit gaps,
  // so p0 = 2/12 and phi0 = 308 ticks. Theorem 1: sigma^2 <= p0 * phi0^2 / 6.
  const beams::ticks bit = 308;
  const beams::code c2 = beams::code::paper(2, 5, bit, bit);
  const beams::rational p0(2, 12);
  const beams::rational phi0(bit);
  const beams::rational theorem1 = p0 * phi0 * phi0 / 6;

  const beams::window_analysis at_gap = beams::analyze_window(c2, beams::rational(bit));
  expect_equal("analyze_window(C_2, W = phi0).bound", at_gap.bound, theorem1);
  expect_equal("variance_bound(C_2)", beams::variance_bound(c2), theorem1);
  if (!(at_gap.moments.var_error <= theorem1)) {
    std::printf("FAIL variance %s above the bound\n", at_gap.moments.var_error.str().c_str());
    ++failures;
  }

  // beams::search: the mean over one period of W is sum(g^3)/(6P) - (sum(g^2))^2 / (8 P^2)
  // (docs/model.md section 5), here with one-tick bits: gaps {1, 1}, P = 12.
  const beams::code_score s = beams::search::score(0b110111111110, 12, {1, 1}, std::nullopt);
  if (!(s.worst == beams::exact_real(beams::rational(2, 72)))) {
    std::printf("FAIL score(C_2).worst %s is not the bound 1/36\n", s.worst.to_string().c_str());
    ++failures;
  }
  expect_equal("score(C_2).mean", s.mean, beams::rational(2, 72) - beams::rational(4, 8 * 144));

  // The robot side: the report's C_1 .. C_5 (Nc = 5, 30.8 us bits) in a family file, IDs 1..5.
  const std::string path = "consumer_family.json";
  {
    std::ofstream file(path);
    file << R"({"format": "beams-family", "version": 1,
      "timing": {"tick_us": "0.1", "t1_ticks": 308, "t0_ticks": 308},
      "beacons": [{"id": 1, "bits": "101111111110"}, {"id": 2, "bits": "110111111110"},
                  {"id": 3, "bits": "111011111110"}, {"id": 4, "bits": "111101111110"},
                  {"id": 5, "bits": "111110111110"}]})";
  }
  const beams::family_file family = beams::load_family(path);
  std::remove(path.c_str());
  // A window of C_2 showing b_1 = 2 bits, its one-bit gap and its 8-bit burst, as measured
  // in microseconds (doubles, within a 1-tick tolerance: 30.8 us is not a double): only C_2
  // has a burst of at least 2 bits followed by a 1-bit gap and one of at least 8 bits.
  const beams::beacon_decoding seen =
      beams::decode_measured(family, {61.6, 246.4}, {30.8}, beams::timing_model{beams::rational(1)});
  if (!seen.id || *seen.id != 2) {
    std::printf("FAIL decode_measured did not identify beacon 2\n");
    ++failures;
  } else {
    std::printf("ok   decode_measured -> beacon %d\n", *seen.id);
  }
  // From 13 bits on every window identifies every code, so sigma_id^2 = sigma^2 (the
  // unconditional analysis), in ticks^2 and, at 10 rev/s, deg^2.
  const beams::rational wide(13 * bit);
  const beams::identified_variance_value v =
      beams::identified_variance(family, 1, wide, beams::turret_from_rps(beams::rational(10)));
  const beams::rational plain = beams::analyze_window(c2, wide).moments.var_error;
  if (!v.ticks2 || !v.deg2) {
    std::printf("FAIL identified_variance: no value at 13 bits\n");
    ++failures;
  } else {
    expect_equal("identified_variance(C_2, 13 bits).ticks2", *v.ticks2, plain);
    // 10 rev/s: one turn is 100000 us = 1000000 ticks of 0.1 us.
    const beams::rational deg_per_tick = beams::rational(360, 1000000);
    expect_equal("identified_variance(C_2, 13 bits).deg2", *v.deg2,
                 plain * deg_per_tick * deg_per_tick);
  }

  std::printf("%s\n", failures == 0 ? "consumer: all checks passed" : "consumer: FAILED");
  return failures == 0 ? 0 : 1;
}
