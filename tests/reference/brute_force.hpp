// An independent reference for the tests: exact phase statistics by dense sampling on a grid.
//
// It shares no code with the engine (no runs, no gaps, no cuts, no shift enumeration). The
// code is expanded into one ON/OFF flag per tick; with W = p/q every tick is split into q
// cells, so W is p cells and both window ends cross a cell boundary exactly when tau does.
// Inside one open cell (k, k+1) the window start and end therefore stay in fixed cells, so
// er and ef are affine in tau and the detection indicator is constant: every integrand used
// here (1, er, ef, er^2, ef^2, er*ef) is a polynomial of degree <= 2 on the cell. Milne's
// open Newton-Cotes rule  int_0^1 f = (2 f(1/4) - f(1/2) + 2 f(3/4)) / 3  is exact for degree
// <= 3, so sampling er and ef at the three quarter points of every cell integrates them
// exactly: the reference is a brute-force phase simulation that happens to be exact.
// All samples are integers in quarter cells; only the final ratios are rationals.
#pragma once

#include <boost/multiprecision/cpp_int.hpp>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace beams_test::reference {

using rational = boost::multiprecision::cpp_rational;
using integer = boost::multiprecision::cpp_int;

/// One flag per tick over one period: true while the carrier is ON.
inline std::vector<bool> ticks_of(const std::string& bits, long t1, long t0) {
  std::vector<bool> flags;
  for (char b : bits) flags.insert(flags.end(), b == '1' ? t1 : t0, b == '1');
  return flags;
}

/// Lengths (ticks) of the maximal cyclic OFF stretches of a tick pattern, in any order.
inline std::vector<long> gap_lengths(const std::vector<bool>& on) {
  const long n = static_cast<long>(on.size());
  long first_on = -1;
  for (long t = 0; t < n; ++t)
    if (on[t]) {
      first_on = t;
      break;
    }
  std::vector<long> gaps;
  if (first_on < 0) return gaps;
  long current = 0;
  for (long k = 1; k <= n; ++k) {  // walk one full period starting just after an ON tick
    bool is_on = on[(first_on + k) % n];
    if (!is_on) {
      ++current;
    } else if (current > 0) {
      gaps.push_back(current);
      current = 0;
    }
  }
  return gaps;
}

/// The statistics of (er, ef) given detection, in ticks; kinds' weights given detection.
struct statistics {
  rational p_detect;
  rational mean_entering, mean_leaving, mean_error;
  rational var_entering, var_leaving, covariance, var_error;
  rational weight_atom, weight_entering, weight_leaving, weight_slanted;
  bool detected = false;
};

/// Exact phase statistics of the window [tau, tau + W] for tau uniform on one period.
/// REQUIRES: W > 0, at least one ON tick.
inline statistics analyze(const std::vector<bool>& on, const rational& window) {
  if (window <= 0) throw std::invalid_argument("reference: W must be > 0");
  const long period = static_cast<long>(on.size());
  const long scale = static_cast<long>(denominator(window));  // cells per tick
  const long w_cells = static_cast<long>(numerator(window));  // W in cells
  const long cells = period * scale;                          // cells per period
  // Cell j is ON when its tick is; tabulate far enough for every window end.
  const long span = cells + w_cells + 2;
  std::vector<char> cell_on(static_cast<std::size_t>(span));
  for (long j = 0; j < span; ++j) cell_on[j] = on[(j / scale) % period];
  // next_on[j]: smallest ON cell >= j (or span); prev_on[j]: largest ON cell <= j (or -1).
  std::vector<long> next_on(static_cast<std::size_t>(span + 1), span),
      prev_on(static_cast<std::size_t>(span), -1);
  for (long j = span - 1; j >= 0; --j) next_on[j] = cell_on[j] ? j : next_on[j + 1];
  for (long j = 0; j < span; ++j) prev_on[j] = cell_on[j] ? j : (j > 0 ? prev_on[j - 1] : -1);

  // Milne sums (times 3) of quarter-cell integers; each detected cell has measure 1.
  std::int64_t detected_cells = 0, atom = 0, entering = 0, leaving = 0, slanted = 0;
  integer sum_er = 0, sum_ef = 0, sum_er2 = 0, sum_ef2 = 0, sum_cross = 0;
  const std::int64_t milne[3] = {2, -1, 2};
  for (long k = 0; k < cells; ++k) {
    const long end_cell = k + w_cells;  // tau + W lies inside cell end_cell
    const bool start_on = cell_on[k], end_on = cell_on[end_cell];
    if (!start_on && next_on[k + 1] > end_cell) continue;  // no ON time inside the window
    ++detected_cells;
    if (start_on && end_on)
      ++atom;
    else if (end_on)
      ++entering;
    else if (start_on)
      ++leaving;
    else
      ++slanted;
    std::int64_t s_er = 0, s_ef = 0, s_er2 = 0, s_ef2 = 0, s_cross = 0;
    for (int m = 1; m <= 3; ++m) {
      const std::int64_t tau4 = 4 * std::int64_t(k) + m;  // 4 * tau, in quarter cells
      // er: first ON instant at or after tau; ef: last ON instant at or before tau + W.
      const std::int64_t er4 = start_on ? 0 : 4 * std::int64_t(next_on[k + 1]) - tau4;
      const std::int64_t ef4 = end_on ? 0
                                      : 4 * (std::int64_t(prev_on[end_cell - 1]) + 1) -
                                            (tau4 + 4 * std::int64_t(w_cells));
      const std::int64_t w = milne[m - 1];
      s_er += w * er4;
      s_ef += w * ef4;
      s_er2 += w * er4 * er4;
      s_ef2 += w * ef4 * ef4;
      s_cross += w * er4 * ef4;
    }
    sum_er += s_er;
    sum_ef += s_ef;
    sum_er2 += s_er2;
    sum_ef2 += s_ef2;
    sum_cross += s_cross;
  }
  statistics out;
  out.p_detect = rational(detected_cells, cells);
  if (detected_cells == 0) return out;
  out.detected = true;
  // A Milne sum S of quarter-cell values g4 gives  integral of g (ticks) = S / (3 * 4 * scale).
  const integer n = detected_cells;
  const integer unit1 = 3 * 4 * integer(scale), unit2 = 3 * 16 * integer(scale) * scale;
  const rational e_er(sum_er, unit1 * n), e_ef(sum_ef, unit1 * n);
  const rational e_er2(sum_er2, unit2 * n), e_ef2(sum_ef2, unit2 * n),
      e_cross(sum_cross, unit2 * n);
  out.mean_entering = e_er;
  out.mean_leaving = e_ef;
  out.mean_error = (e_er + e_ef) / 2;
  out.var_entering = e_er2 - e_er * e_er;
  out.var_leaving = e_ef2 - e_ef * e_ef;
  out.covariance = e_cross - e_er * e_ef;
  const rational e2 = (e_er2 + e_ef2 + 2 * e_cross) / 4;  // E[e^2]
  out.var_error = e2 - out.mean_error * out.mean_error;
  out.weight_atom = rational(atom, detected_cells);
  out.weight_entering = rational(entering, detected_cells);
  out.weight_leaving = rational(leaving, detected_cells);
  out.weight_slanted = rational(slanted, detected_cells);
  return out;
}

}  // namespace beams_test::reference
