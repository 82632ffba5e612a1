// Tests of the timing model (docs/design.md section 8) against an independent brute force
// (tests/reference/timing_brute.hpp): decoding, P_id, W_id on random small families.
#include <doctest/doctest.h>

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "beams/identification.hpp"
#if __has_include("beams/timing_model.hpp")
#include "beams/timing_model.hpp"
#define BEAMS_TEST_TIMING_MODEL 1
#endif
#include "reference/random_codes.hpp"
#include "reference/timing_brute.hpp"

namespace {

using beams::code;
using beams::rational;
namespace ref = beams_test::reference;

/// A random family of 2..3 distinct codes with a gap, 3..max_len bits, common symbol durations.
/// (An all-ones code is left out: the library's observe_window splits its endless burst at
/// every period into bursts with gaps of 0, which decode refuses.)
std::vector<ref::tb_code> random_family(beams_test::random_source& rng, long max_len) {
  const long size = rng.uniform(2, 3), t1 = rng.uniform(1, 2), t0 = rng.uniform(1, 2);
  std::vector<ref::tb_code> out;
  while (static_cast<long>(out.size()) < size) {
    const std::string b = beams_test::random_bits(rng, 3, max_len);
    if (b.find('0') == std::string::npos) continue;
    if (std::none_of(out.begin(), out.end(), [&](const ref::tb_code& c) { return c.bits == b; }))
      out.push_back({b, t1, t0});
  }
  return out;
}

std::vector<code> library_family(const std::vector<ref::tb_code>& family) {
  std::vector<code> out;
  for (const ref::tb_code& c : family) out.push_back(code::parse(c.bits, c.t1, c.t0));
  return out;
}

beams::observed_durations library_durations(const ref::tb_durations& d) {
  return beams::observed_durations{d.bursts, d.gaps};
}

/// Today's receiver tolerance d (decode: |g - G| <= d) and design tolerance d (identification:
/// durations d apart are confused) as the library takes them: the model's tolerance d, and d/2
/// on each side of a pair.
#ifdef BEAMS_TEST_TIMING_MODEL
beams::timing_model receiver_tolerance(const rational& d) { return beams::timing_model{d}; }
beams::timing_model design_tolerance(const rational& d) { return beams::timing_model{d / 2}; }
beams::timing_model library_timing(const ref::tb_timing& t) {
  return beams::timing_model{t.tolerance, t.relative, t.mark_excess};
}
#else
rational receiver_tolerance(const rational& d) { return d; }
rational design_tolerance(const rational& d) { return d; }
#endif

/// A random rational in [-1, 1] with a small denominator.
rational random_unit(beams_test::random_source& rng) {
  const long den = rng.uniform(1, 4);
  return rational(rng.uniform(-den, den), den);
}

/// A random allowed measurement of a true observation: each term moved within its interval,
/// kept > 0 (the receiver measures positive durations; a drawn value <= 0 becomes the
/// interval's top). nullopt when some term's whole interval is <= 0.
std::optional<ref::tb_durations> distorted(const ref::tb_durations& truth,
                                           const ref::tb_timing& timing,
                                           beams_test::random_source& rng) {
  ref::tb_durations out = truth;
  auto move = [&](rational& d, const rational& shift) {
    const rational slack = timing.slack(d), drawn = d + shift + random_unit(rng) * slack;
    if (drawn > 0) return d = drawn, true;
    if (d + shift + slack > 0) return d = d + shift + slack, true;
    return false;
  };
  for (rational& b : out.bursts)
    if (!move(b, timing.mark_excess)) return std::nullopt;
  for (rational& g : out.gaps)
    if (!move(g, -timing.mark_excess)) return std::nullopt;
  return out;
}

#ifdef BEAMS_TEST_TIMING_MODEL
/// A random model: tolerance in quarter ticks, often a relative tolerance, a mark excess of
/// either sign.
ref::tb_timing random_timing(beams_test::random_source& rng) {
  ref::tb_timing t;
  t.tolerance = rational(rng.uniform(0, 4), 4);
  if (rng.chance(60)) t.relative = rational(1, rng.uniform(3, 10));
  if (rng.chance(60)) t.mark_excess = rational(rng.uniform(-2, 4), 2);
  return t;
}
#endif

}  // namespace

