// Family ranking without listing subsets: score groups, best-first streams per worst level, ties.
//
// Method. Codes with identical (worst, mean) are interchangeable, so they form a group and a
// family is, up to ties, the number k_g of codes it takes from each group g; it stands for
// prod_g C(|g|, k_g) families. Its worst is the highest worst level it touches, its mean
// sum_g k_g mean_g / N. For a worst level w, the families with worst exactly w use groups of
// level <= w and at least one of level w. They are split by the first level-w group h they
// use (in mean order): one unit is forced into h, the level-w groups before h are
// excluded, and the other N - 1 units are free. Each split is streamed in increasing sum by
// a best-first search from the greedy choice (the N - 1 cheapest units) whose moves shift
// one unit to the next allowed group: a move never lowers the sum, and every choice is
// reachable (exchange argument on prefix sums), so states pop in (sum, choice) order.
// Equal sums popped in a row form one class; their products of binomials add up to its
// ties. The family minimising (worst, mean) is therefore the N cheapest codes by mean among
// those whose worst is at most the N-th smallest worst; taking the first N codes in
// (worst, mean) order would be wrong whenever a low-worst code has a high mean.
#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <queue>
#include <set>

#include "beams/error.hpp"
#include "family_internal.hpp"
#include "parallel.hpp"

