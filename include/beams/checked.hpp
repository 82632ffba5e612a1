// Overflow-checked integer arithmetic on 64- and 128-bit integers (never wraps).
#pragma once

#include <cstdint>
#include <string_view>

#include "beams/error.hpp"

namespace beams {

using int128 = __int128;

namespace detail {
[[noreturn]] void throw_overflow(std::string_view what);
}  // namespace detail

/// a + b, a - b, a * b; each throws overflow_error instead of wrapping.
template <class T>
T checked_add(T a, T b) {
  T r;
  if (__builtin_add_overflow(a, b, &r)) detail::throw_overflow("addition");
  return r;
}
template <class T>
T checked_sub(T a, T b) {
  T r;
  if (__builtin_sub_overflow(a, b, &r)) detail::throw_overflow("subtraction");
  return r;
}
template <class T>
T checked_mul(T a, T b) {
  if constexpr (sizeof(T) == 16) {
    // Two factors that fit in 64 bits cannot overflow 128: skip the slow generic check.
    constexpr T limit = T(1) << 62;
    if (a > -limit && a < limit && b > -limit && b < limit) return a * b;
  }
  T r;
  if (__builtin_mul_overflow(a, b, &r)) detail::throw_overflow("multiplication");
  return r;
}

}  // namespace beams
