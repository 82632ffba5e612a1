// Candidate generation: necklaces by the FKM recursion pruned on run lengths, and their exact
// count.
//
// Method. The Fredricksen-Kessler-Maiorana algorithm (as written recursively by Ruskey,
// Savage and Wang, "Generating necklaces", J. Algorithms 13, 1992) builds prenecklaces
// a_1..a_t, each child copying a_{t-p} or raising it, and emits a necklace when p divides
// L. A valid candidate has both symbols, so its least rotation starts with 0 and ends with 1
// (a rotation starting inside a longer OFF run would be smaller): runs never wrap, a_1 = 0
// is fixed, and every run is checked when it closes. A prefix is abandoned as soon as it
// breaks a limit, which is monotone, so nothing valid is lost. The count uses Burnside's
// lemma instead, so that `--count` answers for L up to 64 without enumerating.
#include "beams/search/candidates.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <numeric>

#include "beams/error.hpp"
#include "beams/range.hpp"

namespace beams::search {

namespace {

std::uint64_t mask_of(int length) {
  return length >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << length) - 1;
}

std::uint64_t rotate_left(std::uint64_t bits, int length, int by) {
  if (by == 0) return bits;
  return ((bits << by) | (bits >> (length - by))) & mask_of(length);
}

/// The smallest k >= 1 with k * unit >= bound, and the largest k with k * unit <= bound.
int bits_at_least(const rational& bound, const rational& unit) {
  rational q = bound / unit;
  big_int k = floor(q);
  if (rational(k) < q) ++k;
  return k < 1 ? 1 : (k > max_length + 1 ? max_length + 1 : k.convert_to<int>());
}
int bits_at_most(const rational& bound, const rational& unit) {
  big_int k = floor(bound / unit);
  return k > max_length ? max_length : k.convert_to<int>();
}

/// The pruned FKM recursion. Position t (1-based) is the next symbol to write.
class necklace_walk {
 public:
  necklace_walk(int length, const run_limits& limits,
                const std::function<bool(std::uint64_t)>& visit)
      : n_(length), limits_(limits), visit_(visit) {}

  std::uint64_t run() {
    if (n_ < 2 || limits_.min_off > n_ - 1) return 0;
    a_[1] = 0;
    walk(2, 1, 0, 1, 0);
    return visited_;
  }

 private:
  int min_of(int level) const { return level ? limits_.min_on : limits_.min_off; }
  int max_of(int level) const { return level ? limits_.max_on : limits_.max_off; }

  /// The prefix a_1..a_{t-1} is a prenecklace with period p, ending in a run of `level`
  /// of `run` symbols; `bits` holds it MSB first.
  void walk(int t, int p, int level, int run, std::uint64_t bits) {
    if (stopped_) return;
    if (t > n_) {
      // A necklace when p divides n; the last run must be ON (a_n = 1 before a_1 = 0).
      if (n_ % p != 0 || level != 1 || run < limits_.min_on) return;
      ++visited_;
      if (!visit_(bits)) stopped_ = true;
      return;
    }
    const int copy = a_[t - p];
    try_symbol(t, p, copy, level, run, bits);
    if (copy == 0) try_symbol(t, t, 1, level, run, bits);
  }

  void try_symbol(int t, int p, int symbol, int level, int run, std::uint64_t bits) {
    int length;
    if (symbol == level) {
      length = run + 1;
      if (length > max_of(symbol)) return;
    } else {
      if (run < min_of(level)) return;
      length = 1;
    }
    // Can the n - t symbols left still close the code? An OFF run must reach its minimum and
    // be followed by an ON run of at least min_on; an ON run must reach min_on.
    const int left = n_ - t;
    if (symbol == 0) {
      if (std::max(0, limits_.min_off - length) + limits_.min_on > left) return;
    } else {
      if (limits_.min_on - length > left) return;
    }
    a_[t] = symbol;
    walk(t + 1, p, symbol, length, (bits << 1) | static_cast<std::uint64_t>(symbol));
  }

