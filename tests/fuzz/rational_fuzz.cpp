// Fuzzes parse_rational: any text either parses to a value that prints and parses back to
// itself, or raises input_error (never another exception, a crash or a hang).
#include <string>

#include "beams/error.hpp"
#include "beams/rational.hpp"
#include "fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  beams::rational value;
  try {
    value = beams::parse_rational(text, "input");
  } catch (const beams::input_error&) {
    return 0;
  }
  const std::string printed = beams::to_string(value);
  // Printing may need more digits than the parser's limit (1/10^59 prints 61 characters).
  if (printed.size() <= 60) BEAMS_FUZZ_CHECK(beams::parse_rational(printed, "printed") == value);
  return 0;
}