namespace beams::search {

const char* const tie_break_rule =
    "families with equal (worst, mean, length) share one rank and are counted exactly (ties); "
    "the family shown is the first of its class in candidate order: its codes, listed by "
    "(mean, worst, bit string), are lexicographically first";

big_int binomial(long long n, long long k) {
  if (k < 0 || k > n) return 0;
  k = std::min(k, n - k);
  big_int result = 1;
  for (long long i = 1; i <= k; ++i) result = result * (n - k + i) / i;
  return result;
}

namespace detail {

int compare_exact(const rational& a, const rational& b) {
  if (same_value(a, b)) return 0;
  const big_int left = numerator(a) * denominator(b), right = numerator(b) * denominator(a);
  return left < right ? -1 : (left > right ? 1 : 0);
}

bool candidate_less(const scored_code& a, const scored_code& b) {
  if (int c = compare_exact(a.mean, b.mean); c != 0) return c < 0;
  if (int c = compare(a.worst, b.worst); c != 0) return c < 0;
  return a.bits < b.bits;
}

int code_period(std::uint64_t bits, int length) {
  const std::uint64_t mask = length >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << length) - 1;
  for (int p = 1; p < length; ++p) {
    if (length % p != 0) continue;
    const std::uint64_t rotated = ((bits << p) | (bits >> (length - p))) & mask;
    if (rotated == (bits & mask)) return p;
  }
  return length;
}

std::vector<int> repeat_primes(int length, const family_query& query) {
  std::vector<int> primes;
  if (query.repeat_roots_from <= 0) return primes;
  int rest = length;
  for (int p = 2; p <= rest; ++p) {
    if (rest % p != 0) continue;
    while (rest % p == 0) rest /= p;
    if (length / p >= query.repeat_roots_from) primes.push_back(p);
  }
  return primes;
}

bool is_repeat_family(const std::vector<const scored_code*>& codes, int length,
                      const family_query& query) {
  const std::vector<int> primes = repeat_primes(length, query);
  if (primes.empty() || codes.empty()) return false;
  // Every code is r^(length / period); a common factor k exists iff the gcd of those is > 1,
  // and the smallest prime of the gcd gives the longest root (the one most likely in range
  // and keeping the distance: cyclic distance scales with k).
  int common = 0;
  for (const scored_code* c : codes) common = std::gcd(common, length / code_period(c->bits, length));
  for (int p : primes) {
    if (common % p != 0) continue;
    if (query.min_distance > 1) {
      const int root = length / p;
      const std::uint64_t mask = (std::uint64_t{1} << root) - 1;  // root <= 32
      for (std::size_t i = 0; i < codes.size(); ++i)
        for (std::size_t j = i + 1; j < codes.size(); ++j)
          if (cyclic_distance_below(codes[i]->bits & mask, codes[j]->bits & mask, root,
                                    query.min_distance))
            return false;
    }
    return true;
  }
  return false;
}

namespace {

/// A float enclosure of an exact value: exact comparisons (slow on big rationals) are made
/// only when two enclosures overlap. The error bound is generous: doubles of the parts are
/// good to about 1e-16 relative, the bound allows 1e-12 of their magnitudes.
struct enclosure {
  double value = 0, error = 0;
};
enclosure enclose(const rational& x) {
  const double v = to_double(x);
  return {v, 1e-12 * std::abs(v) + 1e-300};
}
enclosure enclose(const exact_real& x) {
  const double a = to_double(x.rational_part());
  const double b = x.is_rational() ? 0.0
                                   : to_double(x.surd_coefficient()) *
                                         std::sqrt(x.radicand().convert_to<double>());
  return {a + b, 1e-12 * (std::abs(a) + std::abs(b)) + 1e-300};
}
/// -1, 0 or 1 when the enclosures decide, 2 when an exact comparison is needed.
int filtered(const enclosure& x, const enclosure& y) {
  if (x.value + x.error < y.value - y.error) return -1;
  if (y.value + y.error < x.value - x.error) return 1;
  return 2;
}

struct keyed_code {
  const scored_code* code;
  enclosure mean, worst;
};

/// Identical representations are equal: the common case (ties), decided without arithmetic.
bool same_representation(const exact_real& x, const exact_real& y) {
  return same_value(x.rational_part(), y.rational_part()) &&
         same_value(x.surd_coefficient(), y.surd_coefficient()) && x.radicand() == y.radicand();
}

int compare_worst(const keyed_code& a, const keyed_code& b) {
  const int f = filtered(a.worst, b.worst);
  if (f != 2) return f;
  return same_representation(a.code->worst, b.code->worst) ? 0
                                                           : compare(a.code->worst, b.code->worst);
}

bool candidate_less_keyed(const keyed_code& a, const keyed_code& b) {
  int f = filtered(a.mean, b.mean);
  if (f == 2) f = compare_exact(a.code->mean, b.code->mean);
  if (f != 0) return f < 0;
  if (int c = compare_worst(a, b); c != 0) return c < 0;
  return a.code->bits < b.code->bits;
}

}  // namespace

ordered_pool order_pool(int length, std::vector<const scored_code*> codes) {
  ordered_pool pool;
  pool.length = length;
  std::vector<keyed_code> keyed;
  keyed.reserve(codes.size());
  for (const scored_code* c : codes) keyed.push_back({c, enclose(c->mean), enclose(c->worst)});
  std::sort(keyed.begin(), keyed.end(), candidate_less_keyed);
  // Worst levels: the distinct worst values, ascending. Codes share few of them (a worst is
  // often a multiple of the share of zeros), so each code is looked up among the distinct
  // values, one exact comparison at the value it equals, rather than sorted among all codes
  // (most of whose comparisons would be exact ties).
  auto worst_less = [&](std::size_t a, std::size_t b) {
    return compare_worst(keyed[a], keyed[b]) < 0;
  };
  std::set<std::size_t, decltype(worst_less)> distinct(worst_less);  // one code per value
  std::vector<std::size_t> stands_for(keyed.size());  // the code standing for each's value
  for (std::size_t k = 0; k < keyed.size(); ++k) stands_for[k] = *distinct.insert(k).first;
  std::vector<int> level_at(keyed.size(), 0);  // by the code standing for its value
  for (std::size_t k : distinct) {
    level_at[k] = static_cast<int>(pool.levels.size());
    pool.levels.push_back(keyed[k].code->worst);
  }
  pool.level_of.assign(keyed.size(), 0);
  for (std::size_t k = 0; k < keyed.size(); ++k) pool.level_of[k] = level_at[stands_for[k]];
  for (const keyed_code& c : keyed) pool.codes.push_back(c.code);
  return pool;
}

family make_family(const ordered_pool& pool, const std::vector<int>& members, int level,
                   const rational& mean, const big_int& ties) {
  family f;
  f.length = pool.length;
  for (int k : members) f.codes.push_back(*pool.codes[static_cast<std::size_t>(k)]);
  f.worst = pool.levels[static_cast<std::size_t>(level)];
  f.mean = mean;
  f.ties = ties;
  return f;
}

}  // namespace detail