TEST_SUITE("timing") {
  TEST_CASE("the brute force's observation is the library's, and its cells are constant") {
    beams_test::random_source rng(1501);
    for (int trial = 0; trial < 12; ++trial) {
      const auto family = random_family(rng, 7);
      const auto lib = library_family(family);
      ref::tb_timing timing;
      timing.tolerance = rational(rng.uniform(0, 3), 4);
      if (trial % 2) timing.relative = rational(1, rng.uniform(3, 8));
      timing.mark_excess = rational(rng.uniform(-2, 4), 2);
      const std::size_t i = static_cast<std::size_t>(rng.uniform(0, long(family.size()) - 1));
      const rational w = beams_test::random_window(rng, 1, 2 * family[i].period(), 3);
      CAPTURE(family[i].bits);
      CAPTURE(beams::to_string(w));
      for (int k = 0; k < 6; ++k) {
        const rational tau = beams_test::random_window(rng, 0, family[i].period(), 6);
        const auto mine = ref::tb_observe(family[i], tau, w);
        const auto theirs = beams::observe_window(lib[i], tau, w);
        CHECK(mine.bursts == theirs.bursts);
        CHECK(mine.gaps == theirs.gaps);
      }
      // The cut candidates miss no cut: every cell is constant, and a plain grid agrees.
      const rational by_cells = ref::tb_p_identify(family, i, w, timing, true);
      const long q = ref::tb_grid_denominator(family, w, timing);
      if (q * family[i].period() <= 3000)
        CHECK(ref::tb_p_identify_grid(family, i, w, timing, q) == by_cells);
    }
  }

  TEST_CASE("ideal model: decoding measured durations equals the library's") {
    beams_test::random_source rng(1502);
    for (int trial = 0; trial < 40; ++trial) {
      const auto family = random_family(rng, 8);
      const auto lib = library_family(family);
      // Today's receiver tolerance d is the model's tolerance d (receiver side).
      ref::tb_timing timing;
      timing.tolerance = rational(rng.uniform(0, 2), 2);
      const std::size_t i = static_cast<std::size_t>(rng.uniform(0, long(family.size()) - 1));
      const rational w = beams_test::random_window(rng, 1, 3 * family[i].period(), 4);
      const rational tau = beams_test::random_window(rng, 0, family[i].period(), 4);
      ref::tb_durations o = ref::tb_observe(family[i], tau, w);
      if (trial % 2) o = distorted(o, ref::tb_timing{1, 0, 0}, rng).value_or(o);  // off by <= 1
      const beams::decoding d = beams::decode(lib, library_durations(o), receiver_tolerance(timing.tolerance));
      std::vector<std::size_t> consistent;
      for (std::size_t j = 0; j < family.size(); ++j)
        if (ref::tb_consistent(family[j], o, timing)) consistent.push_back(j);
      CAPTURE(family[i].bits);
      CAPTURE(beams::to_string(w));
      CAPTURE(beams::to_string(tau));
      CHECK(d.consistent == consistent);
      CHECK(d.identified == ref::tb_decode(family, o, timing));
    }
  }

  TEST_CASE("ideal model: P_id and W_id equal the brute force's") {
    beams_test::random_source rng(1503);
    for (int trial = 0; trial < 16; ++trial) {
      const auto family = random_family(rng, 7);
      const auto lib = library_family(family);
      // Today's design tolerance d is the model's tolerance d/2 (both sides of a pair).
      const rational d = trial % 3 == 2 ? rational(1) : rational(0);
      ref::tb_timing timing;
      timing.tolerance = d / 2;
      const std::size_t i = static_cast<std::size_t>(rng.uniform(0, long(family.size()) - 1));
      CAPTURE(family[0].bits);
      CAPTURE(family[1].bits);
      CAPTURE(i);
      for (int k = 0; k < 3; ++k) {
        const rational w = beams_test::random_window(rng, 0, 3 * family[i].period(), 3);
        CAPTURE(beams::to_string(w));
        CHECK(beams::analyze_identification(lib, i, w, design_tolerance(d)).p_identify ==
              ref::tb_p_identify(family, i, w, timing));
      }
      const auto w_id = beams::identification_window(lib, i, design_tolerance(d));
      if (w_id) {
        CAPTURE(beams::to_string(*w_id));
        CHECK(ref::tb_p_identify(family, i, *w_id, timing) == 1);
        CHECK(ref::tb_p_identify(family, i, *w_id + rational(7, 3), timing) == 1);
        if (*w_id > 0) CHECK(ref::tb_p_identify(family, i, *w_id - rational(1, 1000), timing) < 1);
      } else {
        long longest = 0;
        for (const auto& c : family) longest = std::max(longest, c.period());
        CHECK(ref::tb_p_identify(family, i, rational(4 * longest + 5, 2), timing) < 1);
      }
    }
  }

#ifdef BEAMS_TEST_TIMING_MODEL
  TEST_CASE("timing model: decoding measured durations equals the brute force's") {
    beams_test::random_source rng(1511);
    for (int trial = 0; trial < 40; ++trial) {
      const auto family = random_family(rng, 8);
      const auto lib = library_family(family);
      const ref::tb_timing timing = random_timing(rng);
      const std::size_t i = static_cast<std::size_t>(rng.uniform(0, long(family.size()) - 1));
      const rational w = beams_test::random_window(rng, 1, 3 * family[i].period(), 4);
      const rational tau = beams_test::random_window(rng, 0, family[i].period(), 4);
      // Measured within a model up to twice as loose: some codes fit, some do not.
      ref::tb_timing looser = timing;
      looser.tolerance = 2 * timing.tolerance + rational(1, 2);
      const auto measured = distorted(ref::tb_observe(family[i], tau, w), looser, rng);
      if (!measured) continue;
      const ref::tb_durations& o = *measured;
      const beams::decoding d = beams::decode(lib, library_durations(o), library_timing(timing));
      std::vector<std::size_t> consistent;
      for (std::size_t j = 0; j < family.size(); ++j)
        if (ref::tb_consistent(family[j], o, timing)) consistent.push_back(j);
      CAPTURE(family[i].bits);
      CAPTURE(beams::to_string(timing.tolerance));
      CAPTURE(beams::to_string(timing.relative));
      CAPTURE(beams::to_string(timing.mark_excess));
      CHECK(d.consistent == consistent);
      CHECK(d.identified == ref::tb_decode(family, o, timing));
    }
  }

  TEST_CASE("timing model: P_id, W_id and the pairwise W_id equal the brute force's") {
    beams_test::random_source rng(1512);
    for (int trial = 0; trial < 14; ++trial) {
      const auto family = random_family(rng, 6);
      const auto lib = library_family(family);
      const ref::tb_timing timing = random_timing(rng);
      const beams::timing_model model = library_timing(timing);
      const std::size_t i = static_cast<std::size_t>(rng.uniform(0, long(family.size()) - 1));
      CAPTURE(family[0].bits);
      CAPTURE(family[1].bits);
      CAPTURE(i);
      CAPTURE(beams::to_string(timing.tolerance));
      CAPTURE(beams::to_string(timing.relative));
      CAPTURE(beams::to_string(timing.mark_excess));
      for (int k = 0; k < 2; ++k) {
        const rational w = beams_test::random_window(rng, 0, 3 * family[i].period(), 3);
        CAPTURE(beams::to_string(w));
        CHECK(beams::analyze_identification(lib, i, w, model).p_identify ==
              ref::tb_p_identify(family, i, w, timing));
      }
      long longest = 0;
      for (const auto& c : family) longest = std::max(longest, c.period());
      const rational never(6 * longest + 5, 2);  // wider than any finite W_id of these codes
      auto check_w_id = [&](const std::vector<ref::tb_code>& f, std::size_t at,
                            const std::optional<rational>& w_id) {
        if (w_id) {
          CAPTURE(beams::to_string(*w_id));
          CHECK(ref::tb_p_identify(f, at, *w_id, timing) == 1);
          if (*w_id > 0) CHECK(ref::tb_p_identify(f, at, *w_id - rational(1, 1000), timing) < 1);
        } else {
          CHECK(ref::tb_p_identify(f, at, never, timing) < 1);
        }
      };
      check_w_id(family, i, beams::identification_window(lib, i, model));
      const std::size_t j = (i + 1) % family.size();
      check_w_id({family[i], family[j]}, 0,
                 beams::pairwise_identification_window(lib[i], lib[j], model));
    }
  }

  TEST_CASE("timing margin: identified from W_lo at the margin iff attained, below yes, above no") {
    beams_test::random_source rng(1513);
    int bounded = 0;
    for (int trial = 0; trial < 12; ++trial) {
      const auto family = random_family(rng, 6);
      const auto lib = library_family(family);
      ref::tb_timing timing = random_timing(rng);
      timing.tolerance = 0;  // the margin measures it
      const auto w_id = beams::family_identification_window(lib, library_timing(timing));
      if (!w_id) continue;
      // W_lo: the family's W_id under the rest of the model, or a little more.
      const rational w_lo = *w_id + rational(rng.uniform(0, 8), 4);
      const auto margin = beams::family_margin(lib, w_lo, library_timing(timing));
      CAPTURE(family[0].bits);
      CAPTURE(family[1].bits);
      CAPTURE(beams::to_string(w_lo));
      CAPTURE(beams::to_string(timing.relative));
      CAPTURE(beams::to_string(timing.mark_excess));
      REQUIRE(margin);
      CHECK(ref::tb_family_identified(family, w_lo, timing));
      if (!margin->tolerance) {  // unbounded: no absolute tolerance breaks it
        ref::tb_timing loose = timing;
        loose.tolerance = 10 * w_lo;
        CHECK(ref::tb_family_identified(family, w_lo, loose));
        continue;
      }
      ++bounded;
      const rational m = *margin->tolerance;
      CAPTURE(beams::to_string(m));
      CHECK(m >= 0);
      ref::tb_timing at = timing, below = timing, above = timing;
      at.tolerance = m;
      above.tolerance = m + rational(1, 1000);
      CHECK(ref::tb_family_identified(family, w_lo, at) == margin->attained);
      CHECK_FALSE(ref::tb_family_identified(family, w_lo, above));
      if (m > 0) {
        below.tolerance = m - std::min(rational(m / 2), rational(1, 1000));
        CHECK(ref::tb_family_identified(family, w_lo, below));
      }
      // The pair that sets it is not identified above the margin on its own.
      const std::size_t ci = margin->code, cj = margin->against;
      if (cj != ci) CHECK(ref::tb_p_identify({family[ci], family[cj]}, 0, w_lo, above) < 1);
    }
    CHECK(bounded >= 4);
  }

  TEST_CASE("decode round trip: identifying windows, distorted within the margin, decode to i") {
    beams_test::random_source rng(1514);
    int checked = 0;
    for (int trial = 0; trial < 10; ++trial) {
      const auto family = random_family(rng, 6);
      const auto lib = library_family(family);
      ref::tb_timing timing = random_timing(rng);
      timing.tolerance = 0;
      const auto w_id = beams::family_identification_window(lib, library_timing(timing));
      if (!w_id) continue;
      const rational w_lo = *w_id + rational(rng.uniform(0, 4), 2);
      const auto margin = beams::family_margin(lib, w_lo, library_timing(timing));
      REQUIRE(margin);
      // The distortion the margin covers: the margin itself when attained, else a bit less.
      rational m = margin->tolerance ? *margin->tolerance : rational(3);
      if (!margin->attained) m = m * 3 / 4;
      timing.tolerance = m;
      const beams::timing_model model = library_timing(timing);
      CAPTURE(family[0].bits);
      CAPTURE(family[1].bits);
      CAPTURE(beams::to_string(m));
      for (std::size_t i = 0; i < family.size(); ++i)
        for (int k = 0; k < 12; ++k) {
          const rational w = w_lo + beams_test::random_window(rng, 0, 2 * family[i].period(), 3);
          // Phases on a fine odd grid: almost every phase identifies, and these are not cuts.
          const rational tau(rng.uniform(0, 1009 * family[i].period() - 1), 1009);
          const ref::tb_durations truth = ref::tb_observe(family[i], tau, w);
          CAPTURE(i);
          CAPTURE(beams::to_string(w));
          CAPTURE(beams::to_string(tau));
          REQUIRE(ref::tb_identifies(family, i, truth, timing));
          const auto measured = distorted(truth, timing, rng);
          if (!measured) continue;  // the model would measure a duration <= 0
          const beams::decoding d = beams::decode(lib, library_durations(*measured), model);
          CHECK(d.identified == std::optional<std::size_t>(i));
          CHECK(ref::tb_decode(family, *measured, timing) == std::optional<std::size_t>(i));
          ++checked;
        }
    }
    CHECK(checked >= 60);
  }
#endif
}
