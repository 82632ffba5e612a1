// Exact real numbers of the form a + b*sqrt(m): where a cubic's maximum can lie.
#pragma once

#include <string>

#include "beams/rational.hpp"

namespace beams {

/// a + b*sqrt(m) with rationals a, b and an integer m >= 0. Normalised so that b == 0
/// whenever sqrt(m) is rational; two values are then equal exactly when their a agree and
/// b^2 m agree with b of the same sign. All comparisons are exact.
class exact_real {
 public:
  exact_real() = default;
  exact_real(const rational& a) : a_(a) {}  // NOLINT: rationals are exact reals
  exact_real(const rational& a, const rational& b, const big_int& m);

  const rational& rational_part() const { return a_; }
  const rational& surd_coefficient() const { return b_; }
  const big_int& radicand() const { return m_; }
  bool is_rational() const { return b_ == 0; }

  /// Sign of the value: -1, 0 or 1, exact.
  int sign() const;
  /// For display only.
  double to_double() const;
  /// "p/q" when rational, else "a + b*sqrt(m)" with reduced rationals.
  std::string to_string() const;

  friend exact_real operator-(const exact_real& x);
  /// Exact three-way comparison.
  friend int compare(const exact_real& x, const exact_real& y);
  friend bool operator==(const exact_real& x, const exact_real& y) { return compare(x, y) == 0; }
  friend bool operator<(const exact_real& x, const exact_real& y) { return compare(x, y) < 0; }
  friend bool operator>(const exact_real& x, const exact_real& y) { return compare(x, y) > 0; }
  friend bool operator<=(const exact_real& x, const exact_real& y) { return compare(x, y) <= 0; }
  friend bool operator>=(const exact_real& x, const exact_real& y) { return compare(x, y) >= 0; }

 private:
  rational a_, b_;
  big_int m_ = 0;
};

/// Arithmetic in Q(sqrt(m)) for values sharing the radicand m (or rational ones).
/// REQUIRES: x and y are rational or have the same radicand.
exact_real operator+(const exact_real& x, const exact_real& y);
exact_real operator*(const exact_real& x, const exact_real& y);

}  // namespace beams