namespace {

using detail::ordered_pool;

/// Codes [first, first + size) of the pool share (mean, worst).
struct group {
  int first = 0, size = 0, level = 0;
  rational mean;
};

std::vector<group> groups_of(const ordered_pool& pool) {
  std::vector<group> groups;
  for (std::size_t k = 0; k < pool.codes.size(); ++k) {
    const scored_code& c = *pool.codes[k];
    if (!groups.empty()) {
      const scored_code& head = *pool.codes[static_cast<std::size_t>(groups.back().first)];
      if (pool.level_of[static_cast<std::size_t>(groups.back().first)] == pool.level_of[k] &&
          detail::same_value(head.mean, c.mean)) {
        ++groups.back().size;
        continue;
      }
    }
    groups.push_back({static_cast<int>(k), 1, pool.level_of[k], c.mean});
  }
  return groups;
}

/// One score class of one worst level: the exact sum of means, its ties, and the choice
/// (group indices, with repetition, ascending) of its first family.
struct score_class {
  rational sum;
  std::vector<int> choice;
  big_int ties;
  std::vector<std::vector<int>> choices;  ///< every choice of the class (the first is `choice`)
};

/// The families whose worst is exactly level `level`, class by class in increasing mean.
class level_stream {
 public:
  level_stream(const std::vector<group>& groups, int level, int ncodes) : groups_(groups) {
    std::vector<int> eligible;
    for (int g = 0; g < static_cast<int>(groups.size()); ++g)
      if (groups[static_cast<std::size_t>(g)].level <= level) eligible.push_back(g);
    for (int forced : eligible) {
      if (groups[static_cast<std::size_t>(forced)].level != level) continue;
      split s;
      s.forced = forced;
      for (int g : eligible) {
        const group& gr = groups[static_cast<std::size_t>(g)];
        if (gr.level == level && g < forced) continue;  // an earlier level-w group: another split
        const int capacity = gr.size - (g == forced ? 1 : 0);
        if (capacity > 0) s.allowed.push_back({g, capacity});
      }
      int left = ncodes - 1;
      std::vector<int> start;
      for (int pos = 0; pos < static_cast<int>(s.allowed.size()) && left > 0; ++pos) {
        const int take = std::min(left, s.allowed[static_cast<std::size_t>(pos)].second);
        start.insert(start.end(), static_cast<std::size_t>(take), pos);
        left -= take;
      }
      if (left > 0) continue;  // not enough codes for this split
      splits_.push_back(std::move(s));
      push(splits_.size() - 1, std::move(start));
    }
  }

  /// The next class, or false when every family of this level has been streamed.
  bool next(score_class& out) {
    if (heap_.empty()) return false;
    out = score_class{heap_.top().sum, heap_.top().choice, 0, {}};
    while (!heap_.empty() && detail::same_value(heap_.top().sum, out.sum)) {
      entry e = heap_.top();
      heap_.pop();
      out.ties += ties_of(e.choice);
      out.choices.push_back(e.choice);
      expand(e);
    }
    return true;
  }

