// Fuzzes parse_family_text (the family file reader, json::parse under it): any text is refused
// with an input_error, or reads to a family whose file (family_json) reads back to the same
// file, so nothing the reader accepts is lost or changed by writing it.
#include <string>

#include "beams/error.hpp"
#include "beams/family_file.hpp"
#include "fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::string written;
  try {
    written = beams::family_json(beams::parse_family_text(text, "fuzz.json")).dump();
  } catch (const beams::input_error&) {
    return 0;  // refused (overflow_error is one too)
  }
  std::string again;
  try {
    again = beams::family_json(beams::parse_family_text(written, "written.json")).dump();
  } catch (const beams::input_error&) {
    beams_fuzz::finding("a family the reader accepted was written as a file it refuses");
  }
  BEAMS_FUZZ_CHECK(again == written);
  return 0;
}
