// Cubic polynomials with overflow-checked 128-bit integer coefficients (internal).
#pragma once

#include <array>

#include "beams/checked.hpp"
#include "beams/rational.hpp"

namespace beams {

/// c[0] + c[1] x + c[2] x^2 + c[3] x^3. Products of higher degree are a bug (assert).
struct cubic {
  std::array<int128, 4> c{};

  friend cubic operator+(const cubic& p, const cubic& q) {
    cubic r;
    for (int k = 0; k < 4; ++k) r.c[k] = checked_add(p.c[k], q.c[k]);
    return r;
  }
  friend cubic operator-(const cubic& p, const cubic& q) {
    cubic r;
    for (int k = 0; k < 4; ++k) r.c[k] = checked_sub(p.c[k], q.c[k]);
    return r;
  }
  friend cubic operator*(int128 s, const cubic& p) {
    cubic r;
    for (int k = 0; k < 4; ++k) r.c[k] = checked_mul(s, p.c[k]);
    return r;
  }
  cubic& operator+=(const cubic& q) { return *this = *this + q; }
  cubic& operator-=(const cubic& q) { return *this = *this - q; }
};

cubic operator*(const cubic& p, const cubic& q);

/// p(x - d): the same curve moved right by d.
cubic shifted(const cubic& p, int128 d);

/// Exact values.
int128 evaluate(const cubic& p, int128 x);
rational evaluate(const cubic& p, const rational& x);
/// For locating candidates only.
long double evaluate(const cubic& p, long double x);

/// Exact integral of p over [0, length] times 12 (an integer for an integer length).
int128 twelve_times_integral(const cubic& p, int128 length);
rational integral(const cubic& p, const rational& u, const rational& v);

}  // namespace beams