 private:
  struct split {
    int forced = 0;
    std::vector<std::pair<int, int>> allowed;  // (group, capacity) in mean order
    std::set<std::vector<int>> seen;
  };
  struct entry {
    rational sum;
    std::vector<int> choice;  // group indices, ascending, forced unit included
    std::size_t split_index;
    std::vector<int> state;  // positions in split.allowed, ascending, the free units
  };
  struct later {
    bool operator()(const entry& a, const entry& b) const {
      if (int c = detail::compare_exact(a.sum, b.sum); c != 0) return c > 0;
      return a.choice > b.choice;
    }
  };

  void push(std::size_t split_index, std::vector<int> state) {
    split& s = splits_[split_index];
    if (!s.seen.insert(state).second) return;
    entry e;
    e.split_index = split_index;
    e.sum = groups_[static_cast<std::size_t>(s.forced)].mean;
    for (int pos : state) {
      const int g = s.allowed[static_cast<std::size_t>(pos)].first;
      e.choice.push_back(g);
      e.sum += groups_[static_cast<std::size_t>(g)].mean;
    }
    e.choice.insert(std::upper_bound(e.choice.begin(), e.choice.end(), s.forced), s.forced);
    e.state = std::move(state);
    heap_.push(std::move(e));
  }

  /// Successors: the last unit at each position moves to the next allowed group with room.
  void expand(const entry& e) {
    const split& s = splits_[e.split_index];
    const std::vector<int>& st = e.state;
    for (std::size_t i = 0; i < st.size(); ++i) {
      if (i + 1 < st.size() && st[i + 1] == st[i]) continue;  // not the last unit at st[i]
      const int to = st[i] + 1;
      if (to >= static_cast<int>(s.allowed.size())) continue;
      const auto there = std::count(st.begin() + static_cast<std::ptrdiff_t>(i) + 1, st.end(), to);
      if (there >= s.allowed[static_cast<std::size_t>(to)].second) continue;
      std::vector<int> next = st;
      next[i] = to;
      push(e.split_index, std::move(next));
    }
  }

  big_int ties_of(const std::vector<int>& choice) const {
    big_int ties = 1;
    for (std::size_t i = 0; i < choice.size();) {
      std::size_t j = i;
      while (j < choice.size() && choice[j] == choice[i]) ++j;
      ties *= binomial(groups_[static_cast<std::size_t>(choice[i])].size,
                       static_cast<long long>(j - i));
      i = j;
    }
    return ties;
  }

