// Cubic polynomials with overflow-checked 128-bit integer coefficients.
#include "polynomial.hpp"

#include <cassert>

namespace beams {

cubic operator*(const cubic& p, const cubic& q) {
  cubic r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      if (p.c[i] == 0 || q.c[j] == 0) continue;
      assert(i + j < 4 && "cubic product of degree > 3");
      r.c[i + j] = checked_add(r.c[i + j], checked_mul(p.c[i], q.c[j]));
    }
  return r;
}

cubic shifted(const cubic& p, int128 d) {
  // Binomial expansion of p3 (x-d)^3 + p2 (x-d)^2 + p1 (x-d) + p0.
  const int128 d2 = checked_mul(d, d), d3 = checked_mul(d2, d);
  cubic r;
  r.c[3] = p.c[3];
  r.c[2] = checked_sub(p.c[2], checked_mul(checked_mul(int128(3), p.c[3]), d));
  r.c[1] = checked_add(checked_sub(p.c[1], checked_mul(checked_mul(int128(2), p.c[2]), d)),
                       checked_mul(checked_mul(int128(3), p.c[3]), d2));
  r.c[0] =
      checked_sub(checked_add(checked_sub(p.c[0], checked_mul(p.c[1], d)), checked_mul(p.c[2], d2)),
                  checked_mul(p.c[3], d3));
  return r;
}

int128 evaluate(const cubic& p, int128 x) {
  int128 r = p.c[3];
  for (int k = 2; k >= 0; --k) r = checked_add(checked_mul(r, x), p.c[k]);
  return r;
}

rational evaluate(const cubic& p, const rational& x) {
  rational r = to_rational(p.c[3]);
  for (int k = 2; k >= 0; --k) r = r * x + to_rational(p.c[k]);
  return r;
}

long double evaluate(const cubic& p, long double x) {
  long double r = static_cast<long double>(p.c[3]);
  for (int k = 2; k >= 0; --k) r = r * x + static_cast<long double>(p.c[k]);
  return r;
}

int128 twelve_times_integral(const cubic& p, int128 length) {
  // 12 * (c0 L + c1 L^2 / 2 + c2 L^3 / 3 + c3 L^4 / 4), in Horner form.
  int128 r = checked_mul(int128(3), p.c[3]);
  r = checked_add(checked_mul(r, length), checked_mul(int128(4), p.c[2]));
  r = checked_add(checked_mul(r, length), checked_mul(int128(6), p.c[1]));
  r = checked_add(checked_mul(r, length), checked_mul(int128(12), p.c[0]));
  return checked_mul(r, length);
}

rational integral(const cubic& p, const rational& u, const rational& v) {
  rational total = 0, pu = u, pv = v;
  for (int k = 0; k < 4; ++k) {
    total += to_rational(p.c[k]) * (pv - pu) / (k + 1);
    pu *= u;
    pv *= v;
  }
  return total;
}

}  // namespace beams
