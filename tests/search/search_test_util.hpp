// Helpers shared by the search tests: running the executable, independent brute force.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "beams/search/candidates.hpp"
#include "beams/search/search.hpp"
#include "cli_runner.hpp"

namespace beams::search::testing {

using cli_result = beams::testing::cli_outcome;
using beams::testing::run_cli;

/// Small symbols with t1 != t0 (3 and 2 ticks), runs of two zeros allowed and no duration
/// limits: few, short candidates with varied gaps, for brute-force comparisons.
inline search_settings small_symbol_settings() {
  search_settings s;
  s.limits.t1_us = rational(3, 10);
  s.limits.t0_us = rational(1, 5);
  s.limits.tick_us = rational(1, 10);
  s.limits.burst_us = {};
  s.limits.gap_us = {};
  s.limits.max_zero_run = 2;
  return s;
}

/// Calls visit(pick) for every k-subset of {0, ..., n-1}, pick ascending, in lexicographic
/// order: the brute force's enumeration of families.
inline void for_each_subset(std::size_t n, std::size_t k,
                            const std::function<void(const std::vector<std::size_t>&)>& visit) {
  if (k > n) return;
  std::vector<std::size_t> pick(k);
  std::function<void(std::size_t, std::size_t)> choose = [&](std::size_t depth, std::size_t from) {
    if (depth == k) return visit(pick);
    for (std::size_t i = from; i + (k - depth) <= n; ++i) {
      pick[depth] = i;
      choose(depth + 1, i + 1);
    }
  };
  choose(0, 0);
}

/// Whether some `need` of the vertices 0..n-1 are pairwise joined (joined(a, b) asked with
/// a < b): brute force, every extension tried in order, nothing pruned.
inline bool has_clique(std::size_t n, std::size_t need,
                       const std::function<bool(std::size_t, std::size_t)>& joined) {
  std::vector<std::size_t> taken;
  std::function<bool(std::size_t)> extend = [&](std::size_t from) {
    if (taken.size() == need) return true;
    for (std::size_t v = from; v < n; ++v) {
      if (!std::all_of(taken.begin(), taken.end(), [&](std::size_t t) { return joined(t, v); }))
        continue;
      taken.push_back(v);
      if (extend(v + 1)) return true;
      taken.pop_back();
    }
    return false;
  };
  return extend(0);
}

/// Minimum Hamming distance between a and any rotation of b, on strings (independent of
/// the library's bit tricks).
inline int string_distance(const std::string& a, const std::string& b) {
  int best = static_cast<int>(a.size());
  for (std::size_t r = 0; r < b.size(); ++r) {
    const std::string rotated = b.substr(r) + b.substr(0, r);
    int d = 0;
    for (std::size_t k = 0; k < a.size(); ++k) d += a[k] != rotated[k];
    best = std::min(best, d);
  }
  return best;
}

/// Cyclic runs of a 0/1 string as (symbol, length), starting after a run boundary. Written
/// on strings, independently of the library's bit tricks. Empty for a constant string.
inline std::vector<std::pair<char, int>> cyclic_runs(const std::string& s) {
  std::vector<std::pair<char, int>> runs;
  const std::size_t n = s.size();
  std::size_t start = 0;
  while (start < n && s[start] == s[(start + n - 1) % n]) ++start;
  if (start == n) return runs;
  for (std::size_t k = 0; k < n; ++k) {
    const char c = s[(start + k) % n];
    if (!runs.empty() && runs.back().first == c)
      ++runs.back().second;
    else
      runs.push_back({c, 1});
  }
  return runs;
}

inline bool brute_meets(const std::string& s, const run_limits& limits) {
  const auto runs = cyclic_runs(s);
  if (runs.empty()) return false;
  for (auto [c, len] : runs) {
    if (c == '1' && (len < limits.min_on || len > limits.max_on)) return false;
    if (c == '0' && (len < limits.min_off || len > limits.max_off)) return false;
  }
  return true;
}

/// Every necklace of `length` bits meeting `limits`, by filtering all 2^L strings: the
/// string is kept when it is the least of its rotations (as text).
inline std::vector<std::string> brute_candidates(int length, const run_limits& limits) {
  std::vector<std::string> out;
  for (unsigned long long x = 0; x < (1ull << length); ++x) {
    std::string s;
    for (int k = length - 1; k >= 0; --k) s += ((x >> k) & 1) ? '1' : '0';
    if (!brute_meets(s, limits)) continue;
    bool least = true;
    for (int r = 1; r < length && least; ++r)
      if (s.substr(static_cast<std::size_t>(r)) + s.substr(0, static_cast<std::size_t>(r)) < s)
        least = false;
    if (least) out.push_back(s);
  }
  return out;
}

}  // namespace beams::search::testing