  const std::vector<group>& groups_;
  std::vector<split> splits_;
  std::priority_queue<entry, std::vector<entry>, later> heap_;
};

/// (group, how many codes the choice takes from it), groups ascending.
std::vector<std::pair<int, int>> takes_of(const std::vector<int>& choice) {
  std::vector<std::pair<int, int>> takes;
  for (int g : choice)
    if (!takes.empty() && takes.back().first == g)
      ++takes.back().second;
    else
      takes.emplace_back(g, 1);
  return takes;
}

family family_of(const ordered_pool& pool, const std::vector<group>& groups, const score_class& c,
                 int level, int ncodes) {
  std::vector<int> members;
  for (auto [g, take] : takes_of(c.choice))
    for (int k = 0; k < take; ++k) members.push_back(groups[static_cast<std::size_t>(g)].first + k);
  std::sort(members.begin(), members.end());
  return detail::make_family(pool, members, level, c.sum / ncodes, c.ties);
}

/// Repeated families out of a class (family_query::repeat_roots_from): its ties lose the
/// families that are repeats, counted by inclusion-exclusion over the repeat primes of the
/// length (all codes p-repeats for some prime p in range: a common factor k exists), and
/// the family shown becomes the first that is not a repeat. False when none is left.
bool drop_repeats(const ordered_pool& pool, const std::vector<group>& groups, score_class& c,
                  int level, const family_query& query, family& shown) {
  const std::vector<int> primes = detail::repeat_primes(pool.length, query);
  shown = family_of(pool, groups, c, level, query.ncodes);
  if (primes.empty()) return true;
  // An m-repeat: (r)^m, m dividing length / period.
  auto repeats = [&](const scored_code& code, int m) {
    return (pool.length / detail::code_period(code.bits, pool.length)) % m == 0;
  };
  big_int kept = 0;
  std::optional<std::vector<int>> first;  // members of the first family kept, candidate order
  for (const std::vector<int>& choice : c.choices) {
    const auto takes = takes_of(choice);
    big_int total = 1, repeated = 0;
    for (auto [g, take] : takes) total *= binomial(groups[static_cast<std::size_t>(g)].size, take);
    for (unsigned mask = 1; mask < (1u << primes.size()); ++mask) {
      int m = 1, bits = 0;
      for (std::size_t i = 0; i < primes.size(); ++i)
        if (mask & (1u << i)) m *= primes[i], ++bits;
      big_int all = 1;
      for (auto [g, take] : takes) {
        const group& gr = groups[static_cast<std::size_t>(g)];
        int n = 0;
        for (int k = gr.first; k < gr.first + gr.size; ++k)
          n += repeats(*pool.codes[static_cast<std::size_t>(k)], m);
        all *= binomial(n, take);
      }
      if (bits % 2 == 1)
        repeated += all;
      else
        repeated -= all;
    }
    if (repeated == total) continue;
    kept += total - repeated;
    // The first family of this choice that is not a repeat: combinations of each group in
    // lexicographic order, the last group fastest (the members' lexicographic order); at
    // most `repeated` families are passed over.
    std::vector<std::vector<int>> combo;
    for (auto [g, take] : takes) {
      std::vector<int> pick(static_cast<std::size_t>(take));
      std::iota(pick.begin(), pick.end(), groups[static_cast<std::size_t>(g)].first);
      combo.push_back(std::move(pick));
    }
    auto advance = [&](std::size_t t) {  // next combination of group t; false when wrapped
      const group& gr = groups[static_cast<std::size_t>(takes[t].first)];
      std::vector<int>& pick = combo[t];
      const int k = static_cast<int>(pick.size()), end = gr.first + gr.size;
      for (int i = k - 1; i >= 0; --i) {
        if (pick[static_cast<std::size_t>(i)] < end - (k - i)) {
          ++pick[static_cast<std::size_t>(i)];
          for (int j = i + 1; j < k; ++j)
            pick[static_cast<std::size_t>(j)] = pick[static_cast<std::size_t>(j - 1)] + 1;
          return true;
        }
      }
      std::iota(pick.begin(), pick.end(), gr.first);
      return false;
    };
    while (true) {
      std::vector<int> members;
      std::vector<const scored_code*> codes;
      for (const std::vector<int>& pick : combo)
        for (int k : pick) {
          members.push_back(k);
          codes.push_back(pool.codes[static_cast<std::size_t>(k)]);
        }
      if (!detail::is_repeat_family(codes, pool.length, query)) {
        if (!first || members < *first) first = std::move(members);
        break;
      }
      std::size_t t = combo.size();
      while (t > 0 && !advance(t - 1)) --t;
      if (t == 0) break;  // not reached: some family of this choice is kept
    }
  }
  if (!first) return false;
  shown = detail::make_family(pool, *first, level, c.sum / query.ncodes, kept);
  return true;
}

/// The first level whose codes (worst <= it) number at least ncodes, or -1.
int first_level(const ordered_pool& pool, int ncodes) {
  std::vector<int> per_level(pool.levels.size(), 0);
  for (int l : pool.level_of) ++per_level[static_cast<std::size_t>(l)];
  int cumulative = 0;
  for (std::size_t l = 0; l < per_level.size(); ++l) {
    cumulative += per_level[l];
    if (cumulative >= ncodes) return static_cast<int>(l);
  }
  return -1;
}

void rank_groups(const ordered_pool& pool, const family_query& query, std::vector<family>& ranked,
                 std::vector<family>& pareto) {
  const int start = first_level(pool, query.ncodes);
  if (start < 0) return;
  const std::vector<group> groups = groups_of(pool);
  const int levels = static_cast<int>(pool.levels.size());
  // Ranked: level by level, class by class, until `top` classes.
  for (int level = start; level < levels && static_cast<int>(ranked.size()) < query.top; ++level) {
    level_stream stream(groups, level, query.ncodes);
    score_class c;
    family shown;
    while (static_cast<int>(ranked.size()) < query.top && stream.next(c))
      if (drop_repeats(pool, groups, c, level, query, shown)) ranked.push_back(std::move(shown));
  }
  // Pareto: the least mean with worst exactly w, for w ascending, while the mean improves.
  rational least;  // the least sum over all families: the first N codes in candidate order
  for (int k = 0; k < query.ncodes; ++k) least += pool.codes[static_cast<std::size_t>(k)]->mean;
  std::optional<rational> best;
  for (int level = start; level < levels; ++level) {
    level_stream stream(groups, level, query.ncodes);
    score_class c;
    family shown;
    bool found = false;
    while (!found && stream.next(c)) found = drop_repeats(pool, groups, c, level, query, shown);
    if (!found) continue;
    if (best && detail::compare_exact(c.sum, *best) >= 0) continue;
    best = c.sum;
    pareto.push_back(std::move(shown));
    if (detail::same_value(*best, least)) break;
  }
}

/// The pools to rank: each length, split by weight under --constant-weight; sorted side by
/// side under control's worker limit (exact comparisons of many tied worsts: a tenth of a
/// search to 32 bits when sequential).
std::vector<ordered_pool> ordered_pools(std::span<const scored_pool> pools,
                                        const family_query& query, const run_control& control) {
  std::vector<std::pair<int, std::vector<const scored_code*>>> classes;  // (length, codes)
  for (const scored_pool& p : pools) {
    std::map<int, std::vector<const scored_code*>> by_weight;
    for (const scored_code& c : p.codes)
      by_weight[query.constant_weight ? c.weight() : 0].push_back(&c);
    for (auto& [weight, codes] : by_weight)
      if (static_cast<int>(codes.size()) >= query.ncodes)
        classes.emplace_back(p.length, std::move(codes));
  }
  std::vector<ordered_pool> out(classes.size());
  beams::detail::with_worker_limit(control, [&] {
    tbb::parallel_for(std::size_t{0}, classes.size(), [&](std::size_t k) {
      out[k] = detail::order_pool(classes[k].first, std::move(classes[k].second));
    });
  });
  return out;
}

/// Lexicographic comparison of two families' codes in candidate order.
bool shown_before(const family& a, const family& b) {
  return std::lexicographical_compare(a.codes.begin(), a.codes.end(), b.codes.begin(),
                                      b.codes.end(), detail::candidate_less);
}

int compare_keys(const family& a, const family& b) {
  if (int c = compare(a.worst, b.worst); c != 0) return c;
  if (int c = detail::compare_exact(a.mean, b.mean); c != 0) return c;
  return a.length < b.length ? -1 : (a.length > b.length ? 1 : 0);
}

/// Sorts by (worst, mean, length) and merges equal classes (from different weight classes).
std::vector<family> merge_classes(std::vector<family> all) {
  std::sort(all.begin(), all.end(), [](const family& a, const family& b) {
    int c = compare_keys(a, b);
    return c != 0 ? c < 0 : shown_before(a, b);
  });
  std::vector<family> out;
  for (family& f : all) {
    if (!out.empty() && compare_keys(out.back(), f) == 0) {
      out.back().ties += f.ties;  // the first (shown) family stays
      out.back().ties_exact = out.back().ties_exact && f.ties_exact;
      continue;
    }
    out.push_back(std::move(f));
  }
  return out;
}

std::vector<family> pareto_filter(std::vector<family> points) {
  std::vector<family> front;
  for (family& p : merge_classes(std::move(points))) {
    bool dominated = false;
    for (const family& q : front)
      if (q.mean <= p.mean && q.length <= p.length) dominated = true;  // q.worst <= p.worst
    if (!dominated) front.push_back(std::move(p));
  }
  return front;
}

}  // namespace

