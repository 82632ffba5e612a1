// Fuzzes the receiver-limit parsers (us ranges, --max-zero-run, length ranges) and the
// conversion of the limits to ticks and bits: input_error or consistent limits, nothing else.
#include <string>
#include <vector>

#include "beams/error.hpp"
#include "beams/search/candidates.hpp"
#include "beams/search/search.hpp"
#include "fuzz/fuzz_common.hpp"

namespace {
std::vector<std::string> fields(std::string_view text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (out.size() < 7) {
    const std::size_t end = text.find('\n', start);
    out.emplace_back(text.substr(start, end == std::string_view::npos ? end : end - start));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  out.resize(7);
  return out;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> f =
      fields(std::string_view(reinterpret_cast<const char*>(data), size));
  namespace s = beams::search;
  try {
    const s::length_range r = s::parse_length_range(f[6]);
    BEAMS_FUZZ_CHECK(1 <= r.from && r.from <= r.to && r.to <= s::max_length);
  } catch (const beams::input_error&) {
  }
  try {
    s::receiver_limits limits;
    if (!f[0].empty()) limits.t1_us = beams::parse_rational(f[0], "--t1-us");
    if (!f[1].empty()) limits.t0_us = beams::parse_rational(f[1], "--t0-us");
    if (!f[2].empty()) limits.tick_us = beams::parse_rational(f[2], "--tick-us");
    limits.burst_us = s::parse_us_range(f[3], "--burst-us");
    limits.gap_us = s::parse_us_range(f[4], "--gap-us");
    limits.max_zero_run = s::parse_max_zero_run(f[5]);
    for (const s::us_range* u : {&limits.burst_us, &limits.gap_us}) {
      if (u->min) BEAMS_FUZZ_CHECK(*u->min >= 0);
      if (u->min && u->max) BEAMS_FUZZ_CHECK(*u->min <= *u->max);
    }
    if (limits.max_zero_run) BEAMS_FUZZ_CHECK(*limits.max_zero_run >= 1);
    const s::symbol_ticks t = s::to_ticks(limits);
    BEAMS_FUZZ_CHECK(t.t1 >= 1 && t.t1 <= beams::max_symbol_ticks);
    BEAMS_FUZZ_CHECK(t.t0 >= 1 && t.t0 <= beams::max_symbol_ticks);
    const s::run_limits runs = s::to_run_limits(limits);
    BEAMS_FUZZ_CHECK(1 <= runs.min_on && runs.min_on <= runs.max_on);
    BEAMS_FUZZ_CHECK(1 <= runs.min_off && runs.min_off <= runs.max_off);
    BEAMS_FUZZ_CHECK(runs.max_on <= s::max_length && runs.max_off <= s::max_length);
  } catch (const beams::input_error&) {
  }
  return 0;
}
