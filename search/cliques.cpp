// Families under --min-distance: the compatibility graph (Boost Graph) and a clique branch and
// bound.
//
// Method. Two codes are compatible when their cyclic Hamming distance (the least Hamming
// distance over all rotations of one against the other) is at least D; a family is an
// N-clique of that graph. The graph is a boost::adjacency_matrix (rows computed in parallel,
// deterministically); boost::core_numbers then removes every vertex of core number below
// N - 1, which cannot lie in an N-clique. The branch and bound visits cliques as ascending
// vertex sequences in (worst, mean, bits) order, so the last vertex carries the family's
// worst. A partial clique of s codes with candidate set P is bounded below by the worst of
// the (N - s)-th vertex of P and by its sum plus the N - s smallest means after it; it is cut
// when that bound is beyond the top-th class found (ranking) or strictly dominated by a
// found point (Pareto front). Ties are counted by visiting every clique of a kept class,
// which is exact but can be slow with many ties: the search stops at query.clique_budget
// nodes and says so.
#include <fmt/format.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <bit>
#include <boost/graph/adjacency_matrix.hpp>
#include <boost/graph/core_numbers.hpp>
#include <map>
#include <numeric>
#include <optional>

#include "beams/error.hpp"
#include "family_internal.hpp"

namespace beams::search::detail {

int cyclic_distance(std::uint64_t a, std::uint64_t b, int length) {
  const std::uint64_t mask = length >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << length) - 1;
  int best = length;
  for (int r = 0; r < length; ++r) {
    const std::uint64_t rotated = r == 0 ? b : ((b << r) | (b >> (length - r))) & mask;
    best = std::min(best, std::popcount((a ^ rotated) & mask));
  }
  return best;
}

namespace {

/// Most vertices per pool: the adjacency matrix and bit rows grow as n^2.
constexpr std::size_t max_clique_vertices = 8000;

class bit_row {
 public:
  explicit bit_row(std::size_t n = 0) : words_((n + 63) / 64, 0) {}
  void set(std::size_t i) { words_[i / 64] |= std::uint64_t{1} << (i % 64); }
  /// The first set bit at or after i, or npos.
  std::size_t next(std::size_t i) const {
    std::size_t w = i / 64;
    if (w >= words_.size()) return npos;
    std::uint64_t word = words_[w] & (~std::uint64_t{0} << (i % 64));
    while (true) {
      if (word != 0) return w * 64 + static_cast<std::size_t>(std::countr_zero(word));
      if (++w >= words_.size()) return npos;
      word = words_[w];
    }
  }
  /// this & other, keeping only bits above `after`.
  bit_row and_above(const bit_row& other, std::size_t after) const {
    bit_row out;
    out.words_.resize(words_.size(), 0);
    const std::size_t first = (after + 1) / 64;
    for (std::size_t w = first; w < words_.size(); ++w) out.words_[w] = words_[w] & other.words_[w];
    if (first < words_.size()) out.words_[first] &= ~std::uint64_t{0} << ((after + 1) % 64);
    return out;
  }
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

 private:
  std::vector<std::uint64_t> words_;
};

struct class_entry {
  int level = 0;
  big_int sum;
  std::uint64_t count = 0;
  std::vector<int> shown;  // candidate positions, ascending: lexicographically first clique
};

class clique_search {
 public:
  clique_search(const ordered_pool& pool, const family_query& query, const run_control& control)
      : pool_(pool), query_(query), control_(control), need_(query.ncodes) {
    build_graph();
    scale_means();
  }

  void rank(std::vector<family>& ranked) {
    pareto_mode_ = false;
    search();
    for (const auto& [key, e] : top_) ranked.push_back(to_family(e));
  }

  void front(std::vector<family>& pareto) {
    pareto_mode_ = true;
    search();
    for (const class_entry& e : front_) pareto.push_back(to_family(e));
  }

  bool complete() const { return !stopped_; }
  const std::string& reason() const { return reason_; }

 private:
  using key = std::pair<int, big_int>;

