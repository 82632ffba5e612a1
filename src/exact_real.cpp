// Exact arithmetic and comparison of quadratic surds a + b*sqrt(m).
#include "beams/exact_real.hpp"

#include <fmt/format.h>

#include <cassert>
#include <cmath>

namespace beams {

namespace {

int sign_of(const rational& x) {
  return x > 0 ? 1 : (x < 0 ? -1 : 0);
}

/// sign(u + v*sqrt(m)) for m > 0.
int sign_of(const rational& u, const rational& v, const big_int& m) {
  int su = sign_of(u), sv = sign_of(v);
  if (sv == 0) return su;
  if (su == 0 || su == sv) return sv;
  rational diff = u * u - v * v * rational(m);  // compare |u| with |v| sqrt(m)
  return diff > 0 ? su : (diff < 0 ? sv : 0);
}

/// sign(u + v*sqrt(m) + w*sqrt(n)) for m, n > 0.
int sign_of(const rational& u, const rational& v, const big_int& m, const rational& w,
            const big_int& n) {
  int sa = sign_of(u, v, m), sb = sign_of(w);
  if (sb == 0) return sa;
  if (sa == 0 || sa == sb) return sb;
  // (u + v sqrt m)^2 - w^2 n = (u^2 + v^2 m - w^2 n) + 2uv sqrt m
  int s = sign_of(u * u + v * v * rational(m) - w * w * rational(n), 2 * u * v, m);
  return s > 0 ? sa : (s < 0 ? sb : 0);
}

}  // namespace

exact_real::exact_real(const rational& a, const rational& b, const big_int& m) : a_(a) {
  assert(m >= 0);
  if (b == 0 || m == 0) return;
  big_int root = sqrt(m);
  if (root * root == m) {
    a_ += b * rational(root);
    return;
  }
  b_ = b;
  m_ = m;
}

int exact_real::sign() const {
  return is_rational() ? sign_of(a_) : sign_of(a_, b_, m_);
}

double exact_real::to_double() const {
  double value = beams::to_double(a_);
  if (!is_rational()) value += beams::to_double(b_) * std::sqrt(m_.convert_to<double>());
  return value;
}

std::string exact_real::to_string() const {
  if (is_rational()) return beams::to_string(a_);
  std::string surd =
      fmt::format("{}*sqrt({})", beams::to_string(b_ < 0 ? rational(-b_) : b_), m_.str());
  if (a_ == 0) return b_ < 0 ? "-" + surd : surd;
  return fmt::format("{} {} {}", beams::to_string(a_), b_ < 0 ? '-' : '+', surd);
}

exact_real operator-(const exact_real& x) {
  exact_real r = x;
  r.a_ = -r.a_;
  r.b_ = -r.b_;
  return r;
}

int compare(const exact_real& x, const exact_real& y) {
  rational da = x.a_ - y.a_;
  if (x.is_rational() && y.is_rational()) return sign_of(da);
  if (y.is_rational()) return sign_of(da, x.b_, x.m_);
  if (x.is_rational()) return sign_of(da, -y.b_, y.m_);
  return sign_of(da, x.b_, x.m_, -y.b_, y.m_);
}

exact_real operator+(const exact_real& x, const exact_real& y) {
  if (y.is_rational())
    return exact_real(x.rational_part() + y.rational_part(), x.surd_coefficient(), x.radicand());
  if (x.is_rational()) return y + x;
  assert(x.radicand() == y.radicand());
  return exact_real(x.rational_part() + y.rational_part(),
                    x.surd_coefficient() + y.surd_coefficient(), x.radicand());
}

exact_real operator*(const exact_real& x, const exact_real& y) {
  if (x.is_rational() && y.is_rational()) return exact_real(x.rational_part() * y.rational_part());
  const big_int& m = x.is_rational() ? y.radicand() : x.radicand();
  assert(x.is_rational() || y.is_rational() || x.radicand() == y.radicand());
  const rational &a = x.rational_part(), &b = x.surd_coefficient();
  const rational &c = y.rational_part(), &d = y.surd_coefficient();
  return exact_real(a * c + b * d * rational(m), a * d + b * c, m);
}

}  // namespace beams
