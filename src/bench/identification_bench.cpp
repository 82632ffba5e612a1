// Identification benchmark: pairwise W_id(i | {i, j}) over all pairs of the L = 24 candidates,
// against the tick-string brute force of the tests (tests/reference/identification_brute.hpp).
#include <fmt/format.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "beams/code.hpp"
#include "beams/identification.hpp"
#include "beams/search/candidates.hpp"
#include "bench/bench.hpp"
#include "reference/identification_brute.hpp"

namespace beams::bench {

namespace {

/// The brute-force W_id(i | {i, j}): the least integer W (W_id is an integer for integer
/// durations) whose tick-string P_id is 1, trying W = 1, 2, ... up to `cap`.
std::optional<long> brute_pairwise(const std::string& i, const std::string& j, long cap) {
  beams_test::reference::id_family pair{{i, j}, 1, 1};
  for (long w = 1; w <= cap; ++w)
    if (beams_test::reference::analyze_identification(pair, 0, w, 0).p_identify == 1) return w;
  return std::nullopt;
}

}  // namespace

section identification_bench() {
  const int length = 24;
  const auto candidates = search::list_candidates(length, search::run_limits{1, 16, 1, 1});
  std::vector<code> codes;
  std::vector<std::string> bits;
  for (std::uint64_t c : candidates) {
    bits.push_back(search::to_bits(c, length));
    codes.push_back(code::from_bits(bits.back()));
  }
  const std::size_t n = codes.size();
  std::uint64_t never = 0;
  ticks largest = 0;
  const double exact_seconds = median_seconds(
      [&] {
        never = 0;
        largest = 0;
        for (std::size_t a = 0; a < n; ++a)
          for (std::size_t b = 0; b < n; ++b) {
            if (a == b) continue;
            auto w = pairwise_identification_window(codes[a], codes[b]);
            if (w)
              largest = std::max(largest, *w);
            else
              ++never;
          }
        keep(largest);
      },
      3);
  const double pairs = static_cast<double>(n) * static_cast<double>(n - 1);
  // The search's question, W_id(i | {i, j}) <= W_lo, at W_lo = 11 bits (the report family's
  // W_id): the bounded test on profiles built once (as the search prepares them), its
  // verdicts checked against the exact W_id on every pair.
  const ticks w_lo = 11;
  std::vector<burst_profile> profiles;
  for (const code& c : codes) profiles.emplace_back(c);
  std::uint64_t within = 0;
  const double bounded_seconds = median_seconds(
      [&] {
        within = 0;
        for (std::size_t a = 0; a < n; ++a)
          for (std::size_t b = 0; b < n; ++b)
            if (a != b && identified_within(profiles[a], profiles[b], w_lo)) ++within;
        keep(within);
      },
      3);
  std::uint64_t verdicts_differ = 0;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) {
      if (a == b) continue;
      const auto w = pairwise_identification_window(codes[a], codes[b]);
      const bool exact = w && *w <= w_lo;
      if (exact != identified_within(profiles[a], profiles[b], w_lo)) ++verdicts_differ;
    }
  // The brute force on a deterministic sample of pairs (it is far slower), checked equal.
  const std::size_t sample = 60;
  std::vector<std::pair<std::size_t, std::size_t>> chosen;
  std::uint64_t state = 12345;
  for (std::size_t k = 0; k < sample; ++k) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const std::size_t a = (state >> 33) % n;
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    std::size_t b = (state >> 33) % n;
    if (b == a) b = (b + 1) % n;
    chosen.emplace_back(a, b);
  }
  std::size_t disagreements = 0;
  const double brute_seconds = median_seconds(
      [&] {
        disagreements = 0;
        for (auto [a, b] : chosen) {
          auto w = brute_pairwise(bits[a], bits[b], 4 * length);
          auto e = pairwise_identification_window(codes[a], codes[b]);
          if (w.has_value() != e.has_value() || (w && *w != *e)) ++disagreements;
        }
      },
      3);
  const double exact_rate = pairs / exact_seconds;
  const double brute_rate = static_cast<double>(sample) / brute_seconds;
  std::string md = fmt::format(
      "Pairwise identification windows W_id(i | {{i, j}}) (docs/design.md, section 4) over all {} "
      "ordered pairs of the {} candidates of L = {} bits (default limits, t1 = t0 = 1 tick: W_id "
      "scales with the bit), against the brute force of the tests "
      "(tests/reference/identification_brute.hpp: tick strings, every integer W from 1 until "
      "P_id = 1 on sampled phases) on {} sampled pairs, in the same process. The brute force "
      "agreed on {} of {} pairs. Largest finite W_id: {} bits; pairs never identified: {}.\n\n"
      "| method | pairs/s | median time |\n|---|---|---|\n"
      "| exact pairwise (integer match lengths) | {:.3g} | {:.3f} s for all pairs |\n"
      "| brute force (tick strings) | {:.3g} | {:.3f} s for {} pairs |\n\n"
      "Speed-up: {:.0f}x.\n\n"
      "The search asks only whether W_id(i | {{i, j}}) <= W_lo. `identified_within` at W_lo = "
      "{} bits on the same pairs, profiles built once as the search does: {:.3g} pairs/s "
      "({:.3f} s), {:.1f}x the exact W_id above. Its verdicts ({} pairs within) differ from "
      "the exact W_id's on {} of the {} pairs.\n",
      static_cast<std::uint64_t>(pairs), n, length, sample, sample - disagreements, sample, largest,
      never, exact_rate, exact_seconds, brute_rate, brute_seconds, sample, exact_rate / brute_rate,
      w_lo, pairs / bounded_seconds, bounded_seconds, exact_seconds / bounded_seconds, within,
      verdicts_differ, static_cast<std::uint64_t>(pairs));
  return {"Identification windows", md};
}

}  // namespace beams::bench
