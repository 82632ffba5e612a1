// Fuzzes identification on small fuzzed families against the brute force written apart
// (tests/reference/identification_brute.hpp): P_id, the bias and sigma^2_id at one window, and
// decode's verdict on the observation of one sampled phase, all exactly equal.
#include <string>
#include <vector>

#include "beams/code.hpp"
#include "beams/identification.hpp"
#include "beams/rational.hpp"
#include "fuzz/fuzz_common.hpp"
#include "reference/identification_brute.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  beams_fuzz::reader in(data, size);
  const int n = in.in(1, 3);
  const long t1 = in.in(1, 2), t0 = in.in(1, 2);
  const long tolerance = in.in(0, 3) == 3 ? 1 : 0;
  std::vector<std::string> bits;
  std::vector<beams::code> family;
  for (int j = 0; j < n; ++j) {
    const int length = in.in(2, 7);
    std::string b;
    for (int k = 0; k < length; ++k) b += (in.byte() & 1) ? '1' : '0';
    if (b.find('1') == std::string::npos) b[0] = '1';
    bits.push_back(b);
    family.push_back(beams::code::from_bits(b, t1, t0));
  }
  const std::size_t i = static_cast<std::size_t>(in.in(0, n - 1));
  const long q = in.in(1, 3);
  const long p = in.in(1, static_cast<int>(2 * family[i].period() * q));
  const beams::rational w(p, q);
  const beams_test::reference::id_family f{bits, t1, t0};

  // The whole window: P_id and the moments given identification.
  // The reference's tolerance d (confusable at |a - b| <= d) is the timing model's d / 2 for
  // identification, d for decoding measured durations (docs/design.md section 7).
  const auto exact =
      beams::analyze_identification(family, i, w, beams::timing_model{beams::rational(tolerance, 2)});
  const auto ref = beams_test::reference::analyze_identification(f, i, w, tolerance);
  BEAMS_FUZZ_CHECK(exact.p_identify == ref.p_identify);
  if (ref.identified) {
    BEAMS_FUZZ_CHECK(exact.identified.moments.mean_error == ref.mean_error);
    BEAMS_FUZZ_CHECK(exact.identified.moments.var_error == ref.var_error);
  }

  // One phase, the midpoint of a cell of width 1/q: decode against the reference's verdict.
  const long cells = static_cast<long>(family[i].period()) * q;
  const long k = in.in(0, static_cast<int>(cells - 1));
  const beams::rational tau(2 * k + 1, 2 * q);  // the reference starts bit 0 at time 0
  const beams::observed_durations o = beams::observe_window(family[i], tau, w);
  const beams::decoding d = beams::decode(family, o, beams::timing_model{beams::rational(tolerance)});
  const bool engine = d.identified && *d.identified == i;
  BEAMS_FUZZ_CHECK(engine == beams_test::reference::identifies_at(f, i, 2 * q, 2 * k + 1, 2 * p,
                                                                  tolerance));
  return 0;
}
