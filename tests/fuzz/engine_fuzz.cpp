// Fuzzes the exact engine on small inputs against the brute-force reference written apart
// (tests/reference/brute_force.hpp): one-window analysis, the exact curve at that window, and
// the turret simulator's single observation, all exactly equal.
#include <string>

#include "beams/analysis.hpp"
#include "beams/curve.hpp"
#include "beams/error.hpp"
#include "beams/simulation.hpp"
#include "fuzz/fuzz_common.hpp"
#include "reference/brute_force.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  beams_fuzz::reader in(data, size);
  const int length = in.in(1, 10);
  std::string bits;
  for (int k = 0; k < length; ++k) bits += (in.byte() & 1) ? '1' : '0';
  if (bits.find('1') == std::string::npos) bits[0] = '1';
  const long t1 = in.in(1, 3), t0 = in.in(1, 3);
  const beams::code c = beams::code::from_bits(bits, t1, t0);
  const long q = in.in(1, 4);
  const long p = in.in(0, static_cast<int>(2 * c.period() * q));
  const beams::rational w(p, q);
  const auto ticks = beams_test::reference::ticks_of(bits, t1, t0);

  const beams::window_analysis a = beams::analyze_window(c, w);
  if (w > 0) {
    const auto ref = beams_test::reference::analyze(ticks, w);
    BEAMS_FUZZ_CHECK(a.p_detect == ref.p_detect);
    if (ref.detected) {
      BEAMS_FUZZ_CHECK(a.moments.mean_entering == ref.mean_entering);
      BEAMS_FUZZ_CHECK(a.moments.mean_leaving == ref.mean_leaving);
      BEAMS_FUZZ_CHECK(a.moments.var_error == ref.var_error);
      BEAMS_FUZZ_CHECK(a.moments.covariance == ref.covariance);
      const beams::variance_curve curve = beams::compute_curve(c, w, w);
      BEAMS_FUZZ_CHECK(beams::curve_value(curve, w) == ref.var_error);
    }
  } else {
    BEAMS_FUZZ_CHECK(!a.detected());
  }

  // One observation at a rational phase, against the carrier tick by tick.
  const beams::rational tau(in.in(0, static_cast<int>(c.period() * 4)), in.in(1, 4));
  const beams::observation o = beams::observe(c, tau, w);
  const beams::rational end = tau + w;
  bool seen = false;
  beams::rational first, last;
  const long period = static_cast<long>(ticks.size());
  for (long t = static_cast<long>(beams::floor(tau)); beams::rational(t) < end; ++t) {
    if (!ticks[static_cast<std::size_t>(t % period)]) continue;
    const beams::rational lo = std::max(beams::rational(t), tau);
    const beams::rational hi = std::min(beams::rational(t + 1), end);
    if (!(lo < hi)) continue;
    if (!seen) first = lo;
    seen = true;
    last = hi;
  }
  BEAMS_FUZZ_CHECK(o.detected == seen);
  if (seen) {
    BEAMS_FUZZ_CHECK(o.entering_error == first - tau);
    BEAMS_FUZZ_CHECK(o.leaving_error == last - end);
  }
  return 0;
}
