// Fuzzes json::parse (depth limit included): any text is refused with std::runtime_error or
// parses to a document whose one-line dump parses back to the same dump.
#include <stdexcept>
#include <string>

#include "beams/json.hpp"
#include "fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::string dumped;
  try {
    dumped = beams::json::parse(text).dump(-1);
  } catch (const std::runtime_error&) {
    return 0;
  }
  BEAMS_FUZZ_CHECK(beams::json::parse(dumped).dump(-1) == dumped);
  return 0;
}
