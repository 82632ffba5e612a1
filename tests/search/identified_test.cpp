// Tests for the operating-range search (docs/design.md section 5): identification as a search
// constraint, against brute force over every subset with the tick-string identification
// reference (which checks whole families, not pairs), and the (worst, mean, W_id) front.
#include "beams/search/identified.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "../../search/family_internal.hpp"  // the key-count proof (internal)
#include "beams/identification.hpp"
#include "beams/search/check.hpp"
#include "beams/search/search.hpp"
#include "output/search_output.hpp"
#include "reference/identification_brute.hpp"
#include "search/search_test_util.hpp"

namespace {

using namespace beams;
using namespace beams::search;
using beams::output::exact;
using beams::output::search_json;
using beams::output::search_text;
using beams::search::testing::for_each_subset;
using beams::search::testing::string_distance;
namespace ref = beams_test::reference;

/// A code without scores: the pair tests read only its bits.
scored_code unscored(std::uint64_t bits, int length) {
  return {bits, length, exact_real(rational(0)), rational(0)};
}

/// Every candidate of lengths from..to without receiver limits, unscored, by length.
std::vector<scored_code> candidates_of(int from, int to) {
  std::vector<scored_code> codes;
  for (int length = from; length <= to; ++length)
    for_each_candidate(length, run_limits{}, [&](std::uint64_t bits) {
      codes.push_back(unscored(bits, length));
      return true;
    });
  return codes;
}

/// The pools of lengths from..to, each holding its candidates identified alone from `w_lo`
/// (1-tick symbols): what constrain() takes.
std::vector<scored_pool> admitted_pools(const rational& w_lo, int from, int to) {
  const identification_constraint alone(w_lo, symbol_ticks{1, 1});
  std::vector<scored_pool> pools;
  for (int length = from; length <= to; ++length) {
    scored_pool p{length, {}, 0};
    for (const scored_code& c : candidates_of(length, length))
      if (alone.admits(c.bits, c.length)) p.codes.push_back(c);
    pools.push_back(std::move(p));
  }
  return pools;
}

/// Whether every code of the family is identified at width w (whole ticks) from every
/// phase, by the tick-string reference on the whole family.
bool brute_identified(const std::vector<std::string>& bits, symbol_ticks d, long w) {
  ref::id_family f{bits, d.t1, d.t0};
  for (std::size_t i = 0; i < bits.size(); ++i)
    if (ref::analyze_identification(f, i, ref::id_rational(w), 0).p_identify != 1) return false;
  return true;
}

using key = std::tuple<exact_real, rational, int>;

/// Every feasible family's (worst, mean, length), sorted, by listing all N-subsets of every
/// length's candidates (scored by the library on the range), feasibility by the reference.
std::vector<key> brute_keys(const search_settings& s, int ncodes, int min_distance, long w_lo) {
  const symbol_ticks d = to_ticks(s.limits);
  std::vector<key> out;
  for (int length = s.lengths->from; length <= s.lengths->to; ++length) {
    std::vector<scored_code> codes;
    for_each_candidate(length, to_run_limits(s.limits), [&](std::uint64_t bits) {
      const code c = to_code(bits, length, d);
      // The range must start above the longest gap to be scored; a code whose gap is that
      // long shows no gap in some window of width w_lo, so it is never identified there.
      if (c.longest_gap() < w_lo) {
        code_score sc = score(bits, length, d, s.window);
        codes.push_back({bits, length, sc.worst, sc.mean});
      }
      return true;
    });
    const std::size_t n = codes.size(), k = static_cast<std::size_t>(ncodes);
    if (n < k) continue;
    for_each_subset(n, k, [&](const std::vector<std::size_t>& pick) {
      std::vector<std::string> bits;
      for (std::size_t a : pick) bits.push_back(to_bits(codes[a].bits, length));
      for (std::size_t a = 0; a < k; ++a)
        for (std::size_t b = a + 1; b < k; ++b)
          if (min_distance > 1 && string_distance(bits[a], bits[b]) < min_distance) return;
      if (!brute_identified(bits, d, w_lo)) return;
      exact_real worst = codes[pick[0]].worst;
      rational sum = 0;
      for (std::size_t a : pick) worst = std::max(worst, codes[a].worst), sum += codes[a].mean;
      out.emplace_back(worst, sum / ncodes, length);
    });
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

/// Two searches' families are the same: scores, tie counts, W_id and codes, in order.
void check_same_families(const std::vector<family>& x, const std::vector<family>& y) {
  REQUIRE(x.size() == y.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    CHECK(x[k].worst == y[k].worst);
    CHECK(x[k].mean == y[k].mean);
    CHECK(x[k].ties == y[k].ties);
    CHECK(x[k].identification_window == y[k].identification_window);
    REQUIRE(x[k].codes.size() == y[k].codes.size());
    for (std::size_t c = 0; c < x[k].codes.size(); ++c)
      CHECK(x[k].codes[c].bits == y[k].codes[c].bits);
  }
}

}  // namespace

TEST_SUITE("identified") {
  TEST_CASE("the bounded compatibility test agrees with the exact pairwise W_id") {
    // identified_within follows each alignment only while it fits in the limit; the exact
    // W_id (match table, checked against brute force in the identification suite) decides.
    // Limits at W_id - 1, W_id, W_id + 1 catch an off-by-one in either cut.
    std::mt19937 rng(20261214);
    const symbol_ticks d{3, 2};
    std::uniform_int_distribution<int> length_of(4, 14);
    int accepted = 0, rejected = 0, never = 0;
    for (int trial = 0; trial < 600; ++trial) {
      auto draw = [&] {
        const int length = length_of(rng);
        const std::uint64_t bits =
            std::uniform_int_distribution<std::uint64_t>(1, (1ULL << length) - 2)(rng);
        return unscored(bits, length);
      };
      const scored_code a = draw(), b = draw();
      const code ca = to_code(a.bits, a.length, d), cb = to_code(b.bits, b.length, d);
      const auto wa = pairwise_identification_window(ca, cb);
      const auto wb = pairwise_identification_window(cb, ca);
      if (!wa) ++never;
      std::vector<ticks> limits{8, 14, 20, 30, 45};
      for (const auto& w : {wa, wb})
        if (w) limits.insert(limits.end(), {*w - 1, *w, *w + 1});
      for (ticks limit : limits) {
        CAPTURE(to_bits(a.bits, a.length));
        CAPTURE(to_bits(b.bits, b.length));
        CAPTURE(limit);
        CHECK(identified_within(burst_profile(ca), burst_profile(cb), limit) ==
              (wa && *wa <= limit));
        const bool exact = wa && wb && *wa <= limit && *wb <= limit;
        identification_constraint c(rational(limit), d);
        CHECK(c.compatible(a, b) == exact);  // profiled on the fly
        std::vector<scored_pool> pools{{a.length, {a}, 0}, {b.length, {b}, 0}};
        c.prepare(pools);
        // Prepared profiles, found by the codes' addresses in the pools.
        CHECK(c.compatible(pools[0].codes[0], pools[1].codes[0]) == exact);
        CHECK(c.compatible(pools[1].codes[0], pools[0].codes[0]) == exact);
        CHECK(c.compatible(a, b) == exact);  // copies: profiled on the fly
        // A code at a prepared address but changed since: its own profile, not the stale one.
        pools[0].codes[0] = b;  // b against itself: never identified
        CHECK_FALSE(pairwise_identification_window(cb, cb));
        CHECK_FALSE(c.compatible(pools[0].codes[0], pools[1].codes[0]));
        (exact ? accepted : rejected) += 1;
      }
    }
    CHECK(accepted > 100);  // both verdicts well represented
    CHECK(rejected > 100);
    CHECK(never > 0);  // and pairs no width identifies (an endless match)
  }

  TEST_CASE("a code is admitted exactly when it is identified alone from W_lo") {
    // admits() reads the widest gap, burst and gap from the bits; the reference is the
    // code's own W_id(i | {i}) (identification.hpp, checked against brute force there), at
    // W_lo on both sides of each code's value.
    int admitted = 0, refused = 0;
    for (const symbol_ticks d : {symbol_ticks{1, 1}, symbol_ticks{3, 2}, symbol_ticks{2, 5}}) {
      for (const scored_code& x : candidates_of(1, 12)) {
        const std::optional<ticks> w = self_identification_window(to_code(x.bits, x.length, d));
        std::vector<rational> limits{rational(3), rational(10)};
        if (w) limits.insert(limits.end(), {rational(*w - 1), rational(*w), rational(2 * *w + 1, 2)});
        for (const rational& limit : limits) {
          CAPTURE(to_bits(x.bits, x.length));
          CAPTURE(limit);
          const bool alone = w && rational(*w) <= limit;
          CHECK(identification_constraint(limit, d).admits(x.bits, x.length) == alone);
          (alone ? admitted : refused) += 1;
        }
      }
    }
    CHECK(admitted > 1000);
    CHECK(refused > 1000);
  }

  TEST_CASE("the conflict keys refuse only pairs never identified, under every timing model") {
    // The conflict keys are sound: a pair they refuse is not identified from W_lo, whatever
    // the distortion (the exact pairwise W_id, checked against brute force in the
    // identification suite, says so on every pair refused). Two codes with a common cyclic
    // factor of k bits (k symbols lasting longer than W_lo; found here from the bit strings
    // themselves) are always refused, and neither is identified.
    auto factors_of = [](const std::string& bits, std::size_t k) {
      std::string periodic;
      while (periodic.size() < bits.size() + k) periodic += bits;
      std::vector<std::string> out;
      for (std::size_t p = 0; p < bits.size(); ++p) out.push_back(periodic.substr(p, k));
      std::sort(out.begin(), out.end());
      return out;
    };
    std::vector<timing_model> models(4);
    models[1].tolerance = rational(1, 2);
    models[2].relative = rational(1, 10);
    models[3].mark_excess = rational(1, 3);
    int refused = 0, kept = 0, by_bursts = 0;
    for (const symbol_ticks d : {symbol_ticks{1, 1}, symbol_ticks{3, 2}}) {
      const std::vector<scored_code> codes = candidates_of(3, 9);
      for (const long limit : {3L, 4L, 5L, 6L, 8L, 9L, 10L}) {
        for (std::size_t m = 0; m < models.size(); ++m) {
          const identification_constraint c(rational(limit), d, models[m]);
          const int k = c.factor_bits();
          // k symbols always last longer than the limit; k - 1 of the shorter may not.
          REQUIRE(k > 0);
          CHECK(k * std::min(d.t1, d.t0) > limit);
          CHECK((k - 1) * std::min(d.t1, d.t0) <= limit);
          for (std::size_t i = 0; i < codes.size(); i += 3)
            for (std::size_t j = i + 1; j < codes.size(); j += 2) {
              const std::string a = to_bits(codes[i].bits, codes[i].length);
              const std::string b = to_bits(codes[j].bits, codes[j].length);
              const auto fa = factors_of(a, static_cast<std::size_t>(k));
              const auto fb = factors_of(b, static_cast<std::size_t>(k));
              std::vector<std::string> common;
              std::set_intersection(fa.begin(), fa.end(), fb.begin(), fb.end(),
                                    std::back_inserter(common));
              const conflict_keys ka = c.conflicts(codes[i]), kb = c.conflicts(codes[j]);
              auto meet = [](const std::vector<std::uint64_t>& x,
                             const std::vector<std::uint64_t>& y) {
                std::vector<std::uint64_t> both;
                std::set_intersection(x.begin(), x.end(), y.begin(), y.end(),
                                      std::back_inserter(both));
                return !both.empty();
              };
              const bool keyed = meet(ka.shown, kb.held) || meet(kb.shown, ka.held);
              CAPTURE(a);
              CAPTURE(b);
              CAPTURE(limit);
              CAPTURE(m);
              // A common k-bit factor is always caught; the burst runs may catch more.
              if (!common.empty()) CHECK(keyed);
              if (!keyed) {
                ++kept;
                continue;
              }
              ++refused;
              if (common.empty()) ++by_bursts;
              const code ca = to_code(codes[i].bits, codes[i].length, d);
              const code cb = to_code(codes[j].bits, codes[j].length, d);
              const auto wa = pairwise_identification_window(ca, cb, models[m]);
              const auto wb = pairwise_identification_window(cb, ca, models[m]);
              // A conflict: one of the two is not identified from the limit.
              CHECK_FALSE((wa && *wa <= limit && wb && *wb <= limit));
              if (!common.empty()) {  // a common long factor: neither is
                CHECK_FALSE((wa && *wa <= limit));
                CHECK_FALSE((wb && *wb <= limit));
              }
              CHECK_FALSE(c.compatible(codes[i], codes[j]));
            }
        }
      }
    }
    CHECK(refused > 1000);  // the test bites on many pairs, and leaves many to the exact test
    CHECK(kept > 1000);
    CHECK(by_bursts > 100);  // the runs of whole bursts refuse pairs with no common factor
  }

  TEST_CASE("under the ideal receiver the conflict keys decide identification") {
    // Complete as well as sound: for two codes each identified alone from W_lo, no key of one
    // held by the other exactly when both are identified from W_lo (the exact pairwise W_id,
    // checked against brute force in the identification suite). Every pair of short codes,
    // equal and unequal symbol durations, OFF runs of any length, limits from narrow to
    // wide.
    auto meet = [](const std::vector<std::uint64_t>& x, const std::vector<std::uint64_t>& y) {
      std::vector<std::uint64_t> both;
      std::set_intersection(x.begin(), x.end(), y.begin(), y.end(), std::back_inserter(both));
      return !both.empty();
    };
    int refused = 0, identified = 0, short_keys = 0;
    for (const symbol_ticks d : {symbol_ticks{1, 1}, symbol_ticks{3, 2}, symbol_ticks{2, 3},
                                 symbol_ticks{5, 3}}) {
      const std::vector<scored_code> all = candidates_of(3, 9);
      for (const long limit : {4L, 5L, 7L, 9L, 11L, 14L, 18L}) {
        const identification_constraint c(rational(limit), d);
        REQUIRE(c.factor_bits() > 0);
        std::vector<scored_code> codes;
        std::vector<conflict_keys> keys;
        for (const scored_code& x : all)
          if (c.admits(x.bits, x.length)) codes.push_back(x), keys.push_back(c.conflicts(x));
        for (std::size_t i = 0; i < codes.size(); ++i)
          for (std::size_t j = i + 1; j < codes.size(); ++j) {
            const code ca = to_code(codes[i].bits, codes[i].length, d);
            const code cb = to_code(codes[j].bits, codes[j].length, d);
            const auto wa = pairwise_identification_window(ca, cb);
            const auto wb = pairwise_identification_window(cb, ca);
            const bool both = wa && *wa <= limit && wb && *wb <= limit;
            const bool keyed =
                meet(keys[i].shown, keys[j].held) || meet(keys[j].shown, keys[i].held);
            CAPTURE(to_bits(codes[i].bits, codes[i].length));
            CAPTURE(to_bits(codes[j].bits, codes[j].length));
            CAPTURE(limit);
            CAPTURE(d.t1);
            CAPTURE(d.t0);
            CHECK(keyed == !both);
            (both ? identified : refused) += 1;
          }
        // Keys shorter than k bits are shown (the k-bit factors alone would not decide).
        for (const conflict_keys& k : keys)
          for (std::uint64_t key : k.shown)
            short_keys += 63 - std::countl_zero(key) < c.factor_bits();
      }
    }
    MESSAGE(refused, " pairs refused, ", identified, " identified");
    CHECK(refused > 10000);  // both verdicts well represented
    CHECK(identified > 10000);
    CHECK(short_keys > 1000);
  }

  TEST_CASE("the clearing keys clear only pairs identified, and most identified pairs") {
    // A pair the clearing keys clear skips the exact test, so each must be identified both
    // ways from W_lo (the exact pairwise W_id, checked against brute force in the
    // identification suite). Every pair of each pool is checked, over short codes, symbol
    // durations and limits from narrow (keys that clear little, or are not built) to wide.
    int cleared = 0, identified = 0, pools_built = 0;
    for (const symbol_ticks d : {symbol_ticks{1, 1}, symbol_ticks{3, 2}, symbol_ticks{2, 3}}) {
      for (const long limit : {4L, 6L, 9L, 12L, 16L, 24L}) {
        identification_constraint c(rational(limit), d);
        std::vector<scored_pool> pools;
        for (int length = 4; length <= 12; ++length) {
          pools.push_back({length, candidates_of(length, length), 0});
        }
        family_query q;
        c.restrict(pools, q);
        for (const scored_pool& pool : pools) {
          bool any = false;
          for (std::size_t i = 0; i < pool.codes.size(); ++i)
            for (std::size_t j = i + 1; j < pool.codes.size(); ++j) {
              const scored_code& a = pool.codes[i];
              const scored_code& b = pool.codes[j];
              const code ca = to_code(a.bits, a.length, d), cb = to_code(b.bits, b.length, d);
              const auto wa = pairwise_identification_window(ca, cb);
              const auto wb = pairwise_identification_window(cb, ca);
              const bool both = wa && *wa <= limit && wb && *wb <= limit;
              identified += both;
              if (!c.cleared(a, b)) continue;
              any = true;
              ++cleared;
              CAPTURE(to_bits(a.bits, a.length));
              CAPTURE(to_bits(b.bits, b.length));
              CAPTURE(limit);
              CAPTURE(d.t1);
              CAPTURE(d.t0);
              CHECK(both);
              CHECK(c.compatible(a, b));
            }
          pools_built += any;
        }
      }
    }
    MESSAGE(cleared, " pairs cleared of ", identified, " identified, in ", pools_built, " pools");
    CHECK(pools_built > 20);
    CHECK(10 * cleared > 3 * identified);  // they clear a good part of the identified pairs
    // A code not identified alone has none: 11100 shows no gap in windows of 4 of 7 ticks.
    const identification_constraint narrow(rational(4), symbol_ticks{1, 1});
    CHECK_FALSE(narrow.clearing_keys(unscored(0b11100, 5)));
    CHECK(narrow.clearing_keys(unscored(0b10110, 5)));
    // Under a timing model that is not ideal the keys are not derived.
    timing_model loose;
    loose.tolerance = rational(1, 2);
    const identification_constraint c(rational(9), symbol_ticks{1, 1}, loose);
    CHECK_FALSE(c.clearing_keys(unscored(0b110110111, 9)));
  }

  TEST_CASE("the conflict keys change no result of a search") {
    // With the keys, the graph asks the exact test only for pairs without a common long
    // factor; without them (the path before), every pair. Same graph, so the same ranks,
    // front, tie counts and nodes, under the exact receiver and a timing model.
    for (const bool model : {false, true}) {
      search_settings s = beams::search::testing::small_symbol_settings();
      s.lengths = length_range{6, 11};
      s.window = window_range{rational(18), rational(40)};
      s.identify_from = rational(18);
      s.query.ncodes = 3;
      s.query.top = 8;
      if (model) s.timing.tolerance = rational(1, 2);
      search_settings plain = s;
      plain.use_conflict_keys = false;
      const search_result with = run_search(s, run_control{});
      const search_result without = run_search(plain, run_control{});
      CAPTURE(model);
      REQUIRE(!with.families.ranked.empty());
      check_same_families(with.families.ranked, without.families.ranked);
      check_same_families(with.families.pareto, without.families.pareto);
      CHECK(with.families.nodes == without.families.nodes);
    }
  }

  TEST_CASE("identified from W_lo on a range: ranking matches brute force over all subsets") {
    int with_families = 0, cut = 0;
    for (long w_lo : {10L, 13L, 16L}) {
      for (int ncodes : {2, 3}) {
        for (int min_distance : {0, 2}) {
          CAPTURE(w_lo);
          CAPTURE(ncodes);
          CAPTURE(min_distance);
          search_settings s = beams::search::testing::small_symbol_settings();
          s.lengths = length_range{5, 8};
          s.window = window_range{rational(w_lo), rational(w_lo + 12)};
          s.identify_from = rational(w_lo);
          s.query.ncodes = ncodes;
          s.query.min_distance = min_distance;
          s.query.top = 6;
          const std::vector<key> expected = brute_keys(s, ncodes, min_distance, w_lo);
          // The constraint must bite: without it, more families (any W_id) exist.
          search_settings plain = s;
          plain.identify_from.reset();
          plain.query.top = 1'000'000;
          if (!expected.empty()) {
            ++with_families;
            if (run_search(plain, run_control{}).families.ranked.size() > expected.size()) ++cut;
          }
          if (expected.empty()) {
            CHECK_THROWS_AS(run_search(s, run_control{}), input_error);
            continue;
          }
          const search_result r = run_search(s, run_control{});
          CHECK_FALSE(r.partial);
          REQUIRE(r.families.ranked.size() == std::min<std::size_t>(6, expected.size()));
          for (std::size_t k = 0; k < r.families.ranked.size(); ++k) {
            const family& f = r.families.ranked[k];
            CHECK(key{f.worst, f.mean, f.length} == expected[k]);
            // The family shown is itself identified from W_lo, by the reference.
            std::vector<std::string> bits;
            for (const scored_code& c : f.codes) bits.push_back(to_bits(c.bits, c.length));
            CHECK(brute_identified(bits, r.durations, w_lo));
            REQUIRE(f.identification_window);
            CHECK(*f.identification_window <= w_lo);
          }
        }
      }
    }
    CHECK(with_families >= 6);
    CHECK(cut >= 3);
  }

  TEST_CASE("lengths pruned to the ranks rank as brute force over all subsets does") {
    // The longer lengths' pools exceed full_graph_vertices, so their graphs hold only the
    // codes with worst at most the top-th class's over the shorter lengths. The ranks, with
    // exact tie counts, must be brute force's; the front names the lengths it leaves out.
    // Repeats rank (brute force lists them): a length-10 repeat of a length-5 class has its
    // worst, so classes at the cap itself come from a pruned length.
    int pruned_runs = 0, searched_whole = 0, capped_ties = 0, bounded = 0;
    for (long w_lo : {13L, 16L, 19L}) {
      for (int ncodes : {2, 3}) {
        for (std::uint64_t full : {std::uint64_t{3}, std::uint64_t{6}, std::uint64_t{12}}) {
         for (int top : {1, 3, 4}) {
          if (ncodes == 3 && w_lo == 19) continue;  // brute force's slowest, adding nothing
          CAPTURE(w_lo);
          CAPTURE(ncodes);
          CAPTURE(full);
          CAPTURE(top);
          search_settings s = beams::search::testing::small_symbol_settings();
          s.lengths = length_range{5, ncodes == 2 ? 10 : 9};
          s.window = window_range{rational(w_lo), rational(w_lo + 12)};
          s.identify_from = rational(w_lo);
          s.query.ncodes = ncodes;
          s.query.top = top;
          s.query.count_ties = true;
          s.query.full_graph_vertices = full;
          s.include_repeats = true;
          // Brute force's classes with their multiplicities (ties), in key order.
          std::vector<key> keys = brute_keys(s, ncodes, 0, w_lo);
          search_settings whole = s;
          whole.query.full_graph_vertices = max_clique_vertices;
          whole.query.top = 1'000'000;
          search_result all;
          try {
            all = run_search(whole, run_control{});
          } catch (const input_error&) {
            CHECK(keys.empty());
            continue;
          }
          REQUIRE(all.families.ranked.size() == keys.size());
          // Stopped early by a budget of a few nodes, the gap's bound never exceeds the worst
          // of a class not ranked, in a deferred length as anywhere.
          for (std::uint64_t budget : {1, 4, 16, 64}) {
            search_settings cut = s;
            cut.query.clique_budget = budget;
            const search_result c = run_search(cut, run_control{});
            if (c.families.ranks_proven || !c.families.worst_bound) continue;
            for (const key& k : keys) {
              const bool ranked = std::any_of(
                  c.families.ranked.begin(), c.families.ranked.end(),
                  [&](const family& f) { return key{f.worst, f.mean, f.length} == k; });
              if (ranked) continue;
              CHECK(compare(*c.families.worst_bound, std::get<0>(k)) <= 0);
              ++bounded;
              break;  // keys ascend: the first class not ranked has the least worst
            }
          }
          const search_result r = run_search(s, run_control{});
          std::vector<int> over;  // the lengths whose pools exceed full_graph_vertices
          for (const length_summary& l : r.per_length)
            if (l.identified > full) over.push_back(l.length);
          const std::vector<int>& pruned = r.families.front_pruned.lengths;
          for (int l : pruned) CHECK(std::find(over.begin(), over.end(), l) != over.end());
          if (over.empty()) continue;
          // The cap: the worst of the top-th class over the lengths kept whole; with fewer
          // classes there, the longer lengths are searched whole.
          std::vector<const family*> kept_whole;
          for (const family& f : all.families.ranked)
            if (std::find(over.begin(), over.end(), f.length) == over.end())
              kept_whole.push_back(&f);
          if (kept_whole.size() < static_cast<std::size_t>(top)) {
            CHECK(pruned.empty());
            ++searched_whole;
          } else if (!pruned.empty()) {
            ++pruned_runs;
            REQUIRE(r.families.front_pruned.above);
            CHECK(compare(*r.families.front_pruned.above,
                          kept_whole[static_cast<std::size_t>(top) - 1]->worst) == 0);
          }
          REQUIRE(r.families.ranked.size() ==
                  std::min(static_cast<std::size_t>(top), keys.size()));
          for (std::size_t k = 0; k < r.families.ranked.size(); ++k) {
            const family& f = r.families.ranked[k];
            CHECK(key{f.worst, f.mean, f.length} == keys[k]);
            // Ties: every family of the class, by the whole search's exhaustive listing.
            const family& same = all.families.ranked[k];
            CHECK(f.ties == same.ties);
            CHECK(f.ties_exact);
            std::vector<std::string> bits;
            for (const scored_code& c : f.codes) bits.push_back(to_bits(c.bits, c.length));
            CHECK(brute_identified(bits, r.durations, w_lo));
            if (r.families.front_pruned.above &&
                std::find(pruned.begin(), pruned.end(), f.length) != pruned.end() &&
                compare(f.worst, *r.families.front_pruned.above) == 0)
              ++capped_ties;  // a class at the cap itself, from a pruned length
          }
         }
        }
      }
    }
    CHECK(pruned_runs >= 6);
    CHECK(searched_whole >= 1);
    CHECK(capped_ties >= 1);
    CHECK(bounded >= 10);
  }

  TEST_CASE("a deferred length over the pruned graph's limit is refused, naming the lengths") {
    // Lengths 8..17 from 1 degree at distance 2: 17 bits (156 codes) waits for the others'
    // ranks, and more of its codes stay than the graph may take.
    search_settings s;
    s.query.ncodes = 5;
    s.lengths = length_range{8, 17};
    s.window = window_range{rational(2772), rational(27720)};
    s.identify_from = rational(2772);
    s.query.min_distance = 2;
    s.query.full_graph_vertices = 130;
    s.query.pruned_graph_vertices = 10;
    try {
      (void)run_search(s, run_control{});
      FAIL("expected an input_error");
    } catch (const input_error& e) {
      CHECK(std::string(e.what()).find("length 17 has") != std::string::npos);
      const auto& p = e.parameters();
      CHECK(std::find(p.begin(), p.end(), "length_range") != p.end());
    }
  }

  TEST_CASE("an identified search gives the same result for any thread count") {
    // 1, 2 and 3 threads: the graph rows, the conflict keys and the scores are computed in
    // parallel; ranks, front, tie counts and nodes must not depend on it. Length 17 (176
    // codes) is pruned to the ranks, as 29 to 32 bits are in a real search.
    search_settings s;
    s.query.ncodes = 5;
    s.lengths = length_range{8, 17};
    s.window = window_range{rational(2772), rational(27720)};
    s.identify_from = rational(2772);
    s.query.min_distance = 2;
    s.query.full_graph_vertices = 130;
    run_control one;
    one.threads = 1;
    const search_result a = run_search(s, one);
    REQUIRE_FALSE(a.families.ranked.empty());
    CHECK(a.families.front_pruned.lengths == std::vector<int>{17});
    // Said in the text and the JSON, with the worst above which the front left them out.
    CHECK(search_text(a).find("(pruned: it leaves out the families of length 17 with worst "
                              "above") != std::string::npos);
    const json j = search_json(a);
    CHECK(j.at("pareto_pruned_lengths").at(0).number_text() == "17");
    REQUIRE(a.families.front_pruned.above);
    CHECK(j.at("pareto_pruned_above").as_string() == exact(*a.families.front_pruned.above));
    for (const int threads : {2, 3}) {
      CAPTURE(threads);
      run_control more;
      more.threads = threads;
      const search_result b = run_search(s, more);
      CHECK(a.families.nodes == b.families.nodes);
      check_same_families(a.families.ranked, b.families.ranked);
      check_same_families(a.families.pareto, b.families.pareto);
    }
  }

  TEST_CASE("the roots' bounds read from their level decide as each root's own bounds do") {
    // 5 and 7 codes from 1 degree, the report's limits, exact ties counted: the ranking's
    // passes cut below a floor and a limit, the tie counts at a target, the front under its
    // own limits, all reading the bounds computed once per level. Nodes, local sets, ranks
    // and front must be those of the search bounding each root itself, on 1 thread.
    for (const int ncodes : {5, 7}) {
      CAPTURE(ncodes);
      search_settings s;
      s.query.ncodes = ncodes;
      s.query.count_ties = true;
      s.lengths = length_range{8, 20};
      s.window = window_range{rational(25000, 9), rational(250000, 9)};
      s.identify_from = rational(25000, 9);
      search_settings each = s;
      each.query.root_bounds = false;
      run_control one;
      one.threads = 1;
      const search_result cached = run_search(s, run_control{});
      const search_result plain = run_search(each, one);
      REQUIRE(cached.families.complete);
      REQUIRE(cached.families.ranked.size() == 10);
      CHECK(cached.families.nodes == plain.families.nodes);
      CHECK(cached.families.local_sets == plain.families.local_sets);
      check_same_families(cached.families.ranked, plain.families.ranked);
      check_same_families(cached.families.pareto, plain.families.pareto);
    }
  }

  TEST_CASE("lengths the key count proves empty change no result of a search") {
    // 4 codes identified from 2500 ticks over 6..18 bits, the report's limits: the front's
    // narrower passes meet pools where few codes show few keys, which the key-count proof
    // settles without their graphs (the next test checks it on such pools). Ranks, front
    // and tie counts are those of the search without it, for 1, 2 and 3 threads.
    search_settings s;
    s.query.ncodes = 4;
    s.lengths = length_range{6, 18};
    s.identify_from = rational(2500);
    search_settings plain = s;
    plain.query.key_count_proof = false;
    const search_result without = run_search(plain, run_control{});
    REQUIRE_FALSE(without.families.ranked.empty());
    REQUIRE(without.families.pareto.size() > 1);
    for (const int threads : {1, 2, 3}) {
      CAPTURE(threads);
      run_control control;
      control.threads = threads;
      const search_result with = run_search(s, control);
      CHECK(with.families.complete);
      check_same_families(with.families.ranked, without.families.ranked);
      check_same_families(with.families.pareto, without.families.pareto);
    }
    // Six codes from 2300 ticks over 6..20 bits: no family, and most lengths are settled by
    // the proof in the ranking itself, without their graphs; the same verdict with every
    // graph built.
    const receiver_limits limits;
    bool complete = false;
    std::vector<scored_pool> pools = score_pools(
        {6, 20}, to_run_limits(limits), to_ticks(limits), std::nullopt, run_control{}, complete);
    REQUIRE(complete);
    identification_constraint constraint(rational(2300), to_ticks(limits));
    family_query query;
    query.ncodes = 6;
    constraint.restrict(pools, query);
    family_query every_graph = query;
    every_graph.key_count_proof = false;
    const family_ranking settled = rank_families(pools, query, run_control{});
    const family_ranking built = rank_families(pools, every_graph, run_control{});
    CHECK(settled.complete);
    CHECK(built.complete);
    CHECK(settled.ranked.empty());
    CHECK(built.ranked.empty());
    CHECK(settled.pools_settled_by_keys >= 4);
    CHECK(built.pools_settled_by_keys == 0);
    CHECK(settled.nodes <= built.nodes);
  }

  TEST_CASE("a stop leaves no clearing certificate and asks no conflict key") {
    // Stopped, the clearing certificates are not built (every pair is then tested) and a
    // graph's conflict screen asks no code's keys: the ranker drops a stopped graph anyway.
    const std::vector<scored_pool> pools = admitted_pools(rational(12), 4, 12);
    const std::atomic<bool> stop{true};
    run_control stopped;
    stopped.stop = &stop;
    int cleared_running = 0, cleared_stopped = 0;
    for (const bool is_stopped : {false, true}) {
      identification_constraint c(rational(12), symbol_ticks{1, 1});
      family_query q;
      q.ncodes = 3;
      c.constrain(pools, q, is_stopped ? stopped : run_control{});
      for (const scored_pool& pool : pools)
        for (std::size_t i = 0; i < pool.codes.size(); ++i)
          for (std::size_t j = i + 1; j < pool.codes.size(); ++j)
            (is_stopped ? cleared_stopped : cleared_running) +=
                c.cleared(pool.codes[i], pool.codes[j]);
      REQUIRE(q.conflicts);
      std::atomic<int> asked{0};
      family_query counted = q;
      counted.conflicts = [&, keys = q.conflicts](const scored_code& code) {
        ++asked;
        return keys(code);
      };
      const family_ranking r = rank_families(pools, counted, is_stopped ? stopped : run_control{});
      CAPTURE(is_stopped);
      CHECK(r.complete == !is_stopped);
      CHECK((asked.load() == 0) == is_stopped);
    }
    CHECK(cleared_running > 0);
    CHECK(cleared_stopped == 0);
  }

  TEST_CASE("identification defers the lengths past the default ones; nothing else does") {
    // family_query::full_graph_vertices: a pool over it waits for the others' ranks. Only
    // an identified search lowers it (to the default lengths' limit); tests may lower it more.
    const std::vector<scored_pool> pools = admitted_pools(rational(12), 6, 6);
    family_query plain;
    CHECK(plain.full_graph_vertices == max_clique_vertices);
    identification_constraint c(rational(12), symbol_ticks{1, 1});
    family_query identified;
    c.constrain(pools, identified);
    CHECK(identified.full_graph_vertices == max_default_vertices);
    family_query lowered;
    lowered.full_graph_vertices = 130;
    identification_constraint d(rational(12), symbol_ticks{1, 1});
    d.constrain(pools, lowered);
    CHECK(lowered.full_graph_vertices == 130);
  }

  TEST_CASE("burst profiles are built only for the pools whose pairs an exact test asks") {
    // From 1 degree under the ideal receiver the conflict keys decide every pair (the keys
    // decide, docs/design.md section 5), so a search builds no burst profile; with the keys
    // off every pair is asked exactly and each pool is profiled, once. Both rank alike.
    const receiver_limits limits;
    bool complete = false;
    const std::vector<scored_pool> scored = score_pools(
        {8, 20}, to_run_limits(limits), to_ticks(limits), std::nullopt, run_control{}, complete);
    REQUIRE(complete);
    std::vector<family_ranking> rankings;
    for (bool keys : {true, false}) {
      CAPTURE(keys);
      std::vector<scored_pool> pools = scored;
      identification_constraint constraint(rational(25000, 9), to_ticks(limits));
      constraint.use_conflict_keys(keys);
      family_query query;
      query.ncodes = 4;
      constraint.restrict(pools, query);
      CHECK(constraint.profiled_codes() == 0);
      rankings.push_back(rank_families(pools, query, run_control{}));
      std::size_t admitted = 0;
      for (const scored_pool& p : pools) admitted += p.codes.size();
      if (keys) {
        CHECK(constraint.profiled_codes() == 0);
      } else {
        // Every pool of at least 4 codes asks some pair; those below 4 are never ranked.
        std::size_t asked = 0;
        for (const scored_pool& p : pools) asked += p.codes.size() >= 4 ? p.codes.size() : 0;
        CHECK(constraint.profiled_codes() >= asked);
        CHECK(constraint.profiled_codes() <= admitted);
      }
    }
    REQUIRE(rankings[0].complete);
    REQUIRE(rankings[1].complete);
    check_same_families(rankings[0].ranked, rankings[1].ranked);
  }

  TEST_CASE("the key-count proof settles real pools as brute force over their keys does") {
    // The report's limits, identified from 2500 ticks and from 1 degree at 10 rev/s: each
    // length's codes identified alone, with their conflict keys. Whether some `need` codes
    // are pairwise unrefused by the keys (a clique of the screen's graph, a supergraph of
    // the compatibility graph) is brute-forced here from the keys; the proof must find none
    // exactly where there is none.
    const receiver_limits limits;
    int proven = 0, open = 0;
    for (const rational& from : {rational(2500), rational(25000, 9)}) {
      bool complete = false;
      std::vector<scored_pool> pools = score_pools(
          {8, 16}, to_run_limits(limits), to_ticks(limits), std::nullopt, run_control{}, complete);
      REQUIRE(complete);
      identification_constraint constraint(from, to_ticks(limits));
      family_query query;
      constraint.restrict(pools, query);
      REQUIRE(query.conflicts);
      for (const scored_pool& pool : pools) {
        std::vector<const scored_code*> members;
        std::vector<conflict_keys> keys;
        for (const scored_code& c : pool.codes)
          members.push_back(&c), keys.push_back(query.conflicts(c));
        auto meets = [](const std::vector<std::uint64_t>& a, const std::vector<std::uint64_t>& b) {
          return std::any_of(a.begin(), a.end(), [&](std::uint64_t k) {
            return std::find(b.begin(), b.end(), k) != b.end();
          });
        };
        const std::size_t n = members.size();
        std::vector<std::vector<bool>> joined(n, std::vector<bool>(n));
        for (std::size_t a = 0; a < n; ++a)
          for (std::size_t b = 0; b < n; ++b)
            joined[a][b] = a != b && !meets(keys[a].shown, keys[b].held) &&
                           !meets(keys[b].shown, keys[a].held);
        for (std::size_t need = 3; need <= std::min<std::size_t>(8, n); ++need) {
          const bool clique = beams::search::testing::has_clique(
              n, need, [&](std::size_t a, std::size_t b) { return joined[a][b]; });
          const bool proof = beams::search::detail::key_count_proves_clique_free(
              beams::search::detail::order_pool(pool.length, members), query, need);
          CAPTURE(pool.length);
          CAPTURE(need);
          CHECK(proof == !clique);
          (proof ? proven : open) += 1;
        }
      }
    }
    CHECK(proven >= 20);
    CHECK(open >= 20);
  }

  TEST_CASE("identify_from above the range start is refused, naming both") {
    search_settings s = beams::search::testing::small_symbol_settings();
    s.lengths = length_range{5, 7};
    s.window = window_range{rational(12), rational(20)};
    s.identify_from = rational(27, 2);
    s.query.ncodes = 2;
    try {
      (void)run_search(s, run_control{});
      FAIL("expected an input_error");
    } catch (const input_error& e) {
      CHECK(std::string(e.what()).find("27/2 ticks (~13.5)") != std::string::npos);
      const auto& p = e.parameters();
      CHECK(std::find(p.begin(), p.end(), "identify_from") != p.end());
      CHECK(std::find(p.begin(), p.end(), "window_range") != p.end());
    }
  }

  TEST_CASE("the front over (worst, mean, W_id) matches a brute-force front") {
    for (int ncodes : {2, 3}) {
      CAPTURE(ncodes);
      search_settings s = beams::search::testing::small_symbol_settings();
      s.lengths = length_range{5, 7};
      s.query.ncodes = ncodes;
      const search_result r = run_search(s, run_control{});
      REQUIRE(r.front_complete);
      // Every family, with its W_id from the whole-family definition (max over ordered
      // pairs of the exact pairwise window; never identified = infinite).
      struct point {
        exact_real worst;
        rational mean;
        std::optional<ticks> w_id;
      };
      std::vector<point> all;
      bool complete = false;
      const std::vector<scored_pool> pools =
          score_pools(*s.lengths, r.runs, r.durations, std::nullopt, run_control{}, complete);
      for (const scored_pool& p : pools) {
        const std::size_t n = p.codes.size(), k = static_cast<std::size_t>(ncodes);
        if (n < k) continue;
        for_each_subset(n, k, [&](const std::vector<std::size_t>& pick) {
          point q{p.codes[pick[0]].worst, 0, 0};
          for (std::size_t a : pick) {
            q.worst = std::max(q.worst, p.codes[a].worst);
            q.mean += p.codes[a].mean / ncodes;
            for (std::size_t b : pick) {
              if (a == b || !q.w_id) continue;
              const auto w = pairwise_identification_window(
                  to_code(p.codes[a].bits, p.length, r.durations),
                  to_code(p.codes[b].bits, p.length, r.durations));
              q.w_id = w ? std::optional<ticks>(std::max(*q.w_id, *w)) : std::nullopt;
            }
          }
          all.push_back(q);
        });
      }
      auto leq = [](const std::optional<ticks>& a, const std::optional<ticks>& b) {
        return !b || (a && *a <= *b);
      };
      std::vector<std::tuple<exact_real, rational, std::optional<ticks>>> front;
      for (const point& p : all) {
        bool dominated = false;
        for (const point& q : all)
          dominated = dominated ||
                      (q.worst <= p.worst && q.mean <= p.mean && leq(q.w_id, p.w_id) &&
                       (q.worst < p.worst || q.mean < p.mean || q.w_id != p.w_id));
        if (!dominated) front.emplace_back(p.worst, p.mean, p.w_id);
      }
      std::sort(front.begin(), front.end(), [&](const auto& a, const auto& b) {
        return std::tie(std::get<0>(a), std::get<1>(a)) < std::tie(std::get<0>(b), std::get<1>(b));
      });
      front.erase(std::unique(front.begin(), front.end()), front.end());
      REQUIRE(r.families.pareto.size() == front.size());
      for (std::size_t k = 0; k < front.size(); ++k) {
        const family& f = r.families.pareto[k];
        CHECK(f.worst == std::get<0>(front[k]));
        CHECK(f.mean == std::get<1>(front[k]));
        CHECK(f.identification_window == std::get<2>(front[k]));
      }
    }
  }
  TEST_CASE("the front over (worst, mean, margin) matches a brute-force front") {
    // Every subset of every length's admitted codes, its margin by family_margin (checked
    // against the interval brute force in the timing suite), dominance written out here.
    int fronts_with_several_margins = 0;
    for (const timing_model& timing :
         {timing_model{}, timing_model{rational(1, 4), rational(1, 10), rational(1, 2)}}) {
      for (int ncodes : {2, 3}) {
        CAPTURE(ncodes);
        search_settings s = beams::search::testing::small_symbol_settings();
        s.lengths = length_range{5, 8};
        s.window = window_range{rational(16), rational(28)};
        s.identify_from = rational(16);
        s.timing = timing;
        s.query.ncodes = ncodes;
        s.front = front_axis::margin;
        const search_result r = run_search(s, run_control{});
        REQUIRE(r.front_complete);
        struct point {
          exact_real worst;
          rational mean;
          timing_margin margin;
        };
        std::vector<point> all;
        for (int length = s.lengths->from; length <= s.lengths->to; ++length) {
          std::vector<scored_code> codes;
          for_each_candidate(length, r.runs, [&](std::uint64_t bits) {
            // A gap as long as W_lo hides the code from some window: never identified alone.
            if (to_code(bits, length, r.durations).longest_gap() >= 16) return true;
            const code_score sc = score(bits, length, r.durations, s.window);
            codes.push_back({bits, length, sc.worst, sc.mean});
            return true;
          });
          const std::size_t n = codes.size(), k = static_cast<std::size_t>(ncodes);
          if (n < k) continue;
          for_each_subset(n, k, [&](const std::vector<std::size_t>& pick) {
            std::vector<code> family;
            point q{codes[pick[0]].worst, 0, {}};
            for (std::size_t a : pick) {
              family.push_back(to_code(codes[a].bits, length, r.durations));
              q.worst = std::max(q.worst, codes[a].worst);
              q.mean += codes[a].mean / ncodes;
            }
            const auto m = family_margin(family, *s.identify_from, timing);
            // Identified at the model's own tolerance: the margin reaches it, attained there.
            if (!m || (m->tolerance && (*m->tolerance < timing.tolerance ||
                                        (*m->tolerance == timing.tolerance && !m->attained))))
              return;
            q.margin = *m;
            all.push_back(q);
          });
        }
        auto no_less = [](const timing_margin& a, const timing_margin& b) {  // a >= b
          if (!a.tolerance) return true;
          if (!b.tolerance) return false;
          return *a.tolerance > *b.tolerance ||
                 (*a.tolerance == *b.tolerance && (a.attained || !b.attained));
        };
        auto same = [&](const timing_margin& a, const timing_margin& b) {
          return no_less(a, b) && no_less(b, a);
        };
        std::vector<point> front;
        for (const point& p : all) {
          bool dominated = false;
          for (const point& q : all)
            dominated = dominated ||
                        (q.worst <= p.worst && q.mean <= p.mean && no_less(q.margin, p.margin) &&
                         (q.worst < p.worst || q.mean < p.mean || !same(q.margin, p.margin)));
          bool repeated = false;
          for (const point& f : front)
            repeated = repeated || (f.worst == p.worst && f.mean == p.mean && same(f.margin, p.margin));
          if (!dominated && !repeated) front.push_back(p);
        }
        std::sort(front.begin(), front.end(), [](const point& a, const point& b) {
          return std::tie(a.worst, a.mean) < std::tie(b.worst, b.mean);
        });
        REQUIRE(r.families.pareto.size() == front.size());
        for (std::size_t k = 0; k < front.size(); ++k) {
          const family& f = r.families.pareto[k];
          CHECK(f.worst == front[k].worst);
          CHECK(f.mean == front[k].mean);
          REQUIRE(f.margin);
          CHECK(same(*f.margin, front[k].margin));
        }
        bool several = false;
        for (const point& p : front) several = several || !same(p.margin, front.front().margin);
        fronts_with_several_margins += several;
      }
    }
    CHECK(fronts_with_several_margins >= 2);  // the axis is exercised, not a single pass
  }
  TEST_CASE("the batched margins are each family's own family_margin") {
    // Families drawn from one length's codes, so that they share codes and pairs (the batch
    // computes each ordered pair once); some not identified (nullopt).
    const search_settings s = beams::search::testing::small_symbol_settings();
    const symbol_ticks durations = to_ticks(s.limits);
    const rational from(20);
    std::vector<scored_code> codes;
    for_each_candidate(9, to_run_limits(s.limits), [&](std::uint64_t bits) {
      codes.push_back({bits, 9, exact_real(0), 0});
      return codes.size() < 14;
    });
    REQUIRE(codes.size() == 14);
    std::mt19937 random(7);
    for (const timing_model& timing :
         {timing_model{}, timing_model{rational(1, 4), rational(1, 10), rational(1, 2)}}) {
      std::vector<family> families(40);
      for (family& f : families) {
        std::vector<scored_code> pool = codes;
        std::shuffle(pool.begin(), pool.end(), random);
        f.codes.assign(pool.begin(), pool.begin() + 2 + static_cast<long>(random() % 3));
      }
      std::vector<family*> pointers;
      for (family& f : families) pointers.push_back(&f);
      set_timing_margins(pointers, durations, from, timing, run_control{});
      int identified = 0;
      for (const family& f : families) {
        std::vector<code> members;
        for (const scored_code& c : f.codes) members.push_back(to_code(c.bits, c.length, durations));
        const auto expected = family_margin(members, from, timing);
        REQUIRE(f.margin.has_value() == expected.has_value());
        if (!expected) continue;
        ++identified;
        CHECK(f.margin->tolerance == expected->tolerance);
        CHECK(f.margin->attained == expected->attained);
        CHECK(f.margin->code == expected->code);
        CHECK(f.margin->against == expected->against);
      }
      CHECK(identified >= 5);
      CHECK(identified < 40);
    }
  }

  TEST_CASE("check and search agree on random constraint sets") {
    // Rank 1 of a search, checked under the same constraints, is rank 1 with the same scores
    // and margin: one set of design constraints from search to check (docs/design.md).
    std::mt19937_64 random(20261218);
    auto pick = [&](int n) { return static_cast<int>(random() % static_cast<std::uint64_t>(n)); };
    int agreed = 0, timed = 0;
    for (int trial = 0; trial < 14; ++trial) {
      search_settings s = beams::search::testing::small_symbol_settings();
      const int from = 5 + pick(2);
      s.lengths = length_range{from, from + pick(3)};
      const long w_lo = 10 + pick(7);
      s.window = window_range{rational(w_lo), rational(w_lo + 6 + pick(9))};
      if (pick(4) != 0) s.identify_from = rational(w_lo);
      if (s.identify_from)
        s.timing = timing_model{rational(pick(3), 4), rational(pick(2), 10), rational(pick(2), 2)};
      s.query.ncodes = 2 + pick(2);
      s.query.min_distance = pick(2) * 2;
      s.query.constant_weight = pick(3) == 0;
      s.query.top = 3;
      CAPTURE(trial);
      search_result r;
      try {
        r = run_search(s, run_control{});
      } catch (const input_error&) {
        continue;  // no family under this set: nothing to check
      }
      REQUIRE_FALSE(r.families.ranked.empty());
      const family& best = r.families.ranked.front();
      check_request q;
      for (const scored_code& c : best.codes) q.bits.push_back(to_bits(c.bits, c.length));
      q.limits = s.limits;
      q.window = s.window;
      q.constant_weight = s.query.constant_weight;
      q.min_distance = s.query.min_distance;
      q.identify_from = s.identify_from;
      q.timing = s.timing;
      q.lengths = r.lengths;
      const family_check c = check_family(q, run_control{});
      REQUIRE(c.ranked);
      CHECK(c.rank == 1);
      CHECK(c.ties_optimum);
      CHECK(c.worst == best.worst);
      CHECK(c.mean == best.mean);
      CHECK(c.identified);
      if (s.identify_from) {
        REQUIRE(c.margin);
        REQUIRE(best.margin);
        CHECK(c.margin->tolerance == best.margin->tolerance);
        CHECK(c.margin->attained == best.margin->attained);
        timed += !s.timing.ideal();
      }
      ++agreed;
    }
    CHECK(agreed >= 6);
    CHECK(timed >= 3);
  }
}
