// Tests for family ranking: brute force over all subsets (written here) against the streams.
#include "beams/search/family.hpp"

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <atomic>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <tuple>

#include "beams/error.hpp"
#include "beams/search/search.hpp"
#include "beams/search/identified.hpp"
#include "output/search_output.hpp"
#include "../../search/family_internal.hpp"  // the repeat predicate (internal)
#include "search/search_test_util.hpp"

namespace {

using namespace beams;
using namespace beams::search;
using namespace beams::output;
using beams::search::testing::string_distance;

bool shown_order(const scored_code& a, const scored_code& b) {  // candidate order, as documented
  if (a.mean != b.mean) return a.mean < b.mean;
  if (a.worst != b.worst) return a.worst < b.worst;
  return a.bits < b.bits;
}

struct brute_class {
  exact_real worst;
  rational mean;
  int length = 0;
  big_int ties = 0;
  std::vector<scored_code> shown;
};

struct key_less {
  bool operator()(const brute_class& a, const brute_class& b) const {
    if (a.worst != b.worst) return a.worst < b.worst;
    if (a.mean != b.mean) return a.mean < b.mean;
    return a.length < b.length;
  }
};

/// Exact scores as integers for the brute force: worst -> rank among the distinct worst
/// values of all pools, mean -> numerator over one common denominator. Keys then compare
/// exactly and fast; they are turned back into exact values at the end.
struct integer_scores {
  std::vector<exact_real> worsts;  // distinct, ascending
  big_int denominator = 1;
  int rank(const exact_real& w) const {
    return static_cast<int>(std::lower_bound(worsts.begin(), worsts.end(), w) - worsts.begin());
  }
  __int128 scaled(const rational& m) const {
    const rational v = m * denominator;
    REQUIRE(boost::multiprecision::denominator(v) == 1);
    return boost::multiprecision::numerator(v).convert_to<__int128>();
  }
};

integer_scores integers_of(std::span<const scored_pool> pools) {
  integer_scores out;
  for (const scored_pool& p : pools)
    for (const scored_code& c : p.codes) {
      out.worsts.push_back(c.worst);
      const big_int d = boost::multiprecision::denominator(c.mean);
      out.denominator = out.denominator / boost::multiprecision::gcd(out.denominator, d) * d;
    }
  std::sort(out.worsts.begin(), out.worsts.end());
  out.worsts.erase(std::unique(out.worsts.begin(), out.worsts.end()), out.worsts.end());
  REQUIRE(out.denominator < big_int(1) << 96);
  return out;
}

/// Whether the codes (0/1 strings of one length) are a repeated family as docs/design.md
/// defines it: for some k > 1 with length / k >= roots_from, every code is its first
/// length / k symbols written k times, and those roots keep min_distance. On strings,
/// independently of the library's periods.
bool brute_repeat(const std::vector<std::string>& codes, int roots_from, int min_distance) {
  if (roots_from <= 0 || codes.empty()) return false;
  const std::size_t n = codes.front().size();
  for (std::size_t k = 2; k <= n; ++k) {
    if (n % k != 0 || static_cast<int>(n / k) < roots_from) continue;
    bool all = true;
    std::vector<std::string> roots;
    for (const std::string& c : codes) {
      const std::string root = c.substr(0, n / k);
      std::string repeated;
      for (std::size_t r = 0; r < k; ++r) repeated += root;
      all = all && repeated == c;
      roots.push_back(root);
    }
    if (!all) continue;
    bool apart = true;
    for (std::size_t a = 0; a < roots.size(); ++a)
      for (std::size_t b = a + 1; b < roots.size(); ++b)
        apart = apart && (min_distance <= 1 || string_distance(roots[a], roots[b]) >= min_distance);
    if (apart) return true;
  }
  return false;
}

/// Every family of every pool, by listing all N-subsets.
std::vector<brute_class> brute_families(std::span<const scored_pool> pools, const family_query& q) {
  const integer_scores ints = integers_of(pools);
  struct entry {
    big_int ties = 0;
    std::vector<int> shown;  // positions in candidate order, ascending
  };
  std::map<std::tuple<int, __int128, int>, entry> classes;
  std::map<std::tuple<int, __int128, int>, const scored_pool*> pool_of;
  std::map<const scored_pool*, std::vector<const scored_code*>> ordered;
  for (const scored_pool& pool : pools) {
    const std::size_t n = pool.codes.size(), k = static_cast<std::size_t>(q.ncodes);
    if (n < k) continue;
    std::vector<const scored_code*>& order = ordered[&pool];
    for (const scored_code& c : pool.codes) order.push_back(&c);
    std::sort(order.begin(), order.end(), [](auto* a, auto* b) { return shown_order(*a, *b); });
    std::vector<int> rank(n);
    std::vector<__int128> mean(n);
    std::vector<std::string> text(n);
    for (std::size_t i = 0; i < n; ++i) {
      rank[i] = ints.rank(order[i]->worst);
      mean[i] = ints.scaled(order[i]->mean);
      text[i] = to_bits(order[i]->bits, pool.length);
    }
    std::vector<int> pick(k);
    std::function<void(std::size_t, std::size_t)> choose = [&](std::size_t depth,
                                                               std::size_t from) {
      if (depth == k) {
        int worst = 0;
        __int128 sum = 0;
        for (std::size_t a = 0; a < k; ++a) {
          const int i = pick[a];
          worst = std::max(worst, rank[static_cast<std::size_t>(i)]);
          sum += mean[static_cast<std::size_t>(i)];
          for (std::size_t b = a + 1; b < k; ++b) {
            const int j = pick[b];
            if (q.constant_weight && order[static_cast<std::size_t>(i)]->weight() !=
                                         order[static_cast<std::size_t>(j)]->weight())
              return;
            if (q.min_distance > 1 &&
                string_distance(text[static_cast<std::size_t>(i)],
                                text[static_cast<std::size_t>(j)]) < q.min_distance)
              return;
            if (q.compatible && !q.compatible(*order[static_cast<std::size_t>(i)],
                                              *order[static_cast<std::size_t>(j)]))
              return;
          }
        }
        if (q.repeat_roots_from > 0) {
          std::vector<std::string> chosen;
          for (std::size_t a = 0; a < k; ++a) chosen.push_back(text[static_cast<std::size_t>(pick[a])]);
          if (brute_repeat(chosen, q.repeat_roots_from, q.min_distance)) return;
        }
        const auto key = std::make_tuple(worst, sum, pool.length);
        entry& e = classes[key];
        pool_of[key] = &pool;
        if (e.ties == 0 || pick < e.shown)
          e.shown = pick;  // pick is ascending: lexicographic order
        e.ties += 1;
        return;
      }
      for (std::size_t i = from; i + (k - depth) <= n; ++i) {
        pick[depth] = static_cast<int>(i);
        choose(depth + 1, i + 1);
      }
    };
    choose(0, 0);
  }
  std::vector<brute_class> out;
  for (const auto& [key, e] : classes) {
    brute_class c;
    c.worst = ints.worsts[static_cast<std::size_t>(std::get<0>(key))];
    c.mean = rational(big_int(std::get<1>(key))) / (ints.denominator * q.ncodes);
    c.length = std::get<2>(key);
    c.ties = e.ties;
    for (int i : e.shown) c.shown.push_back(*ordered[pool_of[key]][static_cast<std::size_t>(i)]);
    out.push_back(std::move(c));
  }
  std::sort(out.begin(), out.end(), key_less{});  // the integer keys already sort this way
  return out;
}

/// The classes no other class dominates: with the classes sorted by (worst, mean, length),
/// p is dominated exactly when an earlier class has mean <= p.mean and length <= p.length.
std::vector<brute_class> brute_front(const std::vector<brute_class>& sorted) {
  std::vector<brute_class> front;
  std::map<int, rational> least_mean;  // over the classes seen so far, by length
  for (const brute_class& p : sorted) {
    bool dominated = false;
    for (const auto& [length, mean] : least_mean)
      if (length <= p.length && mean <= p.mean) dominated = true;
    if (!dominated) front.push_back(p);
    auto [it, fresh] = least_mean.emplace(p.length, p.mean);
    if (!fresh && p.mean < it->second) it->second = p.mean;
  }
  return front;
}

/// Ties must be exact when said so (capped at `tie_limit` when counting with a limit), and a
/// lower bound of at least 1 (the family shown) otherwise.
void check_same(const std::vector<family>& got, const std::vector<brute_class>& expected,
                std::uint64_t tie_limit = 0) {
  REQUIRE(got.size() == expected.size());
  for (std::size_t k = 0; k < got.size(); ++k) {
    CAPTURE(k);
    CHECK(got[k].worst == expected[k].worst);
    CHECK(got[k].mean == expected[k].mean);
    CHECK(got[k].length == expected[k].length);
    if (tie_limit > 0) {
      CHECK(got[k].ties == std::min(expected[k].ties, big_int(tie_limit)));
      CHECK(got[k].ties_exact == (expected[k].ties < tie_limit));
    } else if (got[k].ties_exact) {
      CHECK(got[k].ties == expected[k].ties);
    } else {
      CHECK(got[k].ties >= 1);
      CHECK(got[k].ties <= expected[k].ties);
    }
    REQUIRE(got[k].codes.size() == expected[k].shown.size());
    for (std::size_t i = 0; i < got[k].codes.size(); ++i)
      CHECK(got[k].codes[i].bits == expected[k].shown[i].bits);
  }
}

void check_against_brute_force(std::span<const scored_pool> pools, const family_query& q) {
  CAPTURE(q.ncodes);
  CAPTURE(q.top);
  CAPTURE(q.constant_weight);
  CAPTURE(q.min_distance);
  const std::vector<brute_class> all = brute_families(pools, q);
  const family_ranking ranking = rank_families(pools, q, run_control{});
  CHECK(ranking.complete);
  std::vector<brute_class> top(all.begin(),
                               all.begin() + std::min<std::ptrdiff_t>(q.top, std::ssize(all)));
  check_same(ranking.ranked, top);
  check_same(ranking.pareto, brute_front(all));
  if (q.pairwise()) {
    // Exact counts on request, and a limit that caps them.
    family_query counted = q;
    counted.count_ties = true;
    const family_ranking exact = rank_families(pools, counted, run_control{});
    for (const family& f : exact.ranked) CHECK(f.ties_exact);
    check_same(exact.ranked, top);
    check_same(exact.pareto, brute_front(all));
    counted.tie_limit = 2;
    const family_ranking capped = rank_families(pools, counted, run_control{});
    check_same(capped.ranked, top, 2);
    check_same(capped.pareto, brute_front(all), 2);
  } else {
    for (const family& f : ranking.ranked) CHECK(f.ties_exact);
  }
  if (!q.pairwise() && !all.empty() && q.repeat_roots_from == 0) {
    // families_with_worst and best_mean, by counting the listed subsets.
    const exact_real& w = all.front().worst;
    big_int with_worst = 0;
    rational least = all.front().mean;
    for (const brute_class& c : all) least = std::min(least, c.mean);
    big_int with_least = 0;
    for (const brute_class& c : all) {
      if (c.worst == w) with_worst += c.ties;
      if (c.mean == least) with_least += c.ties;
    }
    CHECK(families_with_worst(pools, q, w) == with_worst);
    const mean_optimum m = best_mean(pools, q);
    CHECK(m.mean == least);
    CHECK(m.ties == with_least);
  }
}

scored_code synthetic(const char* bits, exact_real worst, rational mean) {
  return {from_bits(bits), static_cast<int>(std::string_view(bits).size()), std::move(worst),
          std::move(mean)};
}

}  // namespace

