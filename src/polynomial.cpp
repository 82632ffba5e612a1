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
  // Horner on (x - d): r = ((p3 (x-d) + p2)(x-d) + p1)(x-d) + p0.
  const cubic step{{-d, 1, 0, 0}};
  cubic r{{p.c[3], 0, 0, 0}};
  for (int k = 2; k >= 0; --k) {
    r = r * step;
    r.c[0] = checked_add(r.c[0], p.c[k]);
  }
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

int128 twelve_times_integral(const cubic& p, int128 u, int128 v) {
  // 12 * sum_k c_k (v^(k+1) - u^(k+1)) / (k+1); 12/(k+1) is an integer for k <= 3.
  int128 total = 0, pu = u, pv = v;
  for (int k = 0; k < 4; ++k) {
    int128 term = checked_mul(checked_mul(p.c[k], int128(12 / (k + 1))), checked_sub(pv, pu));
    total = checked_add(total, term);
    pu = checked_mul(pu, u);
    pv = checked_mul(pv, v);
  }
  return total;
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

big_int to_big_int(int128 x) {
  bool negative = x < 0;
  unsigned __int128 magnitude = negative ? -static_cast<unsigned __int128>(x) : x;
  big_int r = static_cast<std::uint64_t>(magnitude >> 64);
  r <<= 64;
  r += static_cast<std::uint64_t>(magnitude);
  return negative ? big_int(-r) : r;
}

rational to_rational(int128 x) { return rational(to_big_int(x)); }

}  // namespace beams
