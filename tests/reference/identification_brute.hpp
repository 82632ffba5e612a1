// An independent reference for identification: tick strings, sampled phases, substring scans.
//
// It shares nothing with the engine (no runs, no burst/gap sequences, no match lengths, no
// cuts). Every code of the family is unrolled into a character string, `r` characters per
// tick. A window is the substring of the observed code's string between two character
// positions; stripping its leading and trailing '0's leaves what the receiver sees. A code j
// is consistent with it when, at some place where j's string turns from '1' to '0', walking
// j's string forward reproduces the seen string run by run: the first '1' stretch of j
// (counted backwards) at least as long as the first seen one minus the tolerance, every '0'
// stretch and inner '1' stretch within the tolerance, the last '1' stretch at least as long
// minus the tolerance. With tolerance 0 that is plain substring search (`std::string::find`),
// which `consistent` cross-checks. With W = p/q and integer tolerances every verdict and
// every window end is constant on the open cells (k/q, (k+1)/q) of the phase, so sampling
// each cell's midpoint (r = 2q characters per tick) gives P_id exactly, and Milne's rule on
// each cell (as in brute_force.hpp) gives the moments exactly.
#pragma once

#include <boost/multiprecision/cpp_int.hpp>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace beams_test::reference {

using id_rational = boost::multiprecision::cpp_rational;
using id_integer = boost::multiprecision::cpp_int;

/// One character per tick/r: '1' while the carrier is ON, over one period.
inline std::string unrolled(const std::string& bits, long t1, long t0, long r) {
  std::string out;
  for (char b : bits) out.append(static_cast<std::size_t>((b == '1' ? t1 : t0) * r), b);
  return out;
}

/// Lengths of the alternating stretches of `seen` (which starts and ends with '1').
inline std::vector<long> stretches(const std::string& seen) {
  std::vector<long> out;
  for (std::size_t k = 0; k < seen.size();) {
    std::size_t e = k;
    while (e < seen.size() && seen[e] == seen[k]) ++e;
    out.push_back(static_cast<long>(e - k));
    k = e;
  }
  return out;
}

/// Whether code `j` (its unrolled period string) is consistent with the seen string, with a
/// tolerance in characters. REQUIRES: seen starts and ends with '1'.
inline bool consistent(const std::string& j, const std::string& seen, long tolerance) {
  const std::vector<long> s = stretches(seen);
  const long period = static_cast<long>(j.size());
  if (j.find('0') == std::string::npos) return s.size() == 1;
  std::string text;
  const long copies = static_cast<long>(seen.size()) / period + 4 +
                      (tolerance * static_cast<long>(s.size())) / period;
  for (long c = 0; c < copies; ++c) text += j;
  bool found = false;
  for (long z = period; z < 2 * period && !found; ++z) {
    if (!(text[z - 1] == '1' && text[z] == '0')) continue;
    long back = 0;
    for (long p = z - 1; p >= 0 && text[p] == '1'; --p) ++back;
    if (back < s[0] - tolerance) continue;
    if (s.size() == 1) {
      found = true;
      break;
    }
    long at = z;
    bool ok = true;
    for (std::size_t t = 1; t < s.size() && ok; ++t) {
      const char want = t % 2 == 1 ? '0' : '1';
      long count = 0;
      while (at < static_cast<long>(text.size()) && text[at] == want) ++count, ++at;
      if (at >= static_cast<long>(text.size())) throw std::logic_error("reference: text too short");
      if (t + 1 == s.size())
        ok = count >= s[t] - tolerance;
      else
        ok = count - s[t] <= tolerance && s[t] - count <= tolerance;
    }
    found = ok;
  }
  if (tolerance == 0) {
    // Plain substring search must agree: the seen string inside j, bordered by the stretches.
    const bool substring = text.find(seen) != std::string::npos;
    if (substring != found) throw std::logic_error("reference: scan and find disagree");
  }
  return found;
}

/// What the window [start, start + width) (characters) of code string `on` shows.
inline std::string seen_string(const std::string& on, long start, long width) {
  std::string window;
  const long period = static_cast<long>(on.size());
  for (long c = 0; c < width; ++c) window += on[static_cast<std::size_t>((start + c) % period)];
  const auto first = window.find('1');
  if (first == std::string::npos) return "";
  const auto last = window.rfind('1');
  return window.substr(first, last - first + 1);
}

