// Deterministic random codes and windows for the property tests (same cases on every machine).
#pragma once

#include <algorithm>
#include <boost/multiprecision/cpp_int.hpp>
#include <cstdint>
#include <string>

namespace beams_test {

/// splitmix64: tiny, portable, and the same sequence everywhere (std distributions are not).
class random_source {
 public:
  explicit random_source(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  /// Uniform integer in [lo, hi].
  long uniform(long lo, long hi) {
    return lo + static_cast<long>(next() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool chance(int percent) { return uniform(1, 100) <= percent; }

 private:
  std::uint64_t state_;
};

/// A random bit string of length min_len..max_len with at least one 1; often with runs of
/// several zeros (a stretch of 2..4 zeros is forced in about half of the codes).
inline std::string random_bits(random_source& rng, long min_len = 2, long max_len = 20) {
  const long length = rng.uniform(min_len, max_len);
  std::string bits;
  for (long k = 0; k < length; ++k) bits += rng.chance(60) ? '1' : '0';
  if (length >= 4 && rng.chance(50)) {
    const long run = rng.uniform(2, std::min<long>(4, length - 1));
    const long at = rng.uniform(0, length - run);
    for (long k = 0; k < run; ++k) bits[at + k] = '0';
  }
  if (bits.find('1') == std::string::npos) bits[rng.uniform(0, length - 1)] = '1';
  return bits;
}

/// A random rational in (lo, hi] with denominator 1..max_den (lo, hi integers, lo < hi).
inline boost::multiprecision::cpp_rational random_window(random_source& rng, long lo, long hi,
                                                         long max_den = 6) {
  const long den = rng.uniform(1, max_den);
  const long num = rng.uniform(lo * den + 1, hi * den);
  return boost::multiprecision::cpp_rational(num, den);
}

}  // namespace beams_test