family_ranking rank_families(std::span<const scored_pool> pools, const family_query& query,
                             const run_control& control) {
  if (query.ncodes < 1)
    throw input_error(fmt::format("invalid {} {}: at least 1 code", param("ncodes"), query.ncodes));
  if (query.top < 1)
    throw input_error(fmt::format("invalid {} {}: at least 1 rank", param("top"), query.top));
  family_ranking result;
  std::vector<family> ranked, pareto;
  const std::vector<ordered_pool> all = ordered_pools(pools, query, control);
  if (query.pairwise()) {
    detail::clique_ranking r = detail::rank_cliques(all, query, control);
    ranked = std::move(r.ranked);
    pareto = std::move(r.pareto);
    result.complete = r.complete;
    result.incomplete_reason = r.reason;
    result.nodes = r.nodes;
    result.pools_settled_by_keys = r.settled_by_keys;
    result.local_sets = r.local_sets;
    result.ranks_proven = r.ranks_proven;
    result.worst_bound = r.worst_bound;
    result.front_pruned = std::move(r.front_pruned);
  } else {
    for (const ordered_pool& pool : all) {
      if (control.stopped()) {
        result.complete = false;
        result.ranks_proven = false;
        result.incomplete_reason = "interrupted during the family search";
        break;
      }
      std::vector<family> r, p;  // per pool: rank_groups fills up to `top` classes
      rank_groups(pool, query, r, p);
      std::move(r.begin(), r.end(), std::back_inserter(ranked));
      std::move(p.begin(), p.end(), std::back_inserter(pareto));
    }
  }
  result.ranked = merge_classes(std::move(ranked));
  if (static_cast<int>(result.ranked.size()) > query.top)
    result.ranked.resize(static_cast<std::size_t>(query.top));
  result.pareto = pareto_filter(std::move(pareto));
  return result;
}