  int n_;
  run_limits limits_;
  const std::function<bool(std::uint64_t)>& visit_;
  std::array<int, max_length + 1> a_{};
  std::uint64_t visited_ = 0;
  bool stopped_ = false;
};

/// F(d): cyclic strings of length d with both symbols whose cyclic runs meet the limits,
/// as closed walks of length d in the run automaton. State (level, k): the current symbol
/// is the k-th of its run. (b, k) -> (b, k+1) when k < max_b; (b, k) -> (!b, 1) when
/// k >= min_b. A string with both symbols has exactly one closed walk from the state of its
/// first symbol; the constant strings have none (the position inside a run only grows).
unsigned __int128 cyclic_strings(int d, const run_limits& limits) {
  const int max_on = std::min(limits.max_on, d), max_off = std::min(limits.max_off, d);
  const int states = max_on + max_off;  // 0..max_off-1: OFF k = index+1; then ON
  auto level_of = [&](int s) { return s >= max_off ? 1 : 0; };
  auto position_of = [&](int s) { return s >= max_off ? s - max_off + 1 : s + 1; };
  auto state_of = [&](int level, int k) { return level ? max_off + k - 1 : k - 1; };
  unsigned __int128 total = 0;
  std::vector<unsigned __int128> now(states), next(states);
  for (int start = 0; start < states; ++start) {
    std::fill(now.begin(), now.end(), 0);
    now[start] = 1;
    for (int step = 0; step < d; ++step) {
      std::fill(next.begin(), next.end(), 0);
      for (int s = 0; s < states; ++s) {
        if (now[s] == 0) continue;
        const int level = level_of(s), k = position_of(s);
        if (k < (level ? max_on : max_off)) next[state_of(level, k + 1)] += now[s];
        if (k >= (level ? limits.min_on : limits.min_off)) next[state_of(1 - level, 1)] += now[s];
      }
      std::swap(now, next);
    }
    total += now[start];
  }
  return total;
}

int euler_phi(int n) {
  int result = n;
  for (int p = 2; p * p <= n; ++p) {
    if (n % p != 0) continue;
    while (n % p == 0) n /= p;
    result -= result / p;
  }
  if (n > 1) result -= result / n;
  return result;
}

}  // namespace

std::string to_string(const us_range& range) {
  return fmt::format("{}:{}", range.min ? to_decimal(*range.min) : "",
                     range.max ? to_decimal(*range.max) : "");
}

us_range parse_us_range(std::string_view text, std::string_view what) {
  const range_ends ends =
      split_range(text, what, "MIN:MAX in microseconds (either end may be empty)");
  us_range range;
  auto end = [&](std::string_view part) -> std::optional<rational> {
    if (part.empty()) return std::nullopt;
    rational value = parse_rational(part, what);
    if (value < 0)
      throw input_error(fmt::format("invalid {} '{}': durations are >= 0", what, text));
    return value;
  };
  range.min = end(ends.from);
  range.max = end(ends.to);
  if (range.min && range.max && *range.min > *range.max)
    throw input_error(
        fmt::format("contradictory {} '{}': the minimum is above the maximum", what, text));
  return range;
}

std::optional<int> parse_max_zero_run(std::string_view text) {
  if (text == "none") return std::nullopt;
  int value = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size() || value < 1)
    throw input_error(fmt::format("invalid {} '{}': expected a number of bits >= 1, or none",
                                  param("max_zero_run"), text));
  return value;
}

symbol_ticks to_ticks(const receiver_limits& limits) {
  if (limits.tick_us <= 0)
    throw input_error(
        fmt::format("invalid {} '{}': must be > 0", param("tick_us"), to_string(limits.tick_us)));
  auto whole = [&](const rational& us, std::string_view what) {
    if (us <= 0) throw input_error(fmt::format("invalid {} '{}': must be > 0", what, to_decimal(us)));
    rational q = us / limits.tick_us;
    if (denominator(q) != 1)
      throw input_error(fmt::format("invalid {} '{}': not a whole number of {} us ticks ({} ticks)",
                                    what, to_decimal(us), to_decimal(limits.tick_us),
                                    to_string(q)));
    if (q > max_symbol_ticks)
      throw input_error(fmt::format("invalid {} '{}': {} ticks, at most {}", what, to_decimal(us),
                                    to_string(q), max_symbol_ticks));
    return static_cast<ticks>(numerator(q));
  };
  return {whole(limits.t1_us, param("t1_us")), whole(limits.t0_us, param("t0_us"))};
}