TEST_SUITE("family") {
  TEST_CASE("the distance test agrees with the cyclic distance of the bit strings") {
    // Against string rotations and character counts (search_test_util.hpp), on random codes
    // of 1..64 bits (the 64-bit mask and rotation included) and every threshold up to 6.
    std::mt19937_64 rng(20261218);
    int below = 0, tried = 0;
    for (int length = 1; length <= 64; ++length)
      for (int t = 0; t < 40; ++t) {
        const std::uint64_t mask =
            length == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << length) - 1;
        const std::uint64_t a = rng() & mask;
        // Half the pairs close: a with a few bits flipped and rotated.
        std::uint64_t b = rng() & mask;
        if (t % 2 == 0) {
          b = a;
          for (int f = static_cast<int>(rng() % 4); f > 0; --f)
            b ^= std::uint64_t{1} << (rng() % static_cast<std::uint64_t>(length));
          const int r = static_cast<int>(rng() % static_cast<std::uint64_t>(length));
          if (r > 0) b = ((b << r) | (b >> (length - r))) & mask;
        }
        const int d = string_distance(to_bits(a, length), to_bits(b, length));
        for (int threshold = 0; threshold <= 6; ++threshold) {
          CAPTURE(to_bits(a, length));
          CAPTURE(to_bits(b, length));
          CAPTURE(threshold);
          const bool is_below = beams::search::detail::cyclic_distance_below(a, b, length, threshold);
          CHECK(is_below == (d < threshold));
          below += is_below;
          ++tried;
        }
      }
    CHECK(below > tried / 5);
    CHECK(below < tried * 4 / 5);
  }

  TEST_CASE("the best family by (worst, mean) is not the first N codes in (worst, mean) order") {
    // A has the lowest worst but a high mean: {B, C} has the same worst as {A, B} and a lower mean.
    scored_pool pool{
        4,
        {synthetic("0111", rational(1), rational(10)), synthetic("0101", rational(2), rational(1)),
         synthetic("0011", rational(2), rational(1))}};
    family_query q;
    q.ncodes = 2;
    q.top = 3;
    const family_ranking r = rank_families(std::span(&pool, 1), q, run_control{});
    REQUIRE(r.ranked.size() == 2);
    CHECK(r.ranked[0].worst == exact_real(rational(2)));
    CHECK(r.ranked[0].mean == 1);
    CHECK(r.ranked[0].ties == 1);
    CHECK(r.ranked[1].mean == rational(11, 2));
    CHECK(r.ranked[1].ties == 2);  // {A, B} and {A, C} tie
    check_against_brute_force(std::span(&pool, 1), q);
  }

  TEST_CASE("ties are counted with binomial coefficients, not listed") {
    // 12 codes of one score: the only class has C(12, 5) = 792 families.
    std::vector<scored_code> codes;
    for (std::uint64_t bits : list_candidates(11, {1, 16, 1, 1}))
      if (codes.size() < 12)
        codes.push_back({bits, 11, exact_real(rational(7, 3)), rational(5, 2)});
    REQUIRE(codes.size() == 12);
    scored_pool pool{11, codes};
    family_query q;
    q.ncodes = 5;
    const family_ranking r = rank_families(std::span(&pool, 1), q, run_control{});
    REQUIRE(r.ranked.size() == 1);
    CHECK(r.ranked[0].ties == 792);
    CHECK(binomial(4000, 10) == big_int("285724311549297454912655319600"));  // no overflow
  }

  TEST_CASE(
      "random scores on real necklaces: ranking, ties, front, weights, distances match brute "
      "force") {
    std::mt19937 random(20240611);  // fixed seed: the same cases every run
    const std::vector<exact_real> worsts = {
        exact_real(rational(1)), exact_real(rational(3, 2)), exact_real(rational(2)),
        exact_real(rational(1), rational(1), 2), exact_real(rational(3))};
    const std::vector<rational> means = {rational(1), rational(2), rational(5, 2), rational(3),
                                         rational(7, 2)};
    const std::vector<run_limits> limits = {{1, 16, 1, 1}, {1, 16, 1, 2}, {1, 3, 1, 3}};
    for (int iteration = 0; iteration < 150; ++iteration) {
      CAPTURE(iteration);
      const run_limits lim = limits[random() % limits.size()];
      std::vector<scored_pool> pools;
      const int first = 7 + static_cast<int>(random() % 3),
                count = 1 + static_cast<int>(random() % 2);
      for (int length = first; length < first + count; ++length) {
        scored_pool pool{length, {}};
        for (std::uint64_t bits : list_candidates(length, lim)) {
          if (pool.codes.size() >= 16) break;
          pool.codes.push_back({bits, length, worsts[random() % 3 + (random() % 2) * 2],
                                means[random() % means.size()]});
        }
        pools.push_back(std::move(pool));
      }
      family_query q;
      q.ncodes = 1 + static_cast<int>(random() % 4);
      q.top = 1 + static_cast<int>(random() % 8);
      q.constant_weight = random() % 3 == 0;
      q.min_distance = std::vector<int>{0, 0, 2, 3}[random() % 4];
      if (random() % 3 == 0) {
        // An arbitrary symmetric edge predicate, standing for identification: pairs whose
        // bit patterns hash to a multiple of 3 are incompatible.
        q.compatible = [](const scored_code& a, const scored_code& b) {
          const std::uint64_t x = std::min(a.bits, b.bits), y = std::max(a.bits, b.bits);
          return (x * 7919 + y * 104729) % 3 != 0;
        };
      }
      check_against_brute_force(pools, q);
    }
  }

  TEST_CASE("repeated families (codes r^k of a family at a searched length) do not rank") {
    // Real necklaces of 3..8 bits hold the repeats (01)^2, (001)^2, (011)^2, (0111)^2, ...
    // Scores: a repeat gets its root's scores (as the engine gives the same signal), or random
    // ones (the rule is structural). Brute force over all subsets decides the expected ranks.
    std::mt19937 random(20261216);
    const std::vector<exact_real> worsts = {exact_real(rational(1)), exact_real(rational(2)),
                                            exact_real(rational(3))};
    const std::vector<rational> means = {rational(1), rational(2), rational(3)};
    int repeats_seen = 0;
    for (int iteration = 0; iteration < 120; ++iteration) {
      CAPTURE(iteration);
      const bool same_as_root = iteration % 2 == 0;
      const int first = 2 + static_cast<int>(random() % 3), last = first + 3 + static_cast<int>(random() % 2);
      std::vector<scored_pool> pools;
      std::map<std::string, std::pair<exact_real, rational>> scores;  // by root string
      for (int length = first; length <= last; ++length) {
        scored_pool pool{length, {}};
        for (std::uint64_t bits : list_candidates(length, {1, 16, 1, 2})) {
          if (pool.codes.size() >= 12) break;
          const std::string text = to_bits(bits, length);
          std::string root = text;  // the shortest period, on strings
          for (std::size_t p = 1; p < text.size(); ++p) {
            if (text.size() % p != 0) continue;
            std::string rep;
            while (rep.size() < text.size()) rep += text.substr(0, p);
            if (rep == text) {
              root = text.substr(0, p);
              break;
            }
          }
          std::pair<exact_real, rational> score{worsts[random() % 3], means[random() % 3]};
          if (same_as_root) {
            // Rotations of a root share its key: take the canonical one's score.
            std::string key = root;
            for (std::size_t r = 0; r < root.size(); ++r)
              key = std::min(key, root.substr(r) + root.substr(0, r));
            score = scores.emplace(key, score).first->second;
          }
          pool.codes.push_back({bits, length, score.first, score.second});
        }
        pools.push_back(std::move(pool));
      }
      family_query q;
      q.ncodes = 1 + static_cast<int>(random() % 3);
      q.top = 1 + static_cast<int>(random() % 10);
      q.constant_weight = random() % 4 == 0;
      q.min_distance = std::vector<int>{0, 0, 2, 3}[random() % 4];
      if (random() % 4 == 0)
        q.compatible = [](const scored_code& a, const scored_code& b) {
          return (std::min(a.bits, b.bits) * 31 + std::max(a.bits, b.bits)) % 5 != 0;
        };
      q.repeat_roots_from = first + static_cast<int>(random() % 2);
      check_against_brute_force(pools, q);
      // The rule removes something in some cases (the test would be empty otherwise).
      family_query all = q;
      all.repeat_roots_from = 0;
      all.top = 1000;
      family_query skipped = q;
      skipped.top = 1000;
      big_int with = 0, without = 0;
      for (const brute_class& c : brute_families(pools, all)) with += c.ties;
      for (const brute_class& c : brute_families(pools, skipped)) without += c.ties;
      if (without < with) ++repeats_seen;
    }
    CHECK(repeats_seen > 20);
  }

  TEST_CASE("the repeat predicate: periods, the root length and the roots' distance") {
    CHECK(beams::search::detail::code_period(from_bits("011101110111"), 12) == 4);
    CHECK(beams::search::detail::code_period(from_bits("0111"), 4) == 4);
    CHECK(beams::search::detail::code_period(from_bits("010101"), 6) == 2);
    const scored_code a{from_bits("00110011"), 8, exact_real(rational(1)), rational(1)},
        b{from_bits("01110111"), 8, exact_real(rational(1)), rational(1)},
        c{from_bits("01010101"), 8, exact_real(rational(1)), rational(1)},
        d{from_bits("00010111"), 8, exact_real(rational(1)), rational(1)};
    family_query q;
    CHECK_FALSE(beams::search::detail::is_repeat_family({&a, &b}, 8, q));  // repeats rank by default
    q.repeat_roots_from = 4;
    CHECK(beams::search::detail::is_repeat_family({&a, &b}, 8, q));      // (0011)^2 (0111)^2
    CHECK(beams::search::detail::is_repeat_family({&a, &c}, 8, q));      // (0011)^2 (01)^4: common k = 2
    CHECK_FALSE(beams::search::detail::is_repeat_family({&a, &d}, 8, q));  // 00010111 is not a repeat
    q.repeat_roots_from = 5;
    CHECK_FALSE(beams::search::detail::is_repeat_family({&a, &b}, 8, q));  // the root length 4 is not searched
    q.repeat_roots_from = 4;
    q.min_distance = 2;  // d(0011, 0111) = 1 < 2: the roots are no family, the repeat ranks
    CHECK_FALSE(beams::search::detail::is_repeat_family({&a, &b}, 8, q));
  }

  TEST_CASE(
      "exact engine scores: ranking and front match brute force (t1 != t0, runs of two zeros)") {
    const search_settings s = beams::search::testing::small_symbol_settings();
    bool complete = false;
    const std::vector<scored_pool> pools = score_pools(
        {6, 9}, to_run_limits(s.limits), to_ticks(s.limits), std::nullopt, run_control{}, complete);
    CHECK(complete);
    for (int n : {1, 2, 3, 4}) {
      family_query q;
      q.ncodes = n;
      q.top = 12;
      check_against_brute_force(pools, q);
      q.constant_weight = true;
      check_against_brute_force(pools, q);
      q.constant_weight = false;
      q.min_distance = 2;
      check_against_brute_force(pools, q);
    }
  }

  TEST_CASE("the key-count proof finds no clique only where brute force finds none") {
    // Synthetic pools of codes that each show a few of K keys and hold them and some more;
    // two codes clash when one shows a key the other holds. A third of the pools have a
    // planted clique as tight as the proof's bounds allow: its codes show disjoint blocks
    // that fill the keys, except c keys that they all hold and a filler code shows.
    using key_sets = std::vector<std::set<int>>;
    auto proves = [](const key_sets& shown, const key_sets& held, std::size_t need) {
      std::vector<scored_code> codes(shown.size());
      std::vector<const scored_code*> members;
      for (std::size_t v = 0; v < codes.size(); ++v) {
        codes[v] = {v + 1, 16, exact_real(rational(0)), rational(0)};
        members.push_back(&codes[v]);
      }
      family_query q;
      q.ncodes = static_cast<int>(need);
      q.conflicts = [&](const scored_code& c) {
        conflict_keys out;
        for (int k : shown[c.bits - 1]) out.shown.push_back(static_cast<std::uint64_t>(k) + 1);
        for (int k : held[c.bits - 1]) out.held.push_back(static_cast<std::uint64_t>(k) + 1);
        return out;
      };
      return beams::search::detail::key_count_proves_clique_free(
          beams::search::detail::order_pool(16, members), q, need);
    };
    // The tightest case alone: N codes that show K / N keys each and hold only those.
    for (std::size_t need = 2; need <= 6; ++need) {
      key_sets alone(need);
      for (std::size_t m = 0; m < need; ++m)
        for (int k = 0; k < 3; ++k) alone[m].insert(static_cast<int>(3 * m) + k);
      CHECK_FALSE(proves(alone, alone, need));
    }
    // A pool whose counts prune nothing: 140 codes showing one of 7 keys each (a complete
    // 7-partite graph, 20^7 cliques of 7 codes, none of 8) and 980 codes that clash with
    // everything. The proof gives up at its node limit instead of listing them all.
    {
      key_sets shown, held;
      for (int r = 0; r < 140; ++r) shown.push_back({r % 7}), held.push_back({r % 7});
      std::set<int> all, heavy;
      for (int k = 0; k < 47; ++k) all.insert(k);
      for (int k = 7; k < 47; ++k) heavy.insert(k);
      for (int h = 0; h < 980; ++h) shown.push_back(heavy), held.push_back(all);
      CHECK_FALSE(proves(shown, held, 8));
    }
    std::mt19937 rng(20261224);
    int empty = 0, planted = 0;
    for (int trial = 0; trial < 400; ++trial) {
      const int keys = 10 + trial % 15;
      const std::size_t need = 2 + static_cast<std::size_t>(trial % 5);
      const int n = 16 + trial % 70;
      key_sets shown(static_cast<std::size_t>(n)), held(shown.size());
      for (std::size_t v = 0; v < shown.size(); ++v) {
        const int count = 2 + static_cast<int>(rng() % 4);
        while (static_cast<int>(shown[v].size()) < count)
          shown[v].insert(static_cast<int>(rng() % static_cast<unsigned>(keys)));
        held[v] = shown[v];
        for (int k = 0; k < keys; ++k)
          if (rng() % 3 == 0) held[v].insert(k);
      }
      const int common = trial % 4;
      const bool plant = trial % 3 == 0 && keys - common >= static_cast<int>(need) &&
                         static_cast<std::size_t>(n) > need;
      if (plant) {
        ++planted;
        for (std::size_t m = 0; m <= need; ++m) shown[m].clear(), held[m].clear();
        for (int k = 0; k < common; ++k) shown[need].insert(k), held[need].insert(k);
        for (int k = common; k < keys; ++k) {
          const std::size_t m = static_cast<std::size_t>(k - common) % need;
          shown[m].insert(k), held[m].insert(k);
        }
        for (std::size_t m = 0; m < need; ++m)
          for (int k = 0; k < common; ++k) held[m].insert(k);
      }
      auto clash = [&](std::size_t a, std::size_t b) {
        for (int k : shown[a])
          if (held[b].count(k)) return true;
        for (int k : shown[b])
          if (held[a].count(k)) return true;
        return false;
      };
      // Brute force: is there a set of `need` codes, no two clashing?
      const bool clique = beams::search::testing::has_clique(
          shown.size(), need, [&](std::size_t a, std::size_t b) { return !clash(a, b); });
      const bool proof = proves(shown, held, need);
      CAPTURE(trial);
      CAPTURE(keys);
      CAPTURE(need);
      if (plant) CHECK(clique);
      // These pools are below the proof's row and node limits: it settles each one.
      CHECK(proof == !clique);
      empty += clique ? 0 : 1;
    }
    CHECK(planted > 100);
    CHECK(empty > 100);
  }

  TEST_CASE("the graph's core, truss and rows match brute force, sparse rows and dense") {
    // 3000 codes (n / 32 = 93: rows of fewer neighbours are lists, the others bit rows).
    // Conflict keys, when on, refuse most pairs (a sparse screen: lists); the edge predicate
    // keeps a pseudo-random share of what is left: larger for hubs and for the last codes
    // (which gain most of their neighbours from below), most among the last codes (a
    // cluster), nearly none for every 13th code (the peeling's); the last 100 codes form a
    // clique alone (their rows start as lists and become bit rows as the lower codes join
    // them). Against every pair asked here and the core peeled here.
    const std::size_t n = 3000;
    std::vector<scored_code> codes(n);
    std::vector<const scored_code*> members;
    for (std::size_t v = 0; v < n; ++v) {
      codes[v] = {v + 1, 16, exact_real(rational(0)), rational(0)};
      members.push_back(&codes[v]);
    }
    auto mix = [](std::uint64_t x) {
      x += 0x9e3779b97f4a7c15u;
      x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9u;
      x = (x ^ (x >> 27)) * 0x94d049bb133111ebu;
      return x ^ (x >> 31);
    };
    auto edge = [&](std::uint64_t a, std::uint64_t b, std::uint64_t share) {
      const std::uint64_t lo = std::min(a, b), hi = std::max(a, b);
      return mix(lo * 8192 + hi) % 1000 < share;
    };
    // The clique's codes show a key of their own and hold it and every other code's: the
    // screen refuses them with every code outside the clique, whose rows then start as lists.
    // The others hold keys unevenly (2 id + key), so that a pair is refused by a's shown key
    // alone, by b's alone, or by both: a screen that ORs only some of a row's key sets fails.
    auto key_of = [](std::uint64_t id) { return id > 2900 ? id : id % 61; };
    auto holds = [](std::uint64_t id, std::uint64_t key) {
      return id > 2900 ? key == id || key < 61 : key < 61 && (2 * id + key) % 61 > 8;
    };
    auto clash = [&](std::uint64_t a, std::uint64_t b) {
      return key_of(a) == key_of(b) || holds(b, key_of(a)) || holds(a, key_of(b));
    };
    for (const bool screened : {true, false}) {
      // The last need: the clique of the last 100 codes (degree 99) is its core, and only
      // with every row's count exact, both halves.
      for (const std::size_t need : std::initializer_list<std::size_t>{3, 5, 8, 100}) {
        const std::uint64_t share = screened ? 100 : 30;  // per mille of the pairs left
        family_query q;
        q.ncodes = static_cast<int>(need);
        q.key_count_proof = false;
        auto unrefused = [&](const scored_code& a, const scored_code& b) {
          if (std::max(a.bits, b.bits) > 2900) return std::min(a.bits, b.bits) > 2900;  // clique
          if (a.bits % 13 == 0 || b.bits % 13 == 0) return edge(a.bits, b.bits, 1);  // peeled
          if (std::min(a.bits, b.bits) > 2700) return edge(a.bits, b.bits, 600);    // cluster
          const bool hub = a.bits % 97 == 0 || b.bits % 97 == 0 || std::max(a.bits, b.bits) > 2700;
          return edge(a.bits, b.bits, hub ? 6 * share : share);
        };
        q.compatible = [&](const scored_code& a, const scored_code& b) {
          // The keys are a certificate: screened, they refuse exactly the clashes.
          return !(screened && clash(a.bits, b.bits)) && unrefused(a, b);
        };
        // Screened, the keys decide: a pair they leave is asked only the rest, so a pair the
        // screen fails to refuse becomes an edge, and one it refuses wrongly is lost.
        if (screened) q.compatible_unrefused = unrefused;
        if (screened)
          q.conflicts = [&](const scored_code& c) {
            conflict_keys k;
            k.shown.push_back(key_of(c.bits) + 1);
            k.held.push_back(key_of(c.bits) + 1);
            for (std::uint64_t key = 0; key < 61; ++key)
              if (key != key_of(c.bits) && holds(c.bits, key)) k.held.push_back(key + 1);
            return k;
          };
        const auto pool = beams::search::detail::order_pool(16, members);
        // Brute force: every pair, then the core.
        std::vector<std::vector<std::size_t>> adjacent(n);
        std::size_t edges = 0;
        for (std::size_t a = 0; a < n; ++a)
          for (std::size_t b = a + 1; b < n; ++b) {
            const scored_code& x = *pool.codes[a];
            const scored_code& y = *pool.codes[b];
            if (!q.compatible(x, y)) continue;
            adjacent[a].push_back(b), adjacent[b].push_back(a);
            ++edges;
          }
        std::vector<bool> alive(n, true);
        for (bool changed = true; changed;) {
          changed = false;
          for (std::size_t v = 0; v < n; ++v) {
            if (!alive[v]) continue;
            const auto live = std::count_if(adjacent[v].begin(), adjacent[v].end(),
                                            [&](std::size_t u) { return alive[u]; });
            if (static_cast<std::size_t>(live) + 1 < need) alive[v] = false, changed = true;
          }
        }
        // The truss: an edge of the core in fewer than need - 2 triangles of the edges left
        // goes, until none does; then a vertex with fewer than need - 1 edges left.
        std::vector<std::vector<char>> kept_edge(n, std::vector<char>(n, 0));
        std::size_t core_edges = 0;
        for (std::size_t a = 0; a < n; ++a)
          for (std::size_t b : adjacent[a])
            if (alive[a] && alive[b]) kept_edge[a][b] = 1, core_edges += a < b;
        for (bool changed = true; changed;) {
          changed = false;
          for (std::size_t a = 0; a < n; ++a)
            for (std::size_t b : adjacent[a]) {
              if (b < a || !kept_edge[a][b]) continue;
              std::size_t triangles = 0;
              for (std::size_t w : adjacent[a]) triangles += kept_edge[a][w] && kept_edge[b][w];
              if (triangles + 2 < need) kept_edge[a][b] = kept_edge[b][a] = 0, changed = true;
            }
        }
        auto rows_of = [&](auto&& edge_kept) {
          std::vector<std::pair<int, std::vector<int>>> out;
          for (std::size_t v = 0; v < n; ++v) {
            std::vector<int> after;
            std::size_t degree = 0;
            for (std::size_t u : adjacent[v])
              if (edge_kept(v, u)) {
                ++degree;
                if (u > v) after.push_back(static_cast<int>(u));
              }
            if (degree + 1 < need) continue;
            std::sort(after.begin(), after.end());
            out.emplace_back(static_cast<int>(v), std::move(after));
          }
          return out;
        };
        const auto expected =
            rows_of([&](std::size_t a, std::size_t b) { return alive[a] && alive[b]; });
        const auto truss =
            rows_of([&](std::size_t a, std::size_t b) { return kept_edge[a][b] != 0; });
        std::size_t truss_edges = 0;
        for (const auto& row : truss) truss_edges += row.second.size();
        std::size_t short_rows = 0, long_rows = 0;
        for (std::size_t v = 0; v < n; ++v)
          (adjacent[v].size() <= n / 32 ? short_rows : long_rows) += 1;
        CAPTURE(screened);
        CAPTURE(need);
        CAPTURE(edges);
        // Vertices of both kinds (at most n / 32 neighbours: a list unless its screened
        // candidates were more), and a core that peeling shrank but did not empty. The
        // graphs are sparse enough to be peeled to their truss (their edges as lists take no
        // more than a bit matrix), and the truss is checked with that peeling off too.
        CHECK(short_rows > 100);
        CHECK(long_rows > 100);
        CHECK(expected.size() > 20);
        CHECK(expected.size() < n);
        CAPTURE(core_edges);
        CAPTURE(truss_edges);
        // Peeling removes edges but for the clique alone, whose edges lie in exactly need - 2
        // triangles each (the least the truss keeps).
        if (need < 100) CHECK(truss_edges < core_edges);
        CHECK(beams::search::detail::compatibility_core(pool, q, need) == truss);
        family_query core_only = q;
        core_only.truss_peeling = false;
        CHECK(beams::search::detail::compatibility_core(pool, core_only, need) == expected);
      }
    }
  }

  TEST_CASE("local sets and roots' bounds visit what the plain search visits; the truss agrees") {
    // 3000 codes whose graph is sparse (rows listed) and holds 4-cliques only in a cluster
    // of 200 codes (a fifth of their pairs, rows still listed, some made bit rows by hubs):
    // the search branches inside local sets, several levels deep. Ranks, front, exact tie
    // counts and the node count must equal those of the search on the pool-wide sets; the
    // search on the graph peeled to its truss must find the same from fewer nodes.
    const std::size_t n = 3000;
    std::vector<scored_code> codes(n);
    auto mix = [](std::uint64_t x) {
      x += 0x9e3779b97f4a7c15u;
      x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9u;
      x = (x ^ (x >> 27)) * 0x94d049bb133111ebu;
      return x ^ (x >> 31);
    };
    const std::vector<exact_real> worsts = {exact_real(rational(1)), exact_real(rational(2)),
                                            exact_real(rational(3))};
    scored_pool pool{16, {}};
    for (std::size_t v = 0; v < n; ++v)
      pool.codes.push_back({v + 1, 16, worsts[mix(v) % 3], rational(1 + mix(v + n) % 40, 7)});
    auto edge = [&](std::uint64_t a, std::uint64_t b, std::uint64_t share) {
      return mix(std::min(a, b) * 8192 + std::max(a, b)) % 10000 < share;
    };
    for (const int need : {3, 4, 5}) {
      family_query q;
      q.ncodes = need;
      q.top = 12;
      q.count_ties = true;
      q.compatible = [&](const scored_code& a, const scored_code& b) {
        const bool cluster = a.bits > n - 200 && b.bits > n - 200;
        const bool hub = a.bits % 101 == 0 || b.bits % 101 == 0;
        return edge(a.bits, b.bits, cluster ? 2000 : hub ? 400 : 30);
      };
      // Unpeeled: the truss leaves too little to branch on in local sets. Peeled, the same
      // results from fewer nodes (most edges go, the cluster's stay).
      q.truss_peeling = false;
      family_query peeled = q;
      peeled.truss_peeling = true;
      family_query plain = q;
      plain.local_sets = false;
      // The roots' bounds read from their level's cache or computed at each root: the same
      // decisions, so the same nodes and local sets (a cut on >= for > or a local set left
      // uncounted fails below; identified_test.cpp checks the floor bound on real pools).
      family_query each_root = q;
      each_root.root_bounds = false;
      const family_ranking with = rank_families(std::span(&pool, 1), q, run_control{});
      const family_ranking without = rank_families(std::span(&pool, 1), plain, run_control{});
      run_control one_thread;
      one_thread.threads = 1;
      const family_ranking at_roots = rank_families(std::span(&pool, 1), each_root, one_thread);
      const family_ranking truss = rank_families(std::span(&pool, 1), peeled, run_control{});
      CAPTURE(need);
      CHECK(with.complete);
      CHECK(with.local_sets > 100);
      CHECK(without.local_sets == 0);
      CHECK(with.nodes == without.nodes);
      CHECK(at_roots.nodes == with.nodes);
      CHECK(at_roots.local_sets == with.local_sets);
      CHECK(truss.nodes < with.nodes);
      for (const auto& [x, y] :
           {std::pair(&with.ranked, &without.ranked), std::pair(&with.pareto, &without.pareto),
            std::pair(&with.ranked, &at_roots.ranked), std::pair(&with.pareto, &at_roots.pareto),
            std::pair(&with.ranked, &truss.ranked), std::pair(&with.pareto, &truss.pareto)}) {
        REQUIRE(x->size() == y->size());
        REQUIRE_FALSE(x->empty());
        for (std::size_t k = 0; k < x->size(); ++k) {
          CHECK((*x)[k].worst == (*y)[k].worst);
          CHECK((*x)[k].mean == (*y)[k].mean);
          CHECK((*x)[k].ties == (*y)[k].ties);
          REQUIRE((*x)[k].codes.size() == (*y)[k].codes.size());
          for (std::size_t i = 0; i < (*x)[k].codes.size(); ++i)
            CHECK((*x)[k].codes[i].bits == (*y)[k].codes[i].bits);
        }
      }
    }
  }

  TEST_CASE("the default BeAMS pools: ranking and front match brute force") {
    bool complete = false;
    const receiver_limits beams_limits;
    const std::vector<scored_pool> pools =
        score_pools({8, 12}, to_run_limits(beams_limits), to_ticks(beams_limits), std::nullopt,
                    run_control{}, complete);
    for (int n : {2, 3, 5}) {
      family_query q;
      q.ncodes = n;
      q.top = 15;
      check_against_brute_force(pools, q);
    }
  }

  TEST_CASE("search results are identical for any thread count") {
    search_settings s;
    s.query.ncodes = 4;
    s.query.top = 20;
    s.lengths = length_range{8, 16};
    run_control one, two;
    one.threads = 1;
    two.threads = 2;
    CHECK(search_json(run_search(s, one)).dump() == search_json(run_search(s, two)).dump());
    s.query.min_distance = 3;
    s.lengths = length_range{10, 14};
    CHECK(search_json(run_search(s, one)).dump() == search_json(run_search(s, two)).dump());
  }

  TEST_CASE("the default length range runs from the shortest length with N candidates to 2N+2") {
    const run_limits runs = to_run_limits(receiver_limits{});
    family_query q;
    q.ncodes = 6;
    CHECK(default_lengths(q, runs).from == 8);  // 7 has 4 candidates, 8 has 7
    CHECK(default_lengths(q, runs).to == 14);
    q.constant_weight = true;
    CHECK(default_lengths(q, runs).from > 8);
  }

  TEST_CASE("identified, the default lengths go on while the codes identified alone fit") {
    // The report's limits and bits, identified from 1 degree at 10 rev/s (25000/9 ticks). A
    // code alone is identified from W when its widest gap-burst-gap lasts at most W (docs/
    // design.md section 4), computed here from the bit string; its count per length, over
    // the enumerated candidates, must fit the clique search at the last length and not at
    // the next.
    const receiver_limits limits;
    const run_limits runs = to_run_limits(limits);
    const symbol_ticks d = to_ticks(limits);
    const rational from(25000, 9);
    const candidate_filter alone = [&](std::uint64_t bits, int length) {
      const std::string s = to_bits(bits, length);
      if (s.find('0') == std::string::npos || s.find('1') == std::string::npos) return false;
      const std::string twice = s + s + s;
      ticks widest = 0;
      for (std::size_t i = s.size(); i < 2 * s.size(); ++i) {
        if (twice[i] != '1' || twice[i - 1] != '0') continue;  // a burst starts at i
        std::size_t b = i, g0 = i, g1;
        while (twice[b] == '1') ++b;
        while (twice[g0 - 1] == '0') --g0;
        for (g1 = b; twice[g1] == '0'; ++g1) {
        }
        widest = std::max(widest, static_cast<ticks>(i - g0) * d.t0 +
                                      static_cast<ticks>(b - i) * d.t1 +
                                      static_cast<ticks>(g1 - b) * d.t0);
      }
      return rational(widest) <= from;
    };
    auto count = [&](int length) {
      std::uint64_t n = 0;
      for_each_candidate(length, runs, [&](std::uint64_t bits) {
        n += alone(bits, length) ? 1 : 0;
        return true;
      });
      return n;
    };
    family_query q;
    q.ncodes = 5;
    const length_range r = default_lengths(q, runs, alone);
    CHECK(r.from == default_lengths(q, runs).from);
    CHECK(count(r.to) <= max_default_vertices);
    CHECK(count(r.to + 1) > max_default_vertices);
    CHECK(r.to > 2 * q.ncodes + 2);  // past the report's 2N+2
    // The library's own test of a code alone gives the same lengths.
    const identification_constraint c(from, d);
    const length_range by_library = default_lengths(
        q, runs, [&](std::uint64_t bits, int length) { return c.admits(bits, length); });
    CHECK(by_library.to == r.to);
    // A stop already raised does not cut the count short: the same lengths (a count that
    // stopped took them on to 64 bits, and the search then refused them as too many).
    const std::atomic<bool> stopped{true};
    run_control stopping;
    stopping.stop = &stopped;
    const length_range despite_stop = default_lengths(
        q, runs, [&](std::uint64_t bits, int length) { return c.admits(bits, length); },
        stopping);
    CHECK(despite_stop.from == r.from);
    CHECK(despite_stop.to == r.to);
    const std::string why = default_lengths_reason(q, runs, alone, r);
    CHECK(why.find(fmt::format("length {} has more than {} codes identified alone (of {} "
                               "candidates)",
                               r.to + 1, max_default_vertices, count_candidates(r.to + 1, runs))) !=
          std::string::npos);
  }

  TEST_CASE("the proof's reach names the lengths searched and why they stop") {
    // No run limits, every code kept: 2^L / L necklaces; the reason names the first length
    // past the clique search's size, with its candidate count by brute force.
    const run_limits runs{1, max_length, 1, max_length};
    family_query q;
    q.ncodes = 6;
    const candidate_filter every = [](std::uint64_t, int) { return true; };
    const length_range r = default_lengths(q, runs, every);
    CHECK(beams::search::testing::brute_candidates(r.to, runs).size() <= max_default_vertices);
    const std::size_t next = beams::search::testing::brute_candidates(r.to + 1, runs).size();
    CHECK(next > max_default_vertices);
    const std::string why = default_lengths_reason(q, runs, every, r);
    CHECK(why.find(fmt::format("length {} has more than {} codes identified alone (of {} "
                               "candidates)",
                               r.to + 1, max_default_vertices, next)) != std::string::npos);
    CHECK(default_lengths_reason(q, runs, {}, default_lengths(q, runs))
              .find(fmt::format("2N+2 = {} bits", 2 * q.ncodes + 2)) != std::string::npos);
    // A search states exactly the lengths it searched, in text and JSON.
    search_settings s;
    s.query.ncodes = 3;
    s.lengths = length_range{6, 9};
    const search_result res = run_search(s, run_control{});
    CHECK(res.reach_reason == "the lengths asked for");
    CHECK(search_text(res).find("proof reach: covers lengths 6..9 only; nothing is claimed for "
                                "longer codes (the lengths stop there: the lengths asked for") !=
          std::string::npos);
    const json j = search_json(res);
    CHECK(j.at("proof_lengths").at(0).number_text() == "6");
    CHECK(j.at("proof_lengths").at(1).number_text() == "9");
    CHECK(j.at("proof_lengths_stop").as_string() == res.reach_reason);
    // Identified, the default lengths' reason names --length-range, spelt as a flag in the
    // text and the JSON (not the library's marked key).
    search_settings identified = beams::search::testing::small_symbol_settings();
    identified.query.ncodes = 3;
    identified.window = window_range{rational(13), rational(25)};
    identified.identify_from = rational(13);
    const search_result by_default = run_search(identified, run_control{});
    CHECK(by_default.reach_reason.find(param("length_range")) != std::string::npos);
    for (const std::string& out :
         {search_text(by_default), search_json(by_default).at("proof_lengths_stop").as_string()}) {
      CHECK(out.find("longer lengths are searched when asked for (--length-range)") !=
            std::string::npos);
      CHECK(out.find('\x1e') == std::string::npos);
      CHECK(out.find('\x1f') == std::string::npos);
    }
  }

  TEST_CASE("a stop request or an exhausted clique budget gives a partial result, said so") {
    std::atomic<bool> stop{true};
    run_control control;
    control.stop = &stop;
    search_settings s;
    s.query.ncodes = 3;
    const search_result r = run_search(s, control);
    CHECK(r.partial);
    CHECK(r.partial_reason.find("interrupted") != std::string::npos);
    s.query.min_distance = 2;
    s.query.clique_budget = 10;
    const search_result b = run_search(s, run_control{});
    CHECK(b.partial);
    CHECK(b.partial_reason.find("clique search stopped") != std::string::npos);
  }

  TEST_CASE("an interrupted clique search returns feasible families, not proven optimal") {
    // A budget that stops the search part way (as Ctrl-C does): every family it returns must
    // still meet the constraints, with its scores those of its codes.
    search_settings s;
    s.query.ncodes = 8;
    s.query.min_distance = 3;
    s.query.top = 5;
    s.lengths = length_range{14, 16};
    const search_result full = run_search(s, run_control{});
    CHECK_FALSE(full.partial);
    const std::uint64_t nodes = full.families.nodes;
    REQUIRE(nodes > 40);
    for (std::uint64_t budget : {nodes / 20, nodes / 4, nodes / 2, nodes - 1}) {
      CAPTURE(budget);
      s.query.clique_budget = budget;
      const search_result r = run_search(s, run_control{});
      CHECK(r.partial);
      CHECK(r.partial_reason.find("not proven optimal") != std::string::npos);
      for (const family& f : r.families.ranked) {
        REQUIRE(f.codes.size() == 8);
        exact_real worst = f.codes[0].worst;
        rational sum = 0;
        for (std::size_t a = 0; a < f.codes.size(); ++a) {
          if (f.codes[a].worst > worst) worst = f.codes[a].worst;
          sum += f.codes[a].mean;
          for (std::size_t b = a + 1; b < f.codes.size(); ++b)
            CHECK(string_distance(to_bits(f.codes[a].bits, f.length),
                                  to_bits(f.codes[b].bits, f.length)) >= 3);
        }
        CHECK(worst == f.worst);
        CHECK(sum / 8 == f.mean);
      }
    }
  }

  TEST_CASE("pairwise searches too large for the clique graph are refused before scoring") {
    // 36-bit codes: hundreds of thousands of candidates, far above the graph's limit. The
    // stop flag is raised, so scoring would end at once and return a partial result instead of
    // the refusal: the refusal therefore comes before any scoring.
    std::atomic<bool> stop{true};
    run_control control;
    control.stop = &stop;
    search_settings s;
    s.query.ncodes = 6;
    s.query.min_distance = 3;
    s.lengths = length_range{36, 36};
    CHECK_THROWS_WITH_AS(run_search(s, control),
                         doctest::Contains("the clique search takes at most"), input_error);
    // Constant weight at long default lengths: the candidate limit is checked from the
    // exact counts before any weight class is enumerated.
    search_settings w;
    w.query.ncodes = 26;
    w.query.constant_weight = true;
    CHECK_THROWS_WITH_AS(run_search(w, control), doctest::Contains("narrow"), input_error);
  }

  TEST_CASE("bad search input is refused with one line naming it") {
    search_settings s;
    s.query.ncodes = 0;
    CHECK_THROWS_WITH_AS(run_search(s, run_control{}), doctest::Contains("invalid ncodes 0"),
                         input_error);
    s.query.ncodes = 40;
    s.lengths = length_range{12, 12};
    CHECK_THROWS_WITH_AS(run_search(s, run_control{}),
                         doctest::Contains("only 30 candidates exist at length 12"), input_error);
    CHECK_THROWS_WITH_AS(parse_length_range("14:8"),
                         doctest::Contains("contradictory length_range '14:8'"), input_error);
    CHECK_THROWS_AS(parse_length_range("8:65"), input_error);
    s.query.ncodes = 3;
    s.lengths = length_range{40, 44};
    CHECK_THROWS_WITH_AS(run_search(s, run_control{}), doctest::Contains("narrow"), input_error);
    s.lengths = length_range{8, 8};
    s.query.min_distance = 7;
    CHECK_THROWS_WITH_AS(run_search(s, run_control{}), doctest::Contains("no family of 3 codes"),
                         input_error);
    // The infeasibility proof says how far it reaches.
    CHECK_THROWS_WITH_AS(run_search(s, run_control{}),
                         doctest::Contains("nothing is claimed for longer codes, the lengths stop "
                                           "at 8: the lengths asked for"),
                         input_error);
  }

  TEST_CASE("search: repeats out of the ranks by default, decimals first, --exact, no '>=1'") {
    using beams::search::testing::run_cli;
    // Lengths 4..8 hold {0111, 0101} and, at 8, its repeat {(0111)^2, (01)^4}.
    auto codes_of = [](const json& f) {
      std::vector<std::string> out;
      for (std::size_t k = 0; k < f.at("codes").size(); ++k)
        out.push_back(f.at("codes").at(k).as_string());
      return out;
    };
    const auto plain = run_cli("search --ncodes 2 --length-range 4:8 --top 200 --format json");
    const auto all =
        run_cli("search --ncodes 2 --length-range 4:8 --top 200 --include-repeats --format json");
    REQUIRE(plain.status == 0);
    REQUIRE(all.status == 0);
    const json p = json::parse(plain.out), a = json::parse(all.out);
    // Every class fits in the top 200, so the ties add up to all families: the one repeat,
    // {(0111)^2, (01)^4} of {0111, 0101}, is the whole difference (ties hide which row).
    auto total = [](const json& doc) {
      big_int n = 0;
      for (std::size_t k = 0; k < doc.at("ranked").size(); ++k)
        n += big_int(doc.at("ranked").at(k).at("ties").number_text());
      return n;
    };
    REQUIRE(a.at("ranked").size() < 200);
    CHECK(total(a) - total(p) == 1);
    for (std::size_t k = 0; k < p.at("ranked").size(); ++k)
      CHECK_FALSE(brute_repeat(codes_of(p.at("ranked").at(k)), 4, 0));
    for (std::size_t k = 0; k < p.at("pareto").size(); ++k)
      CHECK_FALSE(brute_repeat(codes_of(p.at("pareto").at(k)), 4, 0));
    // Text: the repeat written as one, decimals, exact fractions only with --exact.
    const auto text = run_cli("search --ncodes 2 --length-range 4:8 --top 200 --include-repeats");
    CHECK(run_cli("search --ncodes 1 --length 8 --top 50").out.find(" (0111)^2") !=
          std::string::npos);
    CHECK(text.out.find(">=1 ") == std::string::npos);
    int rows = 0;
    std::istringstream lines(text.out);
    for (std::string line; std::getline(lines, line);) {
      const auto first = line.find_first_not_of(' ');
      if (first == std::string::npos || !std::isdigit(static_cast<unsigned char>(line[first])))
        continue;
      ++rows;
      CHECK_MESSAGE(line.find('/') == std::string::npos, line);  // a table row: no p/q
    }
    CHECK(rows > 10);
    const auto exact = run_cli("search --ncodes 2 --length-range 4:8 --exact");
    CHECK(exact.out.find("worst (exact ticks^2)") != std::string::npos);
    CHECK(exact.out.find("/") != std::string::npos);
    // Identified (the clique search): no '>=1' on rows alone in their class.
    const auto identified = run_cli("search --ncodes 3 --length 12 --identify-from 10000");
    REQUIRE(identified.status == 0);
    CHECK(identified.out.find(">=1 ") == std::string::npos);
  }

  TEST_CASE("beams-design search answers --ncodes 6 and refuses bad input with exit status 2") {
    using beams::search::testing::run_cli;
    auto r = run_cli("search --ncodes 6 --format json");
    REQUIRE(r.status == 0);
    const json doc = json::parse(r.out);
    const json& first = doc.at("ranked").at(0);
    CHECK(first.at("length").number_text() == "14");
    CHECK(first.at("worst").as_string() == "6776/3");
    CHECK(first.at("mean").as_string() == "66913/36");
    CHECK(first.at("ties").number_text() == "6");
    CHECK(first.at("codes").size() == 6);
    CHECK(run_cli("search --ncodes 6 --threads 1").out ==
          run_cli("search --ncodes 6 --threads 2").out);
    for (const char* bad :
         {"search --ncodes 0", "search --ncodes 40 --length 12",
          "search --ncodes 3 --length-range 14:8", "search --ncodes 3 --format xml",
          "search --ncodes 3 --length 65", "search --ncodes 3 --length 12 --length-range 8:12",
          "search --ncodes 3 --burst-us 40:50", "search --ncodes 3 --t1-us 30.85"}) {
      CAPTURE(bad);
      r = run_cli(bad);
      CHECK(r.status == 2);
      CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    }
    CHECK(run_cli("search --ncodes 40 --length 12").err.find("only 30 candidates") !=
          std::string::npos);
  }
}