/// Identification verdict of code i for the seen string within the family (strings).
inline bool identifies(const std::vector<std::string>& family, std::size_t i,
                       const std::string& seen, long tolerance) {
  if (seen.empty() || seen.find('0') == std::string::npos) return false;  // no gap seen
  for (std::size_t j = 0; j < family.size(); ++j)
    if (consistent(family[j], seen, tolerance) != (j == i)) return false;
  return true;
}

/// A family given as bit strings with common symbol durations (ticks).
struct id_family {
  std::vector<std::string> bits;
  long t1 = 1, t0 = 1;
};

struct id_statistics {
  id_rational p_identify, mean_error, var_error;
  bool identified = false;
};

/// Exact P_id, bias and variance given identification of code i at window W (ticks),
/// tolerance in whole ticks. REQUIRES: W > 0.
inline id_statistics analyze_identification(const id_family& f, std::size_t i,
                                            const id_rational& window, long tolerance) {
  if (window <= 0) throw std::invalid_argument("reference: W must be > 0");
  const long q = static_cast<long>(denominator(window)), p = static_cast<long>(numerator(window));
  const long r = 2 * q;  // characters per tick: cell midpoints fall on character boundaries
  std::vector<std::string> strings;
  for (const std::string& b : f.bits) strings.push_back(unrolled(b, f.t1, f.t0, r));
  const std::string& on = strings[i];
  const long period_chars = static_cast<long>(on.size());
  const long cells = period_chars / 2;  // one cell = 1/q tick = 2 characters
  // Cell-level ON flags and nearest ON cells, far enough for every window end.
  const long span = cells + p + 2;
  std::vector<char> cell_on(static_cast<std::size_t>(span));
  for (long c = 0; c < span; ++c)
    cell_on[c] = on[static_cast<std::size_t>((2 * c) % period_chars)] == '1';
  std::vector<long> next_on(static_cast<std::size_t>(span + 1), span),
      prev_on(static_cast<std::size_t>(span), -1);
  for (long c = span - 1; c >= 0; --c) next_on[c] = cell_on[c] ? c : next_on[c + 1];
  for (long c = 0; c < span; ++c) prev_on[c] = cell_on[c] ? c : (c > 0 ? prev_on[c - 1] : -1);
  std::int64_t kept = 0;
  id_integer sum_e = 0, sum_e2 = 0;
  const std::int64_t milne[3] = {2, -1, 2};
  for (long k = 0; k < cells; ++k) {
    const std::string seen = seen_string(on, 2 * k + 1, 2 * p);
    if (!identifies(strings, i, seen, tolerance * r)) continue;
    ++kept;
    const long end_cell = k + p;
    const bool start_on = cell_on[k], end_on = cell_on[end_cell];
    std::int64_t s_e = 0, s_e2 = 0;
    for (int m = 1; m <= 3; ++m) {
      const std::int64_t tau4 = 4 * std::int64_t(k) + m;
      const std::int64_t er4 = start_on ? 0 : 4 * std::int64_t(next_on[k + 1]) - tau4;
      const std::int64_t ef4 =
          end_on ? 0 : 4 * (std::int64_t(prev_on[end_cell - 1]) + 1) - (tau4 + 4 * std::int64_t(p));
      const std::int64_t e8 = er4 + ef4;  // 8 e in cells
      s_e += milne[m - 1] * e8;
      s_e2 += milne[m - 1] * e8 * e8;
    }
    sum_e += s_e;
    sum_e2 += s_e2;
  }
  id_statistics out;
  out.p_identify = id_rational(kept, cells);
  if (kept == 0) return out;
  out.identified = true;
  // Milne sums of 8e (cells): integral of e in ticks = S / (3 * 8 * q) per unit cell.
  const id_integer n = kept;
  const id_rational mean(sum_e, 3 * 8 * id_integer(q) * n);
  const id_rational second(sum_e2, 3 * 64 * id_integer(q) * q * n);
  out.mean_error = mean;
  out.var_error = second - mean * mean;
  return out;
}

/// The verdict at one sampled phase: window start at character `start` (r per tick), width
/// `width` characters; tolerance in whole ticks.
inline bool identifies_at(const id_family& f, std::size_t i, long r, long start, long width,
                          long tolerance) {
  std::vector<std::string> strings;
  for (const std::string& b : f.bits) strings.push_back(unrolled(b, f.t1, f.t0, r));
  return identifies(strings, i, seen_string(strings[i], start, width), tolerance * r);
}

}  // namespace beams_test::reference