big_int families_with_worst(std::span<const scored_pool> pools, const family_query& query,
                            const exact_real& worst, const run_control& control) {
  big_int total = 0;
  for (const ordered_pool& pool : ordered_pools(pools, query, control)) {
    const auto at = std::lower_bound(pool.levels.begin(), pool.levels.end(), worst);
    const int level = static_cast<int>(at - pool.levels.begin());
    const bool present = at != pool.levels.end() && *at == worst;
    long long below = 0, at_most = 0;
    for (int l : pool.level_of) {
      below += l < level;
      at_most += l < level || (present && l == level);
    }
    total += binomial(at_most, query.ncodes) - binomial(below, query.ncodes);
  }
  return total;
}

mean_optimum best_mean(std::span<const scored_pool> pools, const family_query& query,
                       const run_control& control) {
  std::optional<mean_optimum> best;
  for (const ordered_pool& pool : ordered_pools(pools, query, control)) {
    const std::size_t n = static_cast<std::size_t>(query.ncodes);
    rational sum;
    for (std::size_t k = 0; k < n; ++k) sum += pool.codes[k]->mean;
    const rational& boundary = pool.codes[n - 1]->mean;
    // inside: codes of the boundary mean among the first N; all: codes of that mean.
    long long inside = 0, all = 0;
    for (std::size_t k = 0; k < pool.codes.size(); ++k) {
      if (!detail::same_value(pool.codes[k]->mean, boundary)) continue;
      ++all;
      if (k < n) ++inside;
    }
    mean_optimum here{sum / query.ncodes, binomial(all, inside)};
    if (!best || here.mean < best->mean)
      best = here;
    else if (here.mean == best->mean)
      best->ties += here.ties;
  }
  if (!best) throw input_error(fmt::format("no family of {} codes exists", query.ncodes));
  return *best;
}

}  // namespace beams::search
