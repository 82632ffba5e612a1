// Fuzzes code::parse: a spec either gives a code whose invariants hold and whose carrier,
// tick by tick, is the one its bit string describes, or raises input_error.
#include <string>

#include "beams/code.hpp"
#include "beams/error.hpp"
#include "fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  beams_fuzz::reader in(data, size);
  const beams::ticks t1 = in.in(1, 4), t0 = in.in(1, 4);
  const std::string spec(in.rest());
  try {
    const beams::code c = beams::code::parse(spec, t1, t0);
    beams::ticks period = 0;
    bool any_on = false;
    const auto& runs = c.runs();
    for (std::size_t k = 0; k < runs.size(); ++k) {
      BEAMS_FUZZ_CHECK(runs[k].duration >= 1);
      if (runs.size() > 1) BEAMS_FUZZ_CHECK(runs[k].on != runs[(k + 1) % runs.size()].on);
      period += runs[k].duration;
      any_on = any_on || runs[k].on;
    }
    BEAMS_FUZZ_CHECK(any_on);
    BEAMS_FUZZ_CHECK(period == c.period());
    BEAMS_FUZZ_CHECK(c.origin() >= 0 && c.origin() < c.period());
    BEAMS_FUZZ_CHECK(c.period() <= beams::max_period_ticks);
    const std::string& bits = c.bits();
    if (!bits.empty() && c.period() <= 4096) {
      beams::ticks t = 0;
      for (char b : bits)
        for (beams::ticks k = 0; k < (b == '1' ? t1 : t0); ++k, ++t)
          BEAMS_FUZZ_CHECK(c.on_at(t) == (b == '1'));
    }
  } catch (const beams::input_error&) {
  }
  return 0;
}
