// Fuzzes parse_observed (decode --observed): any text is refused with an input_error, or gives
// bursts and gaps that alternate (one burst more than gaps), all positive, which read back the
// same when written again as "b US, g US, ..." with exact p/q durations.
#include <string>

#include "beams/error.hpp"
#include "beams/identification.hpp"
#include "beams/rational.hpp"
#include "fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  beams_fuzz::reader in(data, size);
  const beams::rational ticks_per[] = {beams::rational(1, 10), beams::rational(1),
                                       beams::rational(7, 3)};
  const beams::rational tick_us = ticks_per[in.in(0, 2)];
  beams::observed_durations o;
  try {
    o = beams::parse_observed(in.rest(), tick_us);
  } catch (const beams::input_error&) {
    return 0;
  }
  BEAMS_FUZZ_CHECK(o.bursts.size() == o.gaps.size() + 1);
  std::string text;
  for (std::size_t k = 0; k < o.bursts.size(); ++k) {
    BEAMS_FUZZ_CHECK(o.bursts[k] > 0);
    if (k) {
      BEAMS_FUZZ_CHECK(o.gaps[k - 1] > 0);
      text += ", g " + to_string(o.gaps[k - 1] * tick_us) + ", ";
    }
    text += "b " + to_string(o.bursts[k] * tick_us);
  }
  BEAMS_FUZZ_CHECK(beams::parse_observed(text, tick_us) == o);
  return 0;
}
