// Fuzzes the candidate enumeration: for any length and run limits, Burnside's count equals
// the listing's size, and the listing is increasing, canonical and within the limits.
#include "beams/search/candidates.hpp"
#include "fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace s = beams::search;
  beams_fuzz::reader in(data, size);
  const int length = in.in(1, 18);
  s::run_limits limits;
  limits.min_on = in.in(1, 4);
  limits.max_on = in.byte() % 4 == 0 ? s::max_length : in.in(limits.min_on, 12);
  limits.min_off = in.in(1, 4);
  limits.max_off = in.byte() % 4 == 0 ? s::max_length : in.in(limits.min_off, 12);
  const std::uint64_t count = s::count_candidates(length, limits);
  const std::vector<std::uint64_t> listed = s::list_candidates(length, limits);
  BEAMS_FUZZ_CHECK(count == listed.size());
  for (std::size_t k = 0; k < listed.size(); ++k) {
    if (k > 0) BEAMS_FUZZ_CHECK(listed[k - 1] < listed[k]);
    BEAMS_FUZZ_CHECK(s::canonical_rotation(listed[k], length) == listed[k]);
    BEAMS_FUZZ_CHECK(s::meets_limits(listed[k], length, limits));
  }
  return 0;
}