  void build_graph() {
    // DFS order: by worst level, then candidate order (a stable sort of candidate order).
    std::vector<int> order(pool_.codes.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return pool_.level_of[static_cast<std::size_t>(a)] <
             pool_.level_of[static_cast<std::size_t>(b)];
    });
    const std::size_t n = order.size();
    if (n > max_clique_vertices)
      throw input_error(fmt::format(
          "--min-distance: length {} has {} candidates, the clique search takes at most {} per "
          "length (and weight class); narrow the constraints",
          pool_.length, n, max_clique_vertices));
    std::vector<bit_row> rows(n, bit_row(n));
    auto fill = [&] {
      tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
        const std::uint64_t a = pool_.codes[static_cast<std::size_t>(order[i])]->bits;
        for (std::size_t j = 0; j < n; ++j)
          if (j != i && cyclic_distance(a, pool_.codes[static_cast<std::size_t>(order[j])]->bits,
                                        pool_.length) >= query_.min_distance)
            rows[i].set(j);
      });
    };
    if (control_.threads > 0)
      tbb::task_arena(control_.arena_threads()).execute(fill);
    else
      fill();
    using graph = boost::adjacency_matrix<boost::undirectedS>;
    graph g(n);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = rows[i].next(i + 1); j != bit_row::npos; j = rows[i].next(j + 1))
        boost::add_edge(i, j, g);
    // Keep the (N-1)-core: a vertex of an N-clique has N - 1 neighbours inside the clique.
    std::vector<int> core(n, 0);
    boost::core_numbers(
        g, boost::make_iterator_property_map(core.begin(), get(boost::vertex_index, g)));
    std::vector<std::size_t> kept;
    for (std::size_t i = 0; i < n; ++i)
      if (core[i] >= need_ - 1) kept.push_back(i);
    n_ = kept.size();
    adjacency_.assign(n_, bit_row(n_));
    for (std::size_t a = 0; a < n_; ++a) {
      const int cpos = order[kept[a]];
      position_.push_back(cpos);
      level_.push_back(pool_.level_of[static_cast<std::size_t>(cpos)]);
      for (std::size_t b = 0; b < n_; ++b)
        if (a != b && boost::edge(kept[a], kept[b], g).second) adjacency_[a].set(b);
    }
  }

  /// Means over a common denominator, so that sums compare as integers.
  void scale_means() {
    denominator_ = 1;
    for (int p : position_) {
      const big_int d =
          boost::multiprecision::denominator(pool_.codes[static_cast<std::size_t>(p)]->mean);
      denominator_ = denominator_ / boost::multiprecision::gcd(denominator_, d) * d;
    }
    for (int p : position_) {
      const rational scaled = pool_.codes[static_cast<std::size_t>(p)]->mean * denominator_;
      mean_.push_back(boost::multiprecision::numerator(scaled));
    }
    // suffix_[v * (N + 1) + k]: the k smallest means among vertices v..n-1 (k <= n - v).
    const std::size_t width = static_cast<std::size_t>(need_) + 1;
    suffix_.assign((n_ + 1) * width, 0);
    std::vector<big_int> smallest;
    for (std::size_t v = n_; v-- > 0;) {
      smallest.insert(std::upper_bound(smallest.begin(), smallest.end(), mean_[v]), mean_[v]);
      if (smallest.size() > static_cast<std::size_t>(need_)) smallest.pop_back();
      big_int sum = 0;
      for (std::size_t k = 0; k < smallest.size(); ++k) {
        sum += smallest[k];
        suffix_[v * width + k + 1] = sum;
      }
    }
  }

  const big_int& suffix(std::size_t v, int k) const {
    return suffix_[v * (static_cast<std::size_t>(need_) + 1) + static_cast<std::size_t>(k)];
  }

  void search() {
    top_.clear();
    front_.clear();
    chosen_.clear();
    bit_row all(n_);
    for (std::size_t v = 0; v < n_; ++v) all.set(v);
    if (!stopped_) descend(all, 0);
  }

  bool over_budget() {
    if (++nodes_ % 1024 == 0 && control_.stopped()) {
      stopped_ = true;
      reason_ = "interrupted during the clique search";
    }
    if (nodes_ > query_.clique_budget) {
      stopped_ = true;
      reason_ =
          fmt::format("the clique search stopped after {} nodes (--min-distance with many ties)",
                      query_.clique_budget);
    }
    return stopped_;
  }

  /// Strictly dominated by a point of the front: worse or equal on both, better on neither.
  bool dominated(int level, const big_int& sum) const {
    for (const class_entry& q : front_)
      if (q.level <= level && q.sum <= sum && (q.level < level || q.sum < sum)) return true;
    return false;
  }

  void descend(const bit_row& candidates, int taken) {
    const int left = need_ - taken;
    for (std::size_t v = candidates.next(0); v != bit_row::npos; v = candidates.next(v + 1)) {
      if (over_budget()) return;
      std::size_t last = v;  // the (left)-th candidate from v: bounds the final worst
      for (int k = 1; k < left && last != bit_row::npos; ++k) last = candidates.next(last + 1);
      if (last == bit_row::npos) return;
      const int worst_bound = level_[last];
      const big_int sum = partial_ + mean_[v];
      const big_int sum_bound = sum + suffix(v + 1, left - 1);
      if (!pareto_mode_) {
        if (top_.size() == static_cast<std::size_t>(query_.top)) {
          const auto& [kth_level, kth_sum] = top_.rbegin()->first;
          if (worst_bound > kth_level) return;  // later v only raise the bound
          if (worst_bound == kth_level && sum_bound > kth_sum) continue;
        }
      } else {
        if (dominated(worst_bound, partial_ + suffix(v, left))) return;  // holds for later v too
        if (dominated(worst_bound, sum_bound)) continue;
      }
      chosen_.push_back(static_cast<int>(v));
      if (left == 1) {
        record(level_[v], sum);
      } else {
        const big_int saved = partial_;
        partial_ = sum;
        descend(candidates.and_above(adjacency_[v], v), taken + 1);
        partial_ = saved;
      }
      chosen_.pop_back();
      if (stopped_) return;
    }
  }

  std::vector<int> shown_positions() const {
    std::vector<int> positions;
    for (int v : chosen_) positions.push_back(position_[static_cast<std::size_t>(v)]);
    std::sort(positions.begin(), positions.end());
    return positions;
  }

  void record(int level, const big_int& sum) {
    if (!pareto_mode_) {
      key k{level, sum};
      if (top_.size() == static_cast<std::size_t>(query_.top) && k > top_.rbegin()->first) return;
      class_entry& e = top_[k];
      if (e.count++ == 0) {
        e.level = level;
        e.sum = sum;
        e.shown = shown_positions();
      } else {
        e.shown = std::min(e.shown, shown_positions());
      }
      if (top_.size() > static_cast<std::size_t>(query_.top)) top_.erase(std::prev(top_.end()));
      return;
    }
    if (dominated(level, sum)) return;
    for (class_entry& q : front_)
      if (q.level == level && q.sum == sum) {
        ++q.count;
        q.shown = std::min(q.shown, shown_positions());
        return;
      }
    std::erase_if(front_, [&](const class_entry& q) {
      return level <= q.level && sum <= q.sum;  // the new point strictly dominates q
    });
    front_.push_back({level, sum, 1, shown_positions()});
  }

  family to_family(const class_entry& e) const {
    const rational mean = rational(e.sum) / (denominator_ * need_);
    return make_family(pool_, e.shown, e.level, mean, big_int(e.count));
  }

  const ordered_pool& pool_;
  const family_query& query_;
  const run_control& control_;
  int need_;
  std::size_t n_ = 0;
  std::vector<int> position_, level_;
  std::vector<bit_row> adjacency_;
  std::vector<big_int> mean_, suffix_;
  big_int denominator_ = 1;
  bool pareto_mode_ = false;
  std::vector<int> chosen_;
  big_int partial_ = 0;
  std::map<key, class_entry> top_;
  std::vector<class_entry> front_;
  std::uint64_t nodes_ = 0;
  bool stopped_ = false;
  std::string reason_;
};

}  // namespace

void rank_cliques(const ordered_pool& pool, const family_query& query, const run_control& control,
                  std::vector<family>& ranked, std::vector<family>& pareto, bool& complete,
                  std::string& reason) {
  clique_search search(pool, query, control);
  search.rank(ranked);
  search.front(pareto);
  complete = search.complete();
  reason = search.reason();
}

}  // namespace beams::search::detail
