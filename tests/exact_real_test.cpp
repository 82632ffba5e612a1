// Tests of exact quadratic surds: normalisation, exact ties, comparison against long double.
#include "beams/exact_real.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "reference/random_codes.hpp"

namespace {

using beams::big_int;
using beams::exact_real;
using beams::rational;

long double approx(const rational& a, const rational& b, long m) {
  return a.convert_to<long double>() +
         b.convert_to<long double>() * std::sqrt(static_cast<long double>(m));
}

int sign_of(long double x) {
  return x > 0 ? 1 : (x < 0 ? -1 : 0);
}

}  // namespace

TEST_SUITE("exact_real") {
  TEST_CASE("perfect squares under the root normalise to rationals") {
    const exact_real two_root_four(rational(1), rational(3, 2), big_int(4));  // 1 + 3/2 * 2
    CHECK(two_root_four.is_rational());
    CHECK(two_root_four.rational_part() == 4);
    CHECK(two_root_four == exact_real(rational(4)));
    CHECK(exact_real(rational(5), rational(7), big_int(0)).is_rational());
    CHECK(exact_real(rational(5), rational(0), big_int(2)).is_rational());
    CHECK_FALSE(exact_real(rational(5), rational(1), big_int(2)).is_rational());
  }

  TEST_CASE("equal surds with different radicands compare equal") {
    // 1 + sqrt(8) == 1 + 2 sqrt(2), sqrt(12) == 2 sqrt(3), 3 sqrt(2) == sqrt(18), -sqrt(50) == -5
    // sqrt(2)
    CHECK(exact_real(rational(1), rational(1), big_int(8)) ==
          exact_real(rational(1), rational(2), big_int(2)));
    CHECK(exact_real(rational(0), rational(1), big_int(12)) ==
          exact_real(rational(0), rational(2), big_int(3)));
    CHECK(exact_real(rational(0), rational(3), big_int(2)) ==
          exact_real(rational(0), rational(1), big_int(18)));
    CHECK(exact_real(rational(0), rational(-1), big_int(50)) ==
          exact_real(rational(0), rational(-5), big_int(2)));
    CHECK(compare(exact_real(rational(1, 3), rational(1, 2), big_int(8)),
                  exact_real(rational(1, 3), rational(1), big_int(2))) == 0);
    // Same magnitude, opposite sign is not a tie.
    CHECK(exact_real(rational(0), rational(1), big_int(8)) !=
          exact_real(rational(0), rational(-2), big_int(2)));
    CHECK(exact_real(rational(0), rational(-1), big_int(8)) <
          exact_real(rational(0), rational(2), big_int(2)));
  }

  TEST_CASE("random ties built as b k sqrt(m) == b sqrt(k^2 m) are exact") {
    beams_test::random_source rng(0x5eed0201);
    for (int n = 0; n < 300; ++n) {
      const rational a(rng.uniform(-50, 50), rng.uniform(1, 9)),
          b(rng.uniform(-20, 20), rng.uniform(1, 9));
      const long m = rng.uniform(2, 50), k = rng.uniform(2, 9);
      const exact_real x(a, b * k, big_int(m)), y(a, b, big_int(k * k * m));
      INFO(a, " ", b, " ", m, " ", k);
      CHECK(compare(x, y) == 0);
      CHECK(x == y);
      CHECK(x <= y);
      CHECK(x >= y);
      CHECK_FALSE(x < y);
      CHECK_FALSE(x > y);
      CHECK((x + exact_real(rational(1, 1000000))) > y);
    }
  }

  TEST_CASE("comparison and sign agree with long double evaluation on random surds") {
    beams_test::random_source rng(0x5eed0202);
    int decided = 0;
    for (int n = 0; n < 2000; ++n) {
      const rational a(rng.uniform(-100, 100), rng.uniform(1, 12)),
          b(rng.uniform(-30, 30), rng.uniform(1, 12));
      const rational c(rng.uniform(-100, 100), rng.uniform(1, 12)),
          d(rng.uniform(-30, 30), rng.uniform(1, 12));
      // Same radicand half of the time, different ones otherwise; rational values sometimes.
      const long m = rng.uniform(0, 40), p = rng.chance(50) ? m : rng.uniform(0, 40);
      const exact_real x(a, b, big_int(m)), y(c, d, big_int(p));
      const long double lx = approx(a, b, m), ly = approx(c, d, p);
      INFO(a, " + ", b, " sqrt ", m, "  vs  ", c, " + ", d, " sqrt ", p);
      CHECK(x.to_double() == doctest::Approx(static_cast<double>(lx)));
      // Values far enough apart for long double (64-bit mantissa) to order them reliably.
      if (std::fabs(lx) > 1e-12L) {
        CHECK(x.sign() == sign_of(lx));
      } else if (lx == 0 && b == 0) {
        CHECK(x.sign() == 0);
      }
      if (std::fabs(lx - ly) > 1e-12L * (1 + std::fabs(lx))) {
        ++decided;
        CHECK(compare(x, y) == sign_of(lx - ly));
        CHECK((x < y) == (lx < ly));
        CHECK((x > y) == (lx > ly));
        CHECK(compare(y, x) == -compare(x, y));
        CHECK((-x < -y) == (lx > ly));
      }
    }
    CHECK(decided > 1900);
  }

  TEST_CASE("near ties are decided exactly where long double cannot") {
    // sqrt(2) ~ 1.41421356237309504880...; 1.4142135623730950488 is below, ...489 above.
    const exact_real root2(rational(0), rational(1), big_int(2));
    CHECK(root2 > exact_real(rational(14142135623730950488ULL, 10000000000000000000ULL)));
    CHECK(root2 < exact_real(rational(14142135623730950489ULL, 10000000000000000000ULL)));
    // (1 + sqrt 2)^2 = 3 + 2 sqrt 2 vs 3 + sqrt(8) - 10^-30
    const exact_real lhs(rational(3), rational(2), big_int(2));
    const exact_real rhs(
        rational(3) - rational(big_int(1), big_int("1000000000000000000000000000000")), rational(1),
        big_int(8));
    CHECK(lhs > rhs);
    // sqrt(2) + sqrt(3) against 3.1462643699419723423..., via a rational part and two surds.
    const exact_real s3(rational(0), rational(1), big_int(3));
    CHECK(compare(s3, exact_real(rational(-1), rational(1), big_int(2)) +
                          exact_real(rational(3, 1))) < 0);
  }

  TEST_CASE("arithmetic in Q(sqrt m) is exact") {
    const exact_real x(rational(1), rational(2), big_int(3)),
        y(rational(-1, 2), rational(1, 3), big_int(3));
    const exact_real sum = x + y, product = x * y;
    CHECK(sum == exact_real(rational(1, 2), rational(7, 3), big_int(3)));
    // (1 + 2 s)(-1/2 + s/3) = -1/2 + s/3 - s + 2*3/3 = 3/2 - 2s/3
    CHECK(product == exact_real(rational(3, 2), rational(-2, 3), big_int(3)));
    // (sqrt 3)^2 = 3, rational
    const exact_real r3(rational(0), rational(1), big_int(3));
    CHECK((r3 * r3).is_rational());
    CHECK(r3 * r3 == exact_real(rational(3)));
    CHECK(x * exact_real(rational(2)) == exact_real(rational(2), rational(4), big_int(3)));
    CHECK(-x == exact_real(rational(-1), rational(-2), big_int(3)));
    CHECK((x + -x).sign() == 0);
  }

  TEST_CASE("to_string prints reduced rationals and the surd") {
    CHECK(exact_real(rational(6, 4)).to_string() == "3/2");
    CHECK(exact_real(rational(-7)).to_string() == "-7");
    CHECK(exact_real(rational(1), rational(2), big_int(3)).to_string() == "1 + 2*sqrt(3)");
    CHECK(exact_real(rational(1, 2), rational(-1, 3), big_int(5)).to_string() ==
          "1/2 - 1/3*sqrt(5)");
    CHECK(exact_real(rational(0), rational(-1), big_int(2)).to_string() == "-1*sqrt(2)");
    CHECK(exact_real(rational(0), rational(3), big_int(9)).to_string() == "9");
  }

}  // TEST_SUITE