run_limits to_run_limits(const receiver_limits& limits) {
  if (limits.t1_us <= 0 || limits.t0_us <= 0)
    throw input_error(fmt::format("invalid symbol durations: {} and {} must be > 0", param("t1_us"),
                                  param("t0_us")));
  run_limits runs;
  if (limits.burst_us.min) runs.min_on = bits_at_least(*limits.burst_us.min, limits.t1_us);
  if (limits.burst_us.max) runs.max_on = bits_at_most(*limits.burst_us.max, limits.t1_us);
  if (limits.gap_us.min) runs.min_off = bits_at_least(*limits.gap_us.min, limits.t0_us);
  if (limits.gap_us.max) runs.max_off = bits_at_most(*limits.gap_us.max, limits.t0_us);
  if (limits.max_zero_run) runs.max_off = std::min(runs.max_off, *limits.max_zero_run);
  if (runs.min_on > runs.max_on || runs.min_on > max_length)
    throw input_error(fmt::format("impossible limits: no ON run of whole {} us bits fits {} {}",
                                  to_decimal(limits.t1_us), param("burst_us"),
                                  to_string(limits.burst_us)));
  if (runs.min_off > runs.max_off || runs.min_off > max_length)
    throw input_error(fmt::format(
        "impossible limits: no OFF run of whole {} us bits fits {} {} with {} {}",
        to_decimal(limits.t0_us), param("gap_us"), to_string(limits.gap_us), param("max_zero_run"),
        limits.max_zero_run ? std::to_string(*limits.max_zero_run) : "none"));
  return runs;
}

std::string to_bits(std::uint64_t bits, int length) {
  std::string text(static_cast<std::size_t>(length), '0');
  for (int k = 0; k < length; ++k)
    if ((bits >> (length - 1 - k)) & 1) text[static_cast<std::size_t>(k)] = '1';
  return text;
}

std::uint64_t from_bits(std::string_view text) {
  if (text.empty() || text.size() > static_cast<std::size_t>(max_length) ||
      text.find_first_not_of("01") != std::string_view::npos)
    throw input_error(
        fmt::format("invalid code '{}': expected 1..{} symbols 0 or 1", text, max_length));
  std::uint64_t bits = 0;
  for (char c : text) bits = (bits << 1) | (c == '1' ? 1u : 0u);
  return bits;
}

std::uint64_t canonical_rotation(std::uint64_t bits, int length) {
  std::uint64_t best = bits;
  for (int r = 1; r < length; ++r) best = std::min(best, rotate_left(bits, length, r));
  return best;
}

bool meets_limits(std::uint64_t bits, int length, const run_limits& limits) {
  const std::uint64_t mask = mask_of(length);
  bits &= mask;
  if (bits == 0 || bits == mask) return false;
  const std::uint64_t c = canonical_rotation(bits, length);  // starts with 0, ends with 1
  int level = 0, run = 0;
  for (int k = length - 1; k >= -1; --k) {
    const int symbol = k >= 0 ? static_cast<int>((c >> k) & 1) : 0;  // k = -1: wraps to a 0
    if (k >= 0 && symbol == level) {
      ++run;
      continue;
    }
    const int lo = level ? limits.min_on : limits.min_off,
              hi = level ? limits.max_on : limits.max_off;
    if (run < lo || run > hi) return false;
    level = symbol;
    run = 1;
  }
  return true;
}

int weight(std::uint64_t bits) {
  return std::popcount(bits);
}

int checked_length(long long length, std::string_view what) {
  if (length < 1 || length > max_length)
    throw input_error(
        fmt::format("invalid {} '{}': code lengths are 1..{} bits (a candidate is one 64-bit word)",
                    what, length, max_length));
  return static_cast<int>(length);
}

std::uint64_t for_each_candidate(int length, const run_limits& limits,
                                 const std::function<bool(std::uint64_t)>& visit) {
  return necklace_walk(checked_length(length, param("length")), limits, visit).run();
}

std::vector<std::uint64_t> list_candidates(int length, const run_limits& limits) {
  std::vector<std::uint64_t> out;
  out.reserve(static_cast<std::size_t>(
      std::min<std::uint64_t>(count_candidates(length, limits), 1u << 24)));
  for_each_candidate(length, limits, [&](std::uint64_t bits) {
    out.push_back(bits);
    return true;
  });
  return out;
}

std::uint64_t count_candidates(int length, const run_limits& limits) {
  const int n = checked_length(length, param("length"));
  // cyclic_strings(d) <= 2^d <= 2^64 and euler_phi(n / d) <= 64, summed over <= 64 divisors:
  // below 2^77, so unsigned 128 bits never wrap; the necklace count itself is < 2^64.
  unsigned __int128 sum = 0;
  for (int d = 1; d <= n; ++d)
    if (n % d == 0)
      sum += static_cast<unsigned __int128>(euler_phi(n / d)) * cyclic_strings(d, limits);
  return static_cast<std::uint64_t>(sum / static_cast<unsigned>(n));
}

}  // namespace beams::search
