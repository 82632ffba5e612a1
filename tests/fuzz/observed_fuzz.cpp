// Fuzzes parse_observed (decode --observed): any text is refused with an input_error, or gives
// bursts and gaps that alternate (one burst more than gaps), all positive, which read back the
// same when written again as "b US, g US, ..." with exact p/q durations (when that form is
// within parse_rational's digit cap).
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
      text += ", g " + beams::to_string(beams::rational(o.gaps[k - 1] * tick_us)) + ", ";
    }
    text += "b " + beams::to_string(beams::rational(o.bursts[k] * tick_us));
  }
  // The p/q form of a long decimal can pass parse_rational's digit cap, which is not this
  // parser's concern: only what reads back must read back the same.
  beams::observed_durations again;
  try {
    again = beams::parse_observed(text, tick_us);
  } catch (const beams::input_error&) {
    return 0;
  }
  BEAMS_FUZZ_CHECK(again == o);
  return 0;
}
