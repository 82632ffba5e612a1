// A consumer of the installed package: checks the report's Theorem 1 bound and DESIGN.md's
// period average through the public headers of beams::beams and beams::search.
#include <cstdio>

#include "beams/analysis.hpp"
#include "beams/code.hpp"
#include "beams/exact_real.hpp"
#include "beams/rational.hpp"
#include "beams/search/scoring.hpp"

namespace {

int failures = 0;

void expect_equal(const char* what, const beams::rational& got, const beams::rational& expected) {
  if (got != expected) {
    std::printf("FAIL %s: got %s, expected %s\n", what, got.str().c_str(), expected.str().c_str());
    ++failures;
  } else {
    std::printf("ok   %s = %s\n", what, got.str().c_str());
  }
}

}  // namespace

int main() {
  // The report's C_2 = 1^2 0 1^8 0 (Nc = 5) with 308-tick bits: two isolated one-bit gaps,
  // so p0 = 2/12 and phi0 = 308 ticks. Theorem 1: sigma^2 <= p0 * phi0^2 / 6.
  const beams::ticks bit = 308;
  const beams::code c2 = beams::code::paper(2, 5, bit, bit);
  const beams::rational p0(2, 12);
  const beams::rational phi0(bit);
  const beams::rational theorem1 = p0 * phi0 * phi0 / 6;

  const beams::window_analysis at_gap = beams::analyze_window(c2, beams::rational(bit));
  expect_equal("analyze_window(C_2, W = phi0).bound", at_gap.bound, theorem1);
  expect_equal("variance_bound(C_2)", beams::variance_bound(c2), theorem1);
  if (!(at_gap.moments.var_error <= theorem1)) {
    std::printf("FAIL variance %s above the bound\n", at_gap.moments.var_error.str().c_str());
    ++failures;
  }

  // beams::search: the mean over one period of W is sum(g^3)/(6P) - (sum(g^2))^2 / (8 P^2)
  // (DESIGN.md fact 5), here with one-tick bits: gaps {1, 1}, P = 12.
  const beams::code_score s = beams::search::score(0b110111111110, 12, {1, 1}, std::nullopt);
  if (!(s.worst == beams::exact_real(beams::rational(2, 72)))) {
    std::printf("FAIL score(C_2).worst %s is not the bound 1/36\n", s.worst.to_string().c_str());
    ++failures;
  }
  expect_equal("score(C_2).mean", s.mean, beams::rational(2, 72) - beams::rational(4, 8 * 144));

  std::printf("%s\n", failures == 0 ? "consumer: all checks passed" : "consumer: FAILED");
  return failures == 0 ? 0 : 1;
}
