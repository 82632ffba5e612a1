// Shared helpers of the libFuzzer harnesses: reading small numbers from the input, and the
// one way a harness reports a finding (abort, so libFuzzer saves the input).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace beams_fuzz {

/// Reads the input front to back; past the end every read is 0.
class reader {
 public:
  reader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  /// A value in [lo, hi].
  int in(int lo, int hi) { return lo + byte() % (hi - lo + 1); }
  std::string_view rest() const {
    return {reinterpret_cast<const char*>(data_ + pos_), size_ - pos_};
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_, pos_ = 0;
};

/// A finding: print what broke and abort (libFuzzer then writes the crashing input).
[[noreturn]] inline void finding(const char* what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what);
  std::abort();
}

#define BEAMS_FUZZ_CHECK(condition)                      \
  do {                                                   \
    if (!(condition)) ::beams_fuzz::finding(#condition); \
  } while (0)

}  // namespace beams_fuzz
