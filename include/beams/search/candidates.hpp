// Candidate codes: binary necklaces of one length under the receiver's run-length limits.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "beams/code.hpp"
#include "beams/range.hpp"
#include "beams/rational.hpp"

namespace beams::search {

/// Longest code the search handles: a candidate is held in one 64-bit word.
inline constexpr int max_length = 64;

/// A closed range of durations in microseconds; a missing end is no limit.
struct us_range {
  std::optional<rational> min, max;
};

/// The receiver limits and symbol timing in physical units (docs/design.md section 1). The
/// defaults are BeAMS: 30.8 us bits, 0.1 us ticks, bursts 22..500 us, gaps >= 26 us, no `00`.
struct receiver_limits {
  rational t1_us{154, 5};
  rational t0_us{154, 5};
  rational tick_us{1, 10};
  us_range burst_us{rational(22), rational(500)};
  us_range gap_us{rational(26), std::nullopt};
  std::optional<int> max_zero_run = 1;  ///< in bits; nullopt: no limit
};

/// Parses "A:B", "A:", ":B" or ":" (microseconds, decimals or p/q) for option `what`.
/// Throws input_error on malformed text, a negative end, or A > B (quoting the text).
us_range parse_us_range(std::string_view text, std::string_view what);

/// The range as its option takes it back: "A:B" with each end as to_decimal(), a missing end
/// empty (the inverse of parse_us_range).
std::string to_string(const us_range& range);
using beams::to_decimal;
using beams::to_string;

/// Parses --max-zero-run: a positive integer, or "none" for no limit.
std::optional<int> parse_max_zero_run(std::string_view text);

/// Symbol durations in ticks.
struct symbol_ticks {
  ticks t1 = 1, t0 = 1;
};

/// t1_us / tick_us and t0_us / tick_us. Throws input_error unless both are whole numbers of
/// ticks in 1..max_symbol_ticks (e.g. 30.8 us with a 0.1 us tick is 308 ticks).
symbol_ticks to_ticks(const receiver_limits& limits);

/// The same limits in bits: every ON run lasts min_on..max_on bits, every OFF run
/// min_off..max_off bits. A lifted upper limit is max_length.
struct run_limits {
  int min_on = 1, max_on = max_length, min_off = 1, max_off = max_length;
  friend bool operator==(const run_limits&, const run_limits&) = default;
};

/// Converts the physical limits: an ON run of k bits lasts k * t1_us, an OFF run k * t0_us.
/// Throws input_error when no run length fits a limit ("impossible limits"), naming it.
run_limits to_run_limits(const receiver_limits& limits);

/// A candidate is the lexicographically least rotation of its necklace (with 0 < 1), held
/// MSB first: bit length-1 is the first symbol. With at least one 0 and one 1 it starts
/// with its longest OFF run and ends with a 1, so no run wraps around the end.
std::string to_bits(std::uint64_t bits, int length);
/// Parses a bit string of 1..max_length symbols (input_error otherwise).
std::uint64_t from_bits(std::string_view text);

/// The least rotation of `bits` (length bits), e.g. 110 -> 011.
std::uint64_t canonical_rotation(std::uint64_t bits, int length);
/// Whether every cyclic run of `bits` meets `limits` and both symbols occur.
bool meets_limits(std::uint64_t bits, int length, const run_limits& limits);
/// Number of ones.
int weight(std::uint64_t bits);

/// Validates a code length given by the user (option `what`): 1..max_length, else
/// input_error (beyond 64 bits a candidate does not fit the search's word).
int checked_length(long long length, std::string_view what);

/// Visits every candidate of `length` bits, in increasing lexicographic order, by the
/// Fredricksen-Kessler-Maiorana necklace recursion pruned on run lengths: a prefix is
/// abandoned as soon as a finished run, or the run being written, breaks a limit, or the
/// bits left cannot close the code legally. Never looks at the 2^L strings. Periodic
/// necklaces such as (01)^k are included: they are distinct necklaces, hence valid codes.
/// `visit` returns false to stop. Returns the number of candidates visited.
/// REQUIRES: 1 <= length <= max_length.
std::uint64_t for_each_candidate(int length, const run_limits& limits,
                                 const std::function<bool(std::uint64_t)>& visit);

/// All candidates of `length` bits in lexicographic order.
std::vector<std::uint64_t> list_candidates(int length, const run_limits& limits);

/// The exact number of candidates of `length` bits, without enumerating them: Burnside's
/// lemma over the rotations, (1/L) sum_{d | L} phi(L/d) F(d), where F(d) counts the cyclic
/// strings of length d meeting the limits as closed walks of length d in the run automaton
/// (states: level and position inside the run). REQUIRES: 1 <= length <= max_length.
std::uint64_t count_candidates(int length, const run_limits& limits);

}  // namespace beams::search
