// The report's closed forms, eqs. (108)-(115), written out as the report gives them.
//
// Source: seed/000_ef9761485457e349.txt, section 4.3. Units: phi0 = 1 tick (t1 = t0 = 1),
// period P = 12 ticks for C_i = 1^i 0 1^(10-i) 0 (Nc = 5), p0 = 1/6, p1 = 5/6. The variance
// is sigma^2 = p0 phi0^2 / 6 * P_case(lambda), lambda being W minus the start of the case's
// interval (in units of phi0).
//
// Typo fixed: in eq. (114) the first "P_D" line reads "11 phi0 <= phi_W mod 12 phi0 < 11 phi0",
// an empty interval; the line after it gives the intended "11 phi0 <= ... < 12 phi0" and that
// is what is coded below (the duplicate empty line is dropped).
#pragma once

#include <boost/multiprecision/cpp_int.hpp>
#include <stdexcept>

namespace beams_test::report {

using rational = boost::multiprecision::cpp_rational;

inline const rational p0{1, 6};
inline const rational p1{5, 6};

// Eqs. (108)-(113).
inline rational P_0(const rational& l) {
  return l * l * l / (p1 + p0 * l);
}
inline rational P_A(const rational&) {
  return 1;
}
inline rational P_B(const rational& l) {
  return 1 - l * l * l / 4;
}
inline rational P_C(const rational& l) {
  return (3 - 3 * l + 3 * l * l + l * l * l) / 4;
}
inline rational P_D(const rational& l) {
  return 1 - l * l * l / 2;
}
inline rational P_E(const rational& l) {
  return (1 - 3 * l + 3 * l * l + l * l * l) / 2;
}

/// The case of eq. (114) / (115) at W and its lambda.
struct report_case {
  char label;  // '0', 'A'..'E'
  rational lambda;
};

inline rational mod(const rational& w, long period) {
  rational q = w / period;
  boost::multiprecision::cpp_int whole = numerator(q) / denominator(q);  // q >= 0: floor
  return w - rational(whole) * period;
}

/// Case and lambda for code C_i (1 <= i <= 5, Nc = 5) at window W > 0, per eqs. (114), (115).
inline report_case case_of(int i, const rational& w) {
  if (w <= 0) throw std::invalid_argument("report: W must be > 0");
  if (w < 1) return {'0', w};  // 0 <= phi_W < phi0
  if (i == 5) {                // eq. (115): period 6 phi0
    const rational r = mod(w, 6);
    if (r < 1) return {'E', r};  // only reached for W >= 6
    if (r < 5) return {'A', r - 1};
    return {'D', r - 5};
  }
  if (i < 1 || i > 4) throw std::invalid_argument("report: code index is 1..5");
  const rational r = mod(w, 12);  // eq. (114): period 12 phi0
  if (r < 1) return {'E', r};     // only reached for W >= 12
  if (r < i) return {'A', r - 1};
  if (r < i + 1) return {'B', r - i};
  if (r < i + 2) return {'C', r - (i + 1)};
  if (r < 10 - i) return {'A', r - (i + 2)};
  if (r < 11 - i) return {'B', r - (10 - i)};
  if (r < 12 - i) return {'C', r - (11 - i)};
  if (r < 11) return {'A', r - (12 - i)};
  return {'D', r - 11};  // the typo-fixed line: 11 <= W mod 12 < 12
}

/// sigma^2(W) of C_i in ticks^2 (phi0 = 1 tick), eqs. (114) and (115).
inline rational variance(int i, const rational& w) {
  const report_case c = case_of(i, w);
  const rational unit = p0 / 6;  // p0 phi0^2 / 6
  switch (c.label) {
    case '0':
      return unit * P_0(c.lambda);
    case 'A':
      return unit * P_A(c.lambda);
    case 'B':
      return unit * P_B(c.lambda);
    case 'C':
      return unit * P_C(c.lambda);
    case 'D':
      return unit * P_D(c.lambda);
    default:
      return unit * P_E(c.lambda);
  }
}

}  // namespace beams_test::report
