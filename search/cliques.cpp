// Families under pairwise constraints: the compatibility graph and a branch and bound that
// finds the optimum first and proves it.
//
// Method. Two codes are compatible when every pairwise constraint holds: cyclic Hamming
// distance >= D (the least Hamming distance over all rotations), and the query's own edge
// predicate (e.g. identification); constant weight splits the pools instead. A family is an
// N-clique of that graph, over the candidates in candidate order (mean, worst, bits). Each
// vertex's neighbours are a list while they and its screened candidates are few (a sparse
// graph, such as long identified codes', costs its edges), else a bit row, so no pool takes
// more than a bit matrix; rows are computed in parallel (deterministically);
// vertices of core number below N - 1 are peeled off (they lie in no N-clique), then, where
// the graph is sparse, the edges in fewer than N - 2 triangles (an N-clique's edges lie in
// N - 2 of its own: the N-truss; ranked_edges), and the search keeps each vertex's
// neighbours above it.
//
// Ranking by (worst, mean, length) goes level by level: the worst levels (distinct code
// worsts) ascending, and at level w the cliques of G[worst <= w] that hold a level-w vertex,
// whose family worst is therefore exactly w. Within a level the depth-first search visits
// cliques as ascending vertex sequences, i.e. in increasing lexicographic candidate order,
// and cuts a node (partial clique S, candidates P, k codes still needed) when its lower bound
// on the final sum of means exceeds the admissible limit (the top-th class found so far):
//  - sum(S) + the k smallest means after the branching vertex (monotone along P: a cut there
//    ends the loop), and
//  - sum(S) + the sum of the k smallest colour-class minima of a greedy colouring of P: a
//    clique takes at most one vertex per colour class, each at least its class minimum; with
//    fewer than k colours P holds no k-clique at all.
// Both are admissible (never above the true least sum), so a cut loses nothing better than
// the limit, and the levels come in worst order, so the first class found at the first level
// with a clique is rank 1 as soon as its level is exhausted: that is the proof. Equal sums are
// cut once a class is known, so the family shown (the first found) is the lexicographically
// first of its class, and its tie count is what the search saw (a lower bound); exact counts
// are a separate counting pass with the same bounds, on request. Below a vertex whose row is
// a list, the search runs on its candidates renumbered (level_search::local_set): the same
// sets, a few words wide instead of the pool's. The Pareto front takes, per
// pool and level, the least sum strictly below every point that already dominates it.
// The search is sequential after the graph is built, but for the bounds of each level's
// roots' children (level_roots), computed side by side once per level, each from its root
// alone, and read by every search of the level: so results never depend on threads.
#include <fmt/format.h>
#include <oneapi/tbb/enumerable_thread_specific.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/parallel_reduce.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <deque>
#include <functional>
#include <iterator>
#include <limits>
#include <memory>
#include <mutex>
#include <numeric>
#include <optional>

#include "beams/error.hpp"
#include "family_internal.hpp"
#include "parallel.hpp"

namespace beams::search::detail {

bool cyclic_distance_below(std::uint64_t a, std::uint64_t b, int length, int d) {
  if (d <= 0) return false;
  const std::uint64_t mask = length >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << length) - 1;
  for (int r = 0; r < length; ++r) {
    std::uint64_t x = (a ^ (r == 0 ? b : ((b << r) | (b >> (length - r))))) & mask;
    // Fewer than d bits differ when d - 1 removals of the lowest set bit leave none (no
    // population count: without -mpopcnt that is a library call, d is small).
    for (int k = 1; k < d && x != 0; ++k) x &= x - 1;
    if (x == 0) return true;
  }
  return false;
}

namespace {

constexpr std::size_t npos = static_cast<std::size_t>(-1);

/// The set bits of a word, inline: std::popcount is a library call without -mpopcnt (the
/// build targets plain x86-64): one count for vertex sets (the core's degrees) and the
/// key-count proof's masks (in its inner loop).
constexpr std::size_t bit_count(std::uint64_t x) {
  x -= (x >> 1) & 0x5555555555555555u;
  x = (x & 0x3333333333333333u) + ((x >> 2) & 0x3333333333333333u);
  x = (x + (x >> 4)) & 0x0f0f0f0f0f0f0f0fu;
  return static_cast<std::size_t>((x * 0x0101010101010101u) >> 56);
}

/// The first set bit at or after bit i among words [lo, hi) of a bit string whose word lo is
/// words[0] (i at or past bit 64 lo), or npos.
std::size_t next_bit(const std::uint64_t* words, std::size_t lo, std::size_t hi, std::size_t i) {
  std::size_t w = i / 64;
  if (w >= hi) return npos;
  std::uint64_t word = words[w - lo] & (~std::uint64_t{0} << (i % 64));
  while (true) {
    if (word != 0) return w * 64 + static_cast<std::size_t>(std::countr_zero(word));
    if (++w >= hi) return npos;
    word = words[w - lo];
  }
}

/// A fixed-size set of vertices.
class vertex_set {
 public:
  vertex_set() = default;
  explicit vertex_set(std::size_t n) : words_((n + 63) / 64, 0), size_(n) {}
  void set(std::size_t i) { words_[i / 64] |= bit(i); }
  void reset(std::size_t i) { words_[i / 64] &= ~bit(i); }
  bool test(std::size_t i) const { return (words_[i / 64] & bit(i)) != 0; }
  /// The first element at or after i, or npos.
  std::size_t next(std::size_t i) const { return next_bit(words_.data(), 0, words_.size(), i); }
  std::size_t first() const { return next(0); }
  /// The first index at or after i, below the set's capacity, that is NOT an element; npos
  /// when none.
  std::size_t next_absent(std::size_t i) const {
    std::size_t w = i / 64;
    if (w >= words_.size()) return npos;
    std::uint64_t word = ~words_[w] & (~std::uint64_t{0} << (i % 64));
    while (true) {
      if (word != 0) {
        const std::size_t at = w * 64 + static_cast<std::size_t>(std::countr_zero(word));
        return at < size_ ? at : npos;
      }
      if (++w >= words_.size()) return npos;
      word = ~words_[w];
    }
  }
  /// The last element at or before i, or npos.
  std::size_t prev(std::size_t i) const {
    std::size_t w = i / 64;
    std::uint64_t word = words_[w] & (~std::uint64_t{0} >> (63 - i % 64));
    while (true) {
      if (word != 0) return w * 64 + 63 - static_cast<std::size_t>(std::countl_zero(word));
      if (w-- == 0) return npos;
      word = words_[w];
    }
  }
  std::size_t last() const {
    for (std::size_t w = words_.size(); w-- > 0;)
      if (words_[w] != 0)
        return w * 64 + 63 - static_cast<std::size_t>(std::countl_zero(words_[w]));
    return npos;
  }
  bool empty() const {
    for (std::uint64_t w : words_)
      if (w != 0) return false;
    return true;
  }
  std::size_t count() const {
    std::size_t c = 0;
    for (std::uint64_t w : words_) c += bit_count(w);
    return c;
  }
  void operator&=(const vertex_set& o) {
    for (std::size_t w = 0; w < words_.size(); ++w) words_[w] &= o.words_[w];
  }
  void operator|=(const vertex_set& o) {
    for (std::size_t w = 0; w < words_.size(); ++w) words_[w] |= o.words_[w];
  }
  void remove(const vertex_set& o) {
    for (std::size_t w = 0; w < words_.size(); ++w) words_[w] &= ~o.words_[w];
  }
  std::size_t word_count() const { return words_.size(); }
  std::uint64_t word(std::size_t w) const { return words_[w]; }
  const std::uint64_t* words() const { return words_.data(); }
  std::uint64_t* words() { return words_.data(); }
  /// Removes the elements above `after`; those at or below it may stay.
  void clear_above(std::size_t after) {
    std::fill(
        words_.begin() + static_cast<std::ptrdiff_t>(std::min((after + 1) / 64, words_.size())),
        words_.end(), 0);
  }
  /// this & the elements of `list`.
  vertex_set and_list(const std::vector<std::uint32_t>& list) const {
    vertex_set out(size_);
    for (std::uint32_t j : list)
      if (test(j)) out.set(j);
    return out;
  }
  /// this & other, keeping only elements above `after`.
  vertex_set and_above(const vertex_set& other, std::size_t after) const {
    vertex_set out;
    out.words_.assign(words_.size(), 0);
    out.size_ = size_;
    const std::size_t from = (after + 1) / 64;
    for (std::size_t w = from; w < words_.size(); ++w) out.words_[w] = words_[w] & other.words_[w];
    if (from < words_.size()) out.words_[from] &= ~std::uint64_t{0} << ((after + 1) % 64);
    return out;
  }

 private:
  static std::uint64_t bit(std::size_t i) { return std::uint64_t{1} << (i % 64); }
  std::vector<std::uint64_t> words_;
  std::size_t size_ = 0;  // capacity: elements are below it
};

/// A vertex's neighbours among `universe` vertices: a list while they are at most `limit`
/// (its capacity included), else a bit set over the universe. While a pool's graph is built
/// and peeled the limit is n / 32, where a list stops being smaller than a bit set: a sparse
/// graph (long identified codes: tens of neighbours among tens of thousands) then costs its
/// edges, and a dense one no more than a bit matrix; a row whose screened candidates exceed
/// it starts as the bit set, so without a conflict screen the rows are bits, as a bit
/// matrix's. The search's rows (its neighbours above each vertex) are listed while they are
/// fewer than a row's words, where the list is the faster way.
class neighbour_row {
 public:
  neighbour_row() = default;
  neighbour_row(std::size_t universe, std::size_t limit) : universe_(universe), limit_(limit) {}
  std::size_t size() const { return size_; }
  bool listed() const { return !dense_; }
  const std::vector<std::uint32_t>& list() const { return list_; }  // REQUIRES: listed()
  const vertex_set& bits() const { return bits_; }                   // REQUIRES: !listed()
  /// Prepares for `most` neighbours in all: the bit set at once where a list would outgrow
  /// the limit (no list grown and copied), else room for the list.
  void reserve(std::size_t most) {
    if (dense_) return;
    if (most <= limit_) return list_.reserve(most);
    bits_ = vertex_set(universe_);
    for (std::uint32_t x : list_) bits_.set(x);
    std::vector<std::uint32_t>().swap(list_);
    dense_ = true;
  }
  void add(std::size_t j) {
    ++size_;
    if (!dense_ && list_.size() == limit_) reserve(limit_ + 1);  // one more: the bit set
    if (dense_) return bits_.set(j);
    // Grown by doubling, but never past the limit.
    if (list_.size() == list_.capacity()) list_.reserve(std::min(2 * list_.size() + 4, limit_));
    list_.push_back(static_cast<std::uint32_t>(j));
  }
  /// Calls f(j) for every neighbour j.
  template <class F>
  void for_each(F&& f) const {
    if (!dense_) {
      for (std::uint32_t j : list_) f(static_cast<std::size_t>(j));
      return;
    }
    for (std::size_t j = bits_.first(); j != npos; j = bits_.next(j + 1)) f(j);
  }
  /// Calls f(j) for every neighbour j above i, ascending, where those were added first and
  /// ascending (as the graph adds a row's neighbours above it before those below).
  template <class F>
  void for_each_above(std::size_t i, F&& f) const {
    if (!dense_) {
      for (std::uint32_t j : list_) {
        if (j <= i) return;
        f(static_cast<std::size_t>(j));
      }
      return;
    }
    for (std::size_t j = bits_.next(i + 1); j != npos; j = bits_.next(j + 1)) f(j);
  }

 private:
  std::size_t universe_ = 0, limit_ = 0;
  std::vector<std::uint32_t> list_;
  vertex_set bits_;
  std::size_t size_ = 0;
  bool dense_ = false;
};

/// Sorts `keys` and drops repeats, unless they are so already.
void ascending_distinct(std::vector<std::uint64_t>& keys) {
  if (std::adjacent_find(keys.begin(), keys.end(), std::greater_equal<>()) == keys.end())
    return;
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
}

/// The pairs of a pool refused by their conflict keys (family_query::conflicts), a row at a
/// time: the OR of the vertices holding a key the row's code shows and of those showing a
/// key it holds. Off (every pair asked) without keys, or when the vertex sets would take
/// more than max_bytes.
class conflict_screen {
 public:
  static constexpr std::size_t max_bytes = std::size_t{16} << 20;

  /// Computes the keys of every code in parallel (in the caller's task arena). Stopped part
  /// way (control), the screen is off: its graph is not kept (build_graph).
  conflict_screen(const ordered_pool& pool, const family_query& query, const run_control& control)
      : n_(pool.codes.size()) {
    if (!query.conflicts) return;
    // Each code's keys ascending and distinct (keys combined from constraints may not be),
    // so each code's indices come from one walk along the keys shown in the pool. The held
    // keys (a few hundred a code) are not kept: they are computed again once the shown keys
    // are known, and indexed at once.
    using key_list = std::vector<std::uint64_t>;
    std::vector<key_list> shown_by_code(n_);
    tbb::parallel_for(std::size_t{0}, n_, [&](std::size_t v) {
      if (control.stopped()) return;
      shown_by_code[v] = query.conflicts(*pool.codes[v]).shown;
      ascending_distinct(shown_by_code[v]);
    });
    if (control.stopped()) return;
    // The keys some code shows, once: only they refuse anything.
    auto united = [](const key_list& a, const key_list& b) {
      key_list out;
      out.reserve(a.size() + b.size());
      std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
      return out;
    };
    const key_list shown = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, n_), key_list{},
        [&](const tbb::blocked_range<std::size_t>& r, key_list acc) {
          for (std::size_t v = r.begin(); v != r.end() && !control.stopped(); ++v)
            if (const key_list& more = shown_by_code[v];
                !std::includes(acc.begin(), acc.end(), more.begin(), more.end()))
              acc = united(acc, more);
          return acc;
        },
        united);
    if (control.stopped()) return;
    if (2 * shown.size() * ((n_ + 63) / 64) * sizeof(std::uint64_t) > max_bytes) return;
    shows_.resize(n_);
    holds_.resize(n_);
    auto index = [&](const key_list& from, std::vector<std::uint32_t>& to) {
      to.reserve(std::min(from.size(), shown.size()));
      auto at = shown.begin();
      for (std::uint64_t key : from) {
        at = std::lower_bound(at, shown.end(), key);
        if (at == shown.end()) break;
        if (*at == key) to.push_back(static_cast<std::uint32_t>(at - shown.begin()));
      }
    };
    tbb::parallel_for(std::size_t{0}, n_, [&](std::size_t v) {
      if (control.stopped()) return;
      index(shown_by_code[v], shows_[v]);
      key_list().swap(shown_by_code[v]);
      key_list held = query.conflicts(*pool.codes[v]).held;
      ascending_distinct(held);
      index(held, holds_[v]);
    });
    if (control.stopped()) {
      shows_.clear();
      holds_.clear();
      return;
    }
    index_vertices(shown.size());
    on_ = true;
    disjoint_shown_ = true;
    for (std::size_t v = 0; v < n_ && disjoint_shown_; ++v)
      disjoint_shown_ = std::includes(holds_[v].begin(), holds_[v].end(), shows_[v].begin(),
                                      shows_[v].end());
  }

  /// The same screen over the vertices renamed: vertex r of the result is vertex order[r]
  /// here. REQUIRES: order is a permutation of 0..size() - 1.
  conflict_screen renamed(const std::vector<std::uint32_t>& order) const {
    return conflict_screen(*this, order);
  }

  std::size_t size() const { return n_; }
  /// Whether the screen is on: the keys are indexed and refuse pairs.
  bool on() const { return on_; }
  /// Whether the screen is on and every code holds each key it shows. Then the codes of a
  /// clique show pairwise disjoint keys: a key two of them showed would be shown by one and
  /// held by the other.
  bool shown_disjoint_in_cliques() const { return on_ && disjoint_shown_; }
  /// With the screen on: the keys some code shows (indices 0..keys() - 1, every shown key
  /// among them), how many v shows, and the indices of those v holds.
  std::size_t keys() const { return showing_.size(); }
  std::size_t shown_by(std::size_t v) const { return shows_[v].size(); }
  const std::vector<std::uint32_t>& held_keys(std::size_t v) const { return holds_[v]; }

  /// Sets `out` (of the pool's size) to the vertices above v refused with v; none when the
  /// screen is off. Only the words from v + 1's on are touched: a row needs no more, and the
  /// rows' ORs are the graph's largest cost.
  void refused_above(std::size_t v, vertex_set& out) const {
    if (!on_) return out.clear_above(v);
    std::vector<const std::uint64_t*> sets;
    sets.reserve(shows_[v].size() + holds_[v].size());
    for (std::uint32_t k : shows_[v]) sets.push_back(holding_[k].words());
    for (std::uint32_t k : holds_[v]) sets.push_back(showing_[k].words());
    // A block of words at a time, left as soon as every pair in it is refused: the keys
    // refuse nearly every pair of a long pool (under the ideal receiver they decide, and a
    // row keeps a few dozen neighbours among tens of thousands), so most blocks are full
    // long before the row's last key (docs/design.md section 5, "Pairs refused by their
    // factors").
    constexpr std::size_t block = 16;
    constexpr std::uint64_t all = ~std::uint64_t{0};
    std::uint64_t* row = out.words();
    const std::size_t words = out.word_count();
    for (std::size_t b = (v + 1) / 64; b < words; b += block) {
      const std::size_t width = std::min(block, words - b);
      std::array<std::uint64_t, block> acc{};
      for (const std::uint64_t* set : sets) {
        std::uint64_t full = all;
        for (std::size_t w = 0; w < width; ++w) full &= acc[w] |= set[b + w];
        if (full == all) break;
      }
      std::copy_n(acc.begin(), width, row + b);
    }
  }

 private:
  conflict_screen(const conflict_screen& from, const std::vector<std::uint32_t>& order)
      : n_(from.n_), on_(from.on_), disjoint_shown_(from.disjoint_shown_) {
    if (!on_) return;
    shows_.resize(n_);
    holds_.resize(n_);
    for (std::size_t r = 0; r < n_; ++r) {
      shows_[r] = from.shows_[order[r]];
      holds_[r] = from.holds_[order[r]];
    }
    index_vertices(from.keys());
  }

  /// Each key's vertices, from the vertices' keys.
  void index_vertices(std::size_t keys) {
    showing_.assign(keys, vertex_set(n_));
    holding_.assign(keys, vertex_set(n_));
    for (std::size_t v = 0; v < n_; ++v) {
      for (std::uint32_t k : shows_[v]) showing_[k].set(v);
      for (std::uint32_t k : holds_[v]) holding_[k].set(v);
    }
  }

  std::size_t n_;
  bool on_ = false;
  bool disjoint_shown_ = false;
  std::vector<std::vector<std::uint32_t>> shows_, holds_;  // per vertex: indices of its keys
  std::vector<vertex_set> showing_, holding_;              // per key: the vertices with it
};

/// Proves, without building a pool's graph, that it holds no N-clique, where the conflict
/// keys make that cheap (docs/design.md section 5, "Lengths proven empty by counting keys").
/// It searches the cliques of the screen's graph, the pairs no conflict key refuses: a
/// supergraph of the compatibility graph, so when that holds no N-clique neither does the
/// graph. When every code holds what it shows, the codes of such a clique show pairwise
/// disjoint keys, and none shows a key another holds. With K the keys shown in the pool and
/// the codes in order of (count x of keys shown, vertex), a clique's first code has
/// (N - 1) x plus the keys it holds at most K (a root, may_root; so x <= K / N), and once
/// some codes are taken, the k still to come show at least k
/// times the least count among them, all within the keys no code taken holds. Those bounds
/// cut the search from every root. A code's row (its later neighbours in the screen's graph)
/// is computed when the search first takes the code, by the screen's refused_above as the
/// graph's rows are.
/// The proof is worth trying where the roots are at most a root_share of the pool (few
/// codes show few keys: many beacons in a narrow window); it gives up (proves nothing)
/// when it meets a clique, when it asks for more rows than half the pool (or min_rows) or
/// takes more codes than nodes_per_code per code of the pool (or min_nodes), or when
/// stopped. Each root's search depends on the pool alone, so whether the rows and nodes
/// stay within those limits, and the verdict, do not depend on the threads.
class key_count_proof {
 public:
  static constexpr std::size_t root_share = 8;
  static constexpr std::size_t max_key_words = 4;
  /// Rows the proof may ask for: half the pool, or this many (small pools cost little).
  static constexpr std::size_t min_rows = 4096;
  /// Codes it may take (search nodes): this many per code of the pool, or min_nodes. Pools
  /// whose counts prune nothing could otherwise keep it listing cliques of N - 1 codes.
  static constexpr std::uint64_t nodes_per_code = 256, min_nodes = std::uint64_t{1} << 20;

  /// Whether the keys count: every code holds what it shows, and there are at most
  /// 64 max_key_words keys.
  static bool counts(const conflict_screen& screen, std::size_t need) {
    return screen.shown_disjoint_in_cliques() && need >= 2 && screen.size() >= need &&
           screen.keys() <= 64 * max_key_words;
  }

  /// Whether the keys count and the roots are few enough for the proof to cost less than
  /// the graph.
  static bool worth_trying(const conflict_screen& screen, std::size_t need) {
    if (!counts(screen, need)) return false;
    std::size_t roots = 0;
    for (std::size_t v = 0; v < screen.size(); ++v) roots += may_root(screen, v, need) ? 1 : 0;
    return roots * root_share <= screen.size();
  }

  /// Whether v may be the first code of a clique of `need` (in order of keys shown): the
  /// others show at least as many keys each, pairwise disjoint and none held by v (each
  /// would be refused with v), so need - 1 times v's count fits in the keys v does not
  /// hold. Implies need times v's count is at most the keys (v holds what it shows).
  static bool may_root(const conflict_screen& screen, std::size_t v, std::size_t need) {
    return (need - 1) * screen.shown_by(v) + screen.held_keys(v).size() <= screen.keys();
  }

  /// Whether the screen's graph provably holds no clique of `need` codes (the keys must
  /// count).
  static bool clique_free(const conflict_screen& screen, std::size_t need,
                          const run_control& control) {
    const std::size_t n = screen.size();
    key_count_proof proof(screen, control);
    std::size_t roots = 0;
    while (roots < n && proof.count(roots) * need <= proof.keys_) ++roots;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, roots), [&](const auto& range) {
      for (std::size_t r = range.begin(); r != range.end(); ++r) {
        if (proof.open_) return;
        if (proof.grows_from(r, need)) proof.open_ = true;
      }
    });
    return !proof.open_ && !control.stopped();
  }

 private:
  /// A set of key indices.
  struct key_mask {
    std::array<std::uint64_t, max_key_words> words{};
    void set(std::uint32_t k) { words[k / 64] |= std::uint64_t{1} << (k % 64); }
    key_mask operator|(const key_mask& o) const {
      key_mask m;
      for (std::size_t i = 0; i < max_key_words; ++i) m.words[i] = words[i] | o.words[i];
      return m;
    }
    std::size_t count() const {
      std::size_t c = 0;
      for (std::uint64_t w : words) c += bit_count(w);
      return c;
    }
  };

  /// The codes renamed by rank: a clique is taken in rank order.
  key_count_proof(const conflict_screen& screen, const run_control& control)
      : control_(control),
        ranked_(screen.renamed(by_rank(screen))),
        keys_(ranked_.keys()),
        n_(screen.size()),
        max_nodes_(std::max(nodes_per_code * n_, min_nodes)),
        held_(n_),
        rows_(n_),
        once_(n_) {
    for (std::size_t r = 0; r < n_; ++r)
      for (std::uint32_t k : ranked_.held_keys(r)) held_[r].set(k);
  }

  /// The vertices in order of (keys shown, vertex).
  static std::vector<std::uint32_t> by_rank(const conflict_screen& screen) {
    std::vector<std::uint32_t> vertex(screen.size());
    std::iota(vertex.begin(), vertex.end(), 0);
    std::stable_sort(vertex.begin(), vertex.end(), [&](std::uint32_t a, std::uint32_t b) {
      return screen.shown_by(a) < screen.shown_by(b);
    });
    return vertex;
  }

  /// Keys shown by rank r.
  std::size_t count(std::size_t r) const { return ranked_.shown_by(r); }

  /// Whether some clique has root r as its first code, or the rows or nodes ran out, or
  /// the run was stopped.
  bool grows_from(std::size_t r, std::size_t need) {
    if (!may_root(ranked_, r, need)) return false;  // before its row: grows() would refuse it
    const vertex_set* row = later_neighbours(r);
    if (row == nullptr || control_.stopped()) return true;
    const std::vector<std::uint32_t> candidates = joining(*row, r, held_[r], need - 1);
    if (candidates.size() <= row->word_count())
      return grows(candidates, nullptr, held_[r], need - 1);
    // More candidates than a row has words (a root that shows few keys clashes with few
    // codes): each code taken first meets them in a word-wise AND with its row.
    vertex_set dense(n_);
    for (std::uint32_t j : candidates) dense.set(j);
    return grows(candidates, &dense, held_[r], need - 1);
  }

  /// Whether k more codes of `candidates` (ascending rank, each a neighbour of the codes
  /// taken; also held in `dense` when not null) can complete a clique, or the rows or nodes
  /// ran out, or the run was stopped.
  /// `blocked` masks the keys the codes taken hold: a candidate shows none of them (it would
  /// be refused), and the k codes show pairwise disjoint keys, so their counts sum to at
  /// most the keys left.
  bool grows(const std::vector<std::uint32_t>& candidates, const vertex_set* dense,
             const key_mask& blocked, std::size_t k) {
    const std::size_t left = keys_ - blocked.count();
    for (std::size_t at = 0; at + k <= candidates.size(); ++at) {
      const std::uint32_t i = candidates[at];
      // i and the k - 1 codes after it each show at least count(i) keys.
      if (k * count(i) > left) return false;
      if (k == 1) return true;
      const key_mask now = blocked | held_[i];
      // The k - 1 codes after i show at least count(i) keys each, none held by i.
      const std::size_t after_i = keys_ - now.count();
      if ((k - 1) * count(i) > after_i) continue;
      const vertex_set* row = later_neighbours(i);
      if (row == nullptr || open_ || control_.stopped() || ++nodes_ > max_nodes_) return true;
      std::vector<std::uint32_t> next;
      if (dense != nullptr) {
        next = joining(dense->and_above(*row, i), i, now, k - 1);
      } else {
        for (std::size_t b = at + 1; b < candidates.size(); ++b)
          if (row->test(candidates[b]) && may_join(i, now, candidates[b], k - 1))
            next.push_back(candidates[b]);
      }
      // The k - 1 least counts of next are those of its first k - 1 codes.
      if (next.size() + 1 < k) continue;
      std::size_t least = 0;
      for (std::size_t b = 0; b + 1 < k; ++b) least += count(next[b]);
      if (least <= after_i && grows(next, nullptr, now, k - 1)) return true;
    }
    return false;
  }

  /// The codes of `from` after i that may join it (may_join), ascending.
  std::vector<std::uint32_t> joining(const vertex_set& from, std::size_t i, const key_mask& now,
                                     std::size_t k) const {
    std::vector<std::uint32_t> out;
    for (std::size_t j = from.next(i + 1); j != npos; j = from.next(j + 1))
      if (may_join(i, now, j, k)) out.push_back(static_cast<std::uint32_t>(j));
    return out;
  }

  /// Whether j, after code i, can be one of the k codes still to come, with the keys `now`
  /// blocked: the k - 1 others each show at least count(i) keys, none blocked or held by j.
  bool may_join(std::size_t i, const key_mask& now, std::size_t j, std::size_t k) const {
    return k < 2 || (k - 1) * count(i) <= keys_ - (now | held_[j]).count();
  }

  /// Rank r's neighbours of higher rank in the screen's graph, computed once (by whichever
  /// thread asks first); null once more rows were asked for than half the pool (or
  /// min_rows).
  const vertex_set* later_neighbours(std::size_t r) {
    std::call_once(once_[r], [&] {
      if (++rows_asked_ > std::max(n_ / 2, min_rows)) return;
      vertex_set refused(n_);
      ranked_.refused_above(r, refused);
      auto row = std::make_unique<vertex_set>(n_);
      for (std::size_t j = refused.next_absent(r + 1); j != npos; j = refused.next_absent(j + 1))
        row->set(j);
      rows_[r] = std::move(row);
    });
    return rows_[r].get();
  }

  const run_control& control_;
  conflict_screen ranked_;  // vertex r: rank r
  std::size_t keys_, n_;
  std::uint64_t max_nodes_;
  std::vector<key_mask> held_;                     // per rank: keys held
  std::vector<std::unique_ptr<vertex_set>> rows_;  // per rank, once asked
  std::vector<std::once_flag> once_;
  std::atomic<std::size_t> rows_asked_{0};
  std::atomic<std::uint64_t> nodes_{0};
  std::atomic<bool> open_{false};  // a clique met, or rows or nodes ran out: nothing proven
};

}  // namespace

bool key_count_proves_clique_free(const ordered_pool& pool, const family_query& query,
                                  std::size_t need) {
  const run_control unstopped;
  const conflict_screen screen(pool, query, unstopped);
  return key_count_proof::counts(screen, need) &&
         key_count_proof::clique_free(screen, need, unstopped);
}

namespace {

/// What a root of a level's search (a vertex branched on first) leaves its child, whatever
/// the search's limit and floor: whether a child is searched at all (a local set needs
/// enough candidates), the k largest means of its candidates (the floor bound) and their
/// colouring bound (level_search::root_child_cut).
struct root_bound {
  bool local = false;     // the child is a local set
  bool searched = false;  // a child is searched (not a local set with too few candidates)
  big_int top;            // the sum of the k largest means of the child's candidates
  std::optional<big_int> colour;
};

/// A level's roots in branching order and the bounds of the first bound.size() of them,
/// computed in parallel as the searches of the level reach them, and read by every search
/// of it after (each class of a pass, the front, the tie counts).
struct level_roots {
  std::vector<std::size_t> vertex;
  std::vector<root_bound> bound;
};

/// One pool's compatibility graph after peeling, vertices in candidate order.
struct pool_graph {
  const ordered_pool* pool = nullptr;
  int index = 0;
  std::size_t n = 0;
  std::vector<int> position;  // candidate position of each vertex
  std::vector<int> level;     // worst level of each vertex
  /// The neighbours above each vertex, listed (ascending) while fewer than a row's words (a
  /// sparse graph), else a bit row: the search meets a listed vertex's neighbours one by
  /// one, the others' word by word.
  std::vector<neighbour_row> above;
  std::vector<vertex_set> at_level;  // vertices of each worst level
  std::vector<big_int> mean;         // means over a common denominator
  big_int denominator = 1;
  std::vector<big_int> suffix;  // suffix[v * (N + 1) + k]: k smallest means among v..n-1
  int first_level = -1;         // the first level with N vertices at or below it
  bool settled_by_keys = false;  // the key-count proof showed it holds no N-clique
  /// Per level, its roots' bounds so far (family_query::root_bounds); filled by the
  /// searches, which run one at a time.
  mutable std::vector<std::unique_ptr<level_roots>> roots;
};

/// The edges of a sparse graph, each held once by its end of lower rank (degree, then
/// index), so that a vertex holds at most about sqrt(2E) of them and each triangle is met
/// once, from its vertex of least rank. It peels the edges that lie in too few triangles to
/// be in an N-clique (docs/design.md section 5, "Edges in too few triangles are peeled").
class ranked_edges {
 public:
  /// The most edges held: their indices are 32-bit, and this one means none.
  static constexpr std::size_t most = std::numeric_limits<std::uint32_t>::max();

  /// The edges among `alive` of `rows` (`degree`: each alive vertex's alive neighbours);
  /// each row is released once read.
  ranked_edges(std::vector<neighbour_row>& rows, const vertex_set& alive,
               const std::vector<std::size_t>& degree)
      : n_(rows.size()), offset_(rows.size() + 1, 0) {
    auto before = [&](std::size_t a, std::size_t b) {
      return degree[a] != degree[b] ? degree[a] < degree[b] : a < b;
    };
    for (std::size_t i = alive.first(); i != npos; i = alive.next(i + 1))
      rows[i].for_each([&](std::size_t j) { offset_[i + 1] += alive.test(j) && before(i, j); });
    std::partial_sum(offset_.begin(), offset_.end(), offset_.begin());
    target_.resize(offset_.back());
    for (std::size_t i = alive.first(); i != npos; i = alive.next(i + 1)) {
      std::size_t at = offset_[i];
      rows[i].for_each([&](std::size_t j) {
        if (alive.test(j) && before(i, j)) target_[at++] = static_cast<std::uint32_t>(j);
      });
      rows[i] = neighbour_row();
    }
  }

  /// Peels the graph to its truss: the largest subgraph each of whose edges lies in at
  /// least `least` of its triangles (an N-clique's edges lie in N - 2 of its own). One count
  /// over every edge removes most of a sparse graph's, with bytes for counts; the rest are
  /// then peeled one at a time, each removal taking its triangles from the counts of their
  /// other two edges. Stopped, it returns with a subgraph that still holds the truss.
  void peel(std::size_t least, const run_control& control) {
    if (least == 0) return;
    {
      const std::vector<std::uint8_t> count = triangles<std::uint8_t>(control);
      if (control.stopped()) return;
      keep([&](std::size_t e) { return count[e] >= std::min<std::size_t>(least, 255); });
    }
    std::vector<std::uint32_t> count = triangles<std::uint32_t>(control);
    if (control.stopped()) return;
    // Each vertex's edges, either end, as (other end, edge).
    std::vector<std::size_t> at(n_ + 1, 0);
    std::vector<std::uint32_t> source(target_.size());
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t e = offset_[i]; e < offset_[i + 1]; ++e)
        ++at[i + 1], ++at[target_[e] + 1], source[e] = static_cast<std::uint32_t>(i);
    std::partial_sum(at.begin(), at.end(), at.begin());
    std::vector<std::pair<std::uint32_t, std::uint32_t>> incident(2 * target_.size());
    {
      std::vector<std::size_t> next(at.begin(), at.end() - 1);
      for (std::size_t e = 0; e < target_.size(); ++e) {
        incident[next[source[e]]++] = {target_[e], static_cast<std::uint32_t>(e)};
        incident[next[target_[e]]++] = {source[e], static_cast<std::uint32_t>(e)};
      }
    }
    std::vector<std::uint8_t> doomed(target_.size(), 0), gone(target_.size(), 0);
    std::vector<std::uint32_t> queue;
    for (std::size_t e = 0; e < count.size(); ++e)
      if (count[e] < least) doomed[e] = 1, queue.push_back(static_cast<std::uint32_t>(e));
    // Vertex x's edges not gone: at[x] .. end[x] - 1, each list compacted as it is read.
    std::vector<std::size_t> end(at.begin() + 1, at.end());
    auto live = [&](std::size_t x) {
      std::size_t kept = at[x];
      for (std::size_t k = at[x]; k < end[x]; ++k)
        if (!gone[incident[k].second]) incident[kept++] = incident[k];
      end[x] = kept;
    };
    std::vector<std::uint32_t> edge_to(n_, none);
    while (!queue.empty()) {
      if (control.stopped()) return;
      const std::uint32_t e = queue.back();
      queue.pop_back();
      const std::size_t u = source[e], v = target_[e];
      live(u);
      live(v);
      for (std::size_t k = at[u]; k < end[u]; ++k) edge_to[incident[k].first] = incident[k].second;
      for (std::size_t k = at[v]; k < end[v]; ++k) {
        const auto [w, f] = incident[k];
        if (edge_to[w] == none) continue;
        for (const std::uint32_t x : {f, edge_to[w]})  // the triangle (u, v, w) goes
          if (!doomed[x] && --count[x] < least) doomed[x] = 1, queue.push_back(x);
      }
      for (std::size_t k = at[u]; k < end[u]; ++k) edge_to[incident[k].first] = none;
      gone[e] = 1;
    }
    keep([&](std::size_t e) { return !doomed[e]; });
  }

  /// Each vertex's neighbours above it (in index order, ascending) as lists: offsets into
  /// the targets, as offset_ and target_.
  std::pair<std::vector<std::size_t>, std::vector<std::uint32_t>> above() const {
    std::vector<std::size_t> offset(n_ + 1, 0);
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t e = offset_[i]; e < offset_[i + 1]; ++e)
        ++offset[std::min<std::size_t>(i, target_[e]) + 1];
    std::partial_sum(offset.begin(), offset.end(), offset.begin());
    std::vector<std::uint32_t> target(target_.size());
    std::vector<std::size_t> at(offset.begin(), offset.end() - 1);
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t e = offset_[i]; e < offset_[i + 1]; ++e) {
        const std::size_t j = target_[e];
        target[at[std::min(i, j)]++] = static_cast<std::uint32_t>(std::max(i, j));
      }
    for (std::size_t i = 0; i < n_; ++i)
      std::sort(target.begin() + static_cast<std::ptrdiff_t>(offset[i]),
                target.begin() + static_cast<std::ptrdiff_t>(offset[i + 1]));
    return {std::move(offset), std::move(target)};
  }

 private:
  /// Each edge's triangles among the edges held, up to Count's largest, in parallel:
  /// vertex u marks its edges' other ends, and each edge (u, v) meets the triangles
  /// (u, v, w) through v's edges. Each worker counts into its own array (no atomics, no
  /// cache lines shared), summed after.
  template <class Count>
  std::vector<Count> triangles(const run_control& control) const {
    struct worker {
      std::vector<std::uint32_t> edge_to;
      std::vector<Count> count;
    };
    tbb::enumerable_thread_specific<worker> workers;
    beams::detail::with_worker_limit(control, [&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n_), [&](const auto& range) {
        worker& w = workers.local();
        if (w.edge_to.empty()) w.edge_to.assign(n_, none), w.count.assign(target_.size(), 0);
        auto add = [](Count& c) {
          c = static_cast<Count>(c + (c != std::numeric_limits<Count>::max()));
        };
        for (std::size_t u = range.begin(); u != range.end(); ++u) {
          if (control.stopped()) return;
          for (std::size_t e = offset_[u]; e < offset_[u + 1]; ++e)
            w.edge_to[target_[e]] = static_cast<std::uint32_t>(e);
          for (std::size_t e = offset_[u]; e < offset_[u + 1]; ++e) {
            const std::size_t v = target_[e];
            for (std::size_t f = offset_[v]; f < offset_[v + 1]; ++f)
              if (const std::uint32_t h = w.edge_to[target_[f]]; h != none) {
                add(w.count[e]);
                add(w.count[f]);
                add(w.count[h]);
              }
          }
          for (std::size_t e = offset_[u]; e < offset_[u + 1]; ++e) w.edge_to[target_[e]] = none;
        }
      });
    });
    std::vector<Count> count(target_.size(), 0);
    for (const worker& w : workers)
      for (std::size_t e = 0; e < w.count.size(); ++e)
        count[e] = static_cast<Count>(
            std::min<std::uint64_t>(std::numeric_limits<Count>::max(), count[e] + w.count[e]));
    return count;
  }

  /// Keeps the edges e with keep(e), in their order.
  template <class Keep>
  void keep(Keep&& keep) {
    std::size_t kept = 0;
    for (std::size_t i = 0; i < n_; ++i) {
      const std::size_t from = offset_[i];
      offset_[i] = kept;
      for (std::size_t e = from; e < offset_[i + 1]; ++e)
        if (keep(e)) target_[kept++] = target_[e];
    }
    offset_[n_] = kept;
    target_.resize(kept);
  }
  static constexpr std::uint32_t none = most;

  std::size_t n_;
  std::vector<std::size_t> offset_;  // vertex i's edges: offset_[i] .. offset_[i + 1] - 1
  std::vector<std::uint32_t> target_;
};

pool_graph build_graph(const ordered_pool& pool, int index, const family_query& query,
                       const run_control& control) {
  const std::size_t n = pool.codes.size();
  if (n > std::max(query.full_graph_vertices, query.pruned_graph_vertices))
    throw std::logic_error("build_graph: a pool over the ranker's limits");
  const std::size_t need = static_cast<std::size_t>(query.ncodes);
  // `screened`: the pair's keys refuse it not (compatible_unrefused is then enough).
  auto compatible = [&](std::size_t i, std::size_t j, bool screened) {
    const scored_code& a = *pool.codes[i];
    const scored_code& b = *pool.codes[j];
    if (query.min_distance > 1 &&
        cyclic_distance_below(a.bits, b.bits, pool.length, query.min_distance))
      return false;
    if (screened && query.compatible_unrefused) return query.compatible_unrefused(a, b);
    return !query.compatible || query.compatible(a, b);
  };
  std::vector<neighbour_row> rows(n, neighbour_row(n, n / 32));
  std::optional<conflict_screen> screen;
  bool settled = false;
  auto fill = [&] {
    screen.emplace(pool, query, control);
    // A pool whose keys prove it holds no N-clique needs no graph: every vertex is peeled.
    settled = query.key_count_proof && key_count_proof::worth_trying(*screen, need) &&
              key_count_proof::clique_free(*screen, need, control);
    if (settled) return;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const auto& range) {
      vertex_set refused(n);  // one per chunk of rows
      std::vector<std::uint32_t> asked;
      for (std::size_t i = range.begin(); i != range.end(); ++i) {
        if (control.stopped()) return;  // the ranker sees the stop and keeps nothing of it
        screen->refused_above(i, refused);
        asked.clear();
        for (std::size_t j = refused.next_absent(i + 1); j != npos; j = refused.next_absent(j + 1))
          asked.push_back(static_cast<std::uint32_t>(j));
        rows[i].reserve(asked.size());
        for (std::uint32_t j : asked)
          if (compatible(i, j, screen->on())) rows[i].add(j);
      }
    });
  };
  beams::detail::with_worker_limit(control, fill);
  // Each row holds its neighbours above it, ascending; those below it follow.
  for (std::size_t i = 0; i < n; ++i)
    rows[i].for_each_above(i, [&](std::size_t j) { rows[j].add(i); });
  // Peel to the (N-1)-core: a vertex of an N-clique has N - 1 neighbours in it.
  std::vector<std::size_t> degree(n);
  vertex_set alive(n);
  for (std::size_t i = 0; i < n; ++i) degree[i] = rows[i].size(), alive.set(i);
  std::vector<std::size_t> doomed;
  for (std::size_t i = 0; i < n; ++i)
    if (degree[i] + 1 < need) doomed.push_back(i), alive.reset(i);
  while (!doomed.empty()) {
    const std::size_t v = doomed.back();
    doomed.pop_back();
    rows[v].for_each([&](std::size_t u) {
      if (alive.test(u) && degree[u]-- + 1 == need) doomed.push_back(u), alive.reset(u);
    });
    rows[v] = neighbour_row();
  }
  // Where the core is sparse (its edges as 32-bit lists take no more than its bit matrix)
  // and N >= 3, peel the edges in fewer than N - 2 triangles: a 32-bit identified pool's
  // N-cliques lie in a small part of it. The rows are then the edges kept, and a vertex is
  // kept with N - 1 of them.
  std::vector<std::size_t> above_offset;  // when peeled: the edges kept, as ranked_edges::above
  std::vector<std::uint32_t> above_target;
  const std::size_t core = alive.count();
  std::size_t edges = 0;
  for (std::size_t i = alive.first(); i != npos; i = alive.next(i + 1)) edges += degree[i];
  edges /= 2;
  if (query.truss_peeling && need >= 3 && 32 * edges <= core * core && edges < ranked_edges::most) {
    ranked_edges kept_edges(rows, alive, degree);
    kept_edges.peel(need - 2, control);  // stopped, the ranker keeps nothing of the graph
    std::tie(above_offset, above_target) = kept_edges.above();
    std::fill(degree.begin(), degree.end(), 0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t e = above_offset[i]; e < above_offset[i + 1]; ++e)
        ++degree[i], ++degree[above_target[e]];
    for (std::size_t i = alive.first(); i != npos; i = alive.next(i + 1))
      if (degree[i] + 1 < need) alive.reset(i);
  }
  const bool peeled = !above_offset.empty();
  // Calls f(j) for each neighbour j above i that may be kept, ascending.
  auto above = [&](std::size_t i, auto&& f) {
    if (!peeled) return rows[i].for_each_above(i, f);
    for (std::size_t e = above_offset[i]; e < above_offset[i + 1]; ++e) f(above_target[e]);
  };
  pool_graph g;
  g.pool = &pool;
  g.index = index;
  g.settled_by_keys = settled;
  std::vector<std::size_t> kept;
  for (std::size_t i = alive.first(); i != npos; i = alive.next(i + 1)) kept.push_back(i);
  g.n = kept.size();
  g.at_level.assign(pool.levels.size(), vertex_set(g.n));
  g.roots.resize(pool.levels.size());
  const std::size_t words = (g.n + 63) / 64;
  g.above.assign(g.n, neighbour_row(g.n, words == 0 ? 0 : words - 1));
  std::vector<std::size_t> renamed(n, npos);  // candidate position -> vertex, when kept
  for (std::size_t a = 0; a < g.n; ++a) renamed[kept[a]] = a;
  // Each kept vertex's neighbours above it renamed (ascending), each row they come from
  // released once read: a sparse pool's graph costs its edges, a dense one's bit rows grow
  // as the rows they are made from go (a pruned pool's may take a gigabyte).
  for (std::size_t a = 0; a < g.n; ++a) {
    g.position.push_back(static_cast<int>(kept[a]));
    g.level.push_back(pool.level_of[kept[a]]);
    g.at_level[static_cast<std::size_t>(g.level.back())].set(a);
    // Counted first, so each list is allocated once at its size, in vertex order: the
    // search walks the lists of ascending vertices, and they lie in ascending memory.
    std::size_t count = 0;
    above(kept[a], [&](std::size_t j) { count += renamed[j] != npos; });
    g.above[a].reserve(count);
    above(kept[a], [&](std::size_t j) {
      if (const std::size_t b = renamed[j]; b != npos) g.above[a].add(b);
    });
    rows[kept[a]] = neighbour_row();
  }
  // The means over their least common denominator, in parallel: arbitrary-precision gcds
  // and divisions, one per vertex, were a tenth of a 5-code search when sequential.
  auto lcm = [](const big_int& a, const big_int& b) {
    return a / boost::multiprecision::gcd(a, b) * b;
  };
  beams::detail::with_worker_limit(control, [&] {
    g.denominator = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, g.n), big_int(1),
        [&](const tbb::blocked_range<std::size_t>& r, big_int d) {
          for (std::size_t a = r.begin(); a != r.end(); ++a)
            if (const big_int& q = boost::multiprecision::denominator(pool.codes[kept[a]]->mean);
                d % q != 0)
              d = lcm(d, q);
          return d;
        },
        lcm);
    g.mean.assign(g.n, 0);
    tbb::parallel_for(std::size_t{0}, g.n, [&](std::size_t a) {
      const rational& m = pool.codes[kept[a]]->mean;  // exact: its denominator divides D
      g.mean[a] = boost::multiprecision::numerator(m) *
                  (g.denominator / boost::multiprecision::denominator(m));
    });
  });
  const std::size_t width = need + 1;
  g.suffix.assign((g.n + 1) * width, 0);
  std::vector<big_int> smallest;
  for (std::size_t v = g.n; v-- > 0;) {
    smallest.insert(std::upper_bound(smallest.begin(), smallest.end(), g.mean[v]), g.mean[v]);
    if (smallest.size() > need) smallest.pop_back();
    big_int sum = 0;
    for (std::size_t k = 0; k < smallest.size(); ++k) {
      sum += smallest[k];
      g.suffix[v * width + k + 1] = sum;
    }
  }
  std::vector<std::size_t> per_level(pool.levels.size(), 0);
  for (int l : g.level) ++per_level[static_cast<std::size_t>(l)];
  std::size_t cumulative = 0;
  for (std::size_t l = 0; l < per_level.size() && g.first_level < 0; ++l)
    if ((cumulative += per_level[l]) >= need) g.first_level = static_cast<int>(l);
  return g;
}

}  // namespace

std::vector<std::pair<int, std::vector<int>>> compatibility_core(const ordered_pool& pool,
                                                                 const family_query& query,
                                                                 std::size_t need) {
  family_query q = query;
  q.ncodes = static_cast<int>(need);
  const pool_graph g = build_graph(pool, 0, q, run_control{});
  std::vector<std::pair<int, std::vector<int>>> out;
  for (std::size_t a = 0; a < g.n; ++a) {
    std::vector<int> after;
    g.above[a].for_each([&](std::size_t b) { after.push_back(g.position[b]); });
    out.emplace_back(g.position[a], std::move(after));
  }
  return out;
}

namespace {

/// Node counts, the budget and the stop flag, shared by every search of one ranking.
struct search_state {
  const family_query& query;
  const run_control& control;
  progress_meter meter;
  std::uint64_t nodes = 0;
  std::uint64_t local_sets = 0;  // built by the searches (a count for tests and profiling)
  bool stopped = false;
  std::string reason;
  std::function<std::string()> note;

  search_state(const family_query& q, const run_control& c)
      : query(q), control(c), meter(c, "clique branch and bound (nodes)", 0) {}

  /// Whether the run is stopped (Ctrl-C, --time-limit): then the search stops, said so.
  bool interrupted() {
    if (!stopped && control.stopped()) {
      stopped = true;
      reason =
          "interrupted during the clique search: the families shown are the best found, not "
          "proven optimal";
    }
    return stopped;
  }

  /// Counts one node; true when the search must stop.
  bool tick() {
    if (stopped) return true;
    if (++nodes % 1024 == 0) {
      meter.add(1024, note);
      interrupted();
    }
    if (nodes > query.clique_budget) {
      stopped = true;
      reason = fmt::format(
          "the clique search stopped after {} nodes: the families shown are the best found, not "
          "proven optimal",
          query.clique_budget);
    }
    return stopped;
  }
};

/// Depth-first branch and bound over the cliques of G[worst <= level] holding a vertex of
/// `level`. `on_leaf(sum, chosen)` sees every clique whose sum is at most the limit, in
/// lexicographic order, and returns the new limit (nullopt: none); returning `done_` stops.
class level_search {
 public:
  using leaf_fn = std::function<std::optional<big_int>(const big_int&, const std::vector<int>&)>;

  level_search(const pool_graph& g, int level, search_state& state)
      : g_(g),
        level_(level),
        state_(state),
        need_(state.query.ncodes),
        repeats_(!repeat_primes(g.pool->length, state.query).empty()) {}

  /// Visits the cliques with sum <= limit; with `floor`, only subtrees that may hold a sum
  /// above it (the leaves at or below it are still shown to on_leaf when visited).
  void run(std::optional<big_int> floor, std::optional<big_int> limit, const leaf_fn& on_leaf) {
    floor_ = std::move(floor);
    limit_ = std::move(limit);
    on_leaf_ = &on_leaf;
    vertex_set all(g_.n);
    for (int l = 0; l <= level_; ++l) all |= g_.at_level[static_cast<std::size_t>(l)];
    const std::optional<big_int> root = colour_bound(all, need_);
    if (!root || (limit_ && *root > *limit_)) return;
    partial_ = 0;
    chosen_.clear();
    descend(all, need_, false);
  }

  void finish() { done_ = true; }

 private:
  /// The least possible sum of k vertices of a clique inside P, by greedy colouring in
  /// vertex (mean) order; nullopt when fewer than k colours cover P (no k-clique).
  std::optional<big_int> colour_bound(const vertex_set& p, int k) const {
    // On the words from P's first element to its last only: P is most often a small set
    // above its branching vertex.
    std::size_t lo = 0, hi = p.word_count();
    while (lo < hi && p.word(lo) == 0) ++lo;
    while (hi > lo && p.word(hi - 1) == 0) --hi;
    std::vector<std::uint64_t> rest(hi - lo), open(hi - lo);
    for (std::size_t w = lo; w < hi; ++w) rest[w - lo] = p.word(w);
    const std::size_t end = hi * 64;
    return greedy_colouring(
        rest.data(), open.data(), lo, hi, k,
        [&](std::size_t u) -> const big_int& { return g_.mean[u]; },
        [&](std::size_t u, std::uint64_t* from) {
          if (const neighbour_row& row = g_.above[u]; row.listed()) {
            for (std::uint32_t w : row.list()) {
              if (w >= end) break;
              from[w / 64 - lo] &= ~(std::uint64_t{1} << (w % 64));
            }
          } else {
            const vertex_set& adjacent = row.bits();
            for (std::size_t w = u / 64; w < hi; ++w) from[w - lo] &= ~adjacent.word(w);
          }
        });
  }

  /// The greedy colouring of colour_bound over a set held in words lo..hi - 1 (`rest`, its
  /// word w at rest[w - lo]; consumed), `open` scratch of as many words: the sum of `mean`
  /// of each of the first k classes' least element, nullopt when fewer than k classes cover
  /// the set. `remove_neighbours(u, set)` takes u's neighbours above u out of `set`.
  template <class Mean, class Remove>
  static std::optional<big_int> greedy_colouring(std::uint64_t* rest, std::uint64_t* open,
                                                 std::size_t lo, std::size_t hi, int k, Mean&& mean,
                                                 Remove&& remove_neighbours) {
    auto reset = [&](std::uint64_t* set, std::size_t u) {
      set[u / 64 - lo] &= ~(std::uint64_t{1} << (u % 64));
    };
    big_int sum = 0;
    std::size_t first = lo * 64;
    for (int c = 0; c < k; ++c) {
      std::size_t u = next_bit(rest, lo, hi, first);
      if (u == npos) return std::nullopt;
      first = u;
      sum += mean(u);  // the class minimum: the first vertex left, means ascending
      std::copy(rest, rest + (hi - lo), open);
      // Each vertex taken is the least of `open`, so only its neighbours above it matter.
      while (u != npos) {
        reset(rest, u);
        reset(open, u);
        remove_neighbours(u, open);
        u = next_bit(open, lo, hi, u + 1);
      }
    }
    return sum;
  }

  bool over(const big_int& bound) const { return limit_ && bound > *limit_; }

  /// Whether a candidate set holds a vertex of the level. A child without one, below a
  /// node without one, holds no clique of the level: it is cut before its bounds, which
  /// are most of a root's cost (its descend would return at once, counting no node).
  bool holds_level(const std::vector<std::uint32_t>& members) const {
    return std::any_of(members.begin(), members.end(),
                       [&](std::uint32_t u) { return g_.level[u] == level_; });
  }
  bool holds_level(const vertex_set& p) const {
    const vertex_set& here = g_.at_level[static_cast<std::size_t>(level_)];
    for (std::size_t w = 0; w < p.word_count(); ++w)
      if ((p.word(w) & here.word(w)) != 0) return true;
    return false;
  }

  /// Whether every k-clique inside the set, added to `sum`, stays at or below the floor: the
  /// k largest means of the set bound any k of its vertices from above.
  template <class... Set>
  bool below_floor(const big_int& sum, Set&&... set) const {
    return floor_ && below_floor_sum(sum + top_means(set...));
  }

  /// Whether a clique summing to at most `most` stays at or below the floor.
  bool below_floor_sum(const big_int& most) const { return floor_ && most <= *floor_; }

  /// The sum of the k largest means of P (of all of P when it is smaller).
  big_int top_means(const vertex_set& p, int k) const {
    big_int most = 0;
    std::size_t u = p.last();
    for (int c = 0; c < k && u != npos; ++c) {
      most += g_.mean[u];
      u = u == 0 ? npos : p.prev(u - 1);
    }
    return most;
  }

  void descend(const vertex_set& p, int left, bool has_level) {
    // Without a level vertex yet, the branching vertex must be at or before the last one.
    std::size_t last = npos;
    if (!has_level) {
      vertex_set here = p;
      here &= g_.at_level[static_cast<std::size_t>(level_)];
      last = here.last();
      if (last == npos) return;
    }
    const bool roots = chosen_.empty() && state_.query.root_bounds;
    std::size_t root = 0;  // v is the level's root `root`
    for (std::size_t v = p.first(); v != npos; v = p.next(v + 1), ++root) {
      if (!has_level && v > last) return;
      const bool more = node(v, left, has_level, [&](const big_int& sum, bool with_level) {
        if (roots && root_child_cut(root, v, p, sum, left)) return;
        if (g_.above[v].listed() && state_.query.local_sets) {
          // Fewer than left - 1 candidates: the colouring would find too few colours.
          std::vector<std::uint32_t> members = later_neighbours(p, v);
          if (members.size() + 1 >= static_cast<std::size_t>(left) &&
              (with_level || holds_level(members)))
            child(sum, left - 1, with_level, local(std::move(members)), std::size_t{0});
          return;
        }
        const neighbour_row& row = g_.above[v];
        const vertex_set next = row.listed() ? p.and_list(row.list()) : p.and_above(row.bits(), v);
        child(sum, left - 1, with_level, next);
      });
      if (!more) return;
    }
  }

  /// One node of the search, branching vertex v: false when the loop over its siblings
  /// ends here (stopped, or no later sibling can stay within the limit). A leaf is shown to
  /// on_leaf; otherwise `children(sum, with_level)` searches below it.
  template <class Children>
  bool node(std::size_t v, int left, bool has_level, Children&& children) {
    if (done_ || state_.tick()) return false;
    const std::size_t width = static_cast<std::size_t>(need_) + 1;
    const big_int sum = partial_ + g_.mean[v];
    if (over(sum + g_.suffix[(v + 1) * width + static_cast<std::size_t>(left - 1)])) return false;
    const bool with_level = has_level || g_.level[v] == level_;
    chosen_.push_back(static_cast<int>(v));
    if (left == 1) {
      if (with_level && !(repeats_ && repeated())) limit_ = (*on_leaf_)(sum, chosen_);
    } else {
      children(sum, with_level);
    }
    chosen_.pop_back();
    return true;
  }

  /// The child of a node (its candidates `set...`: a vertex set, or a local set and a
  /// depth): searched when the floor and colouring bounds leave it anything.
  template <class... Set>
  void child(const big_int& sum, int left, bool with_level, Set&&... set) {
    if (!with_level && !holds_level(set...)) return;  // no clique of this level below
    const std::optional<big_int> rest =
        below_floor(sum, set..., left) ? std::nullopt : colour_bound(set..., left);
    if (!rest || over(sum + *rest)) return;
    const big_int saved = partial_;
    partial_ = sum;
    descend(set..., left, with_level);
    partial_ = saved;
  }

  /// A candidate set renumbered 0..m - 1 (ascending), its vertices' neighbours above them
  /// among it as bit rows of its own width, so that the search below a vertex of a sparse
  /// graph works on a few words instead of the pool's (a vertex of a 32-bit pool has tens of
  /// neighbours among tens of thousands). A subset is `words()` words; set(d) is the
  /// subset at depth d below the set itself (set(0), all of it). The search visits these
  /// subsets exactly as the vertex sets they stand for: the same nodes, in the same order.
  class local_set {
   public:
    /// `place`: every entry unplaced, and so again on return.
    void build(const pool_graph& g, int level, std::vector<std::uint32_t> vertices,
               std::vector<std::uint32_t>& place, int depth) {
      vertex_ = std::move(vertices);
      const std::size_t m = vertex_.size();
      words_ = (m + 63) / 64;
      above_.assign(m * words_, 0);
      at_level_.assign(words_, 0);
      sets_.assign(static_cast<std::size_t>(depth + 1) * words_, 0);
      scratch_.assign(2 * words_, 0);
      for (std::size_t i = 0; i < m; ++i) place[vertex_[i]] = static_cast<std::uint32_t>(i);
      for (std::size_t i = 0; i < m; ++i) {
        set_bit(sets_.data(), i);
        if (g.level[vertex_[i]] == level) set_bit(at_level_.data(), i);
        if (const neighbour_row& row = g.above[vertex_[i]]; row.listed()) {
          for (std::uint32_t u : row.list()) {
            if (u > vertex_.back()) break;  // the list ascends
            if (const std::uint32_t j = place[u]; j != unplaced) set_bit(&above_[i * words_], j);
          }
        } else {
          for (std::size_t j = i + 1; j < m; ++j)
            if (row.bits().test(vertex_[j])) set_bit(&above_[i * words_], j);
        }
      }
      for (std::uint32_t u : vertex_) place[u] = unplaced;
    }
    std::size_t words() const { return words_; }
    std::size_t vertex(std::size_t i) const { return vertex_[i]; }
    const std::uint64_t* above(std::size_t i) const { return &above_[i * words_]; }
    const std::uint64_t* at_level() const { return at_level_.data(); }
    std::uint64_t* set(std::size_t depth) { return &sets_[depth * words_]; }
    std::uint64_t* scratch(std::size_t k) { return &scratch_[k * words_]; }
    static void set_bit(std::uint64_t* w, std::size_t i) {
      w[i / 64] |= std::uint64_t{1} << (i % 64);
    }
    static void reset_bit(std::uint64_t* w, std::size_t i) {
      w[i / 64] &= ~(std::uint64_t{1} << (i % 64));
    }
    /// The first element of `w` at or after i, or npos.
    std::size_t next(const std::uint64_t* w, std::size_t i) const {
      return next_bit(w, 0, words_, i);
    }

   private:
    std::vector<std::uint32_t> vertex_;
    std::size_t words_ = 0;
    std::vector<std::uint64_t> above_, at_level_, sets_, scratch_;
  };
  static constexpr std::uint32_t unplaced = static_cast<std::uint32_t>(-1);
  /// The most roots bounded in one parallel run (root_bound_of).
  static constexpr std::size_t max_root_run = 16384;

  /// The local set of `vertices` for the search below the current depth: one per depth,
  /// their buffers kept between uses.
  local_set& local(std::vector<std::uint32_t> vertices) {
    if (place_.size() != g_.n) place_.assign(g_.n, unplaced);
    const std::size_t depth = chosen_.size();
    if (locals_.size() < depth + 1) locals_.resize(depth + 1);
    local_set& s =
        *(locals_[depth] ? locals_[depth] : (locals_[depth] = std::make_unique<local_set>()));
    s.build(g_, level_, std::move(vertices), place_, need_);
    ++state_.local_sets;
    return s;
  }

  /// The vertices of P above v adjacent to v, ascending. REQUIRES: v's row is listed.
  std::vector<std::uint32_t> later_neighbours(const vertex_set& p, std::size_t v) const {
    std::vector<std::uint32_t> out;
    for (std::uint32_t u : g_.above[v].list())
      if (p.test(u)) out.push_back(u);
    return out;
  }

  /// colour_bound over the subset set(depth) of a local set: the same greedy colouring.
  std::optional<big_int> colour_bound(local_set& s, std::size_t depth, int k) const {
    const std::size_t words = s.words();
    const std::uint64_t* p = s.set(depth);
    std::uint64_t* rest = s.scratch(0);
    std::copy(p, p + words, rest);
    return greedy_colouring(
        rest, s.scratch(1), 0, words, k,
        [&](std::size_t u) -> const big_int& { return g_.mean[s.vertex(u)]; },
        [&](std::size_t u, std::uint64_t* from) {
          const std::uint64_t* adjacent = s.above(u);
          for (std::size_t w = u / 64; w < words; ++w) from[w] &= ~adjacent[w];
        });
  }

  /// holds_level over the subset set(depth) of a local set.
  bool holds_level(local_set& s, std::size_t depth) const {
    const std::uint64_t* p = s.set(depth);
    for (std::size_t w = 0; w < s.words(); ++w)
      if ((p[w] & s.at_level()[w]) != 0) return true;
    return false;
  }

  /// top_means over the subset set(depth) of a local set.
  big_int top_means(local_set& s, std::size_t depth, int k) const {
    const std::uint64_t* p = s.set(depth);
    big_int most = 0;
    int c = 0;
    for (std::size_t w = s.words(); w-- > 0 && c < k;)
      for (std::uint64_t bits = p[w]; bits != 0 && c < k; ++c) {
        const int top = 63 - std::countl_zero(bits);
        most += g_.mean[s.vertex(w * 64 + static_cast<std::size_t>(top))];
        bits &= ~(std::uint64_t{1} << top);
      }
    return most;
  }

  /// descend over the subset set(depth) of a local set: the same nodes in the same order.
  void descend(local_set& s, std::size_t depth, int left, bool has_level) {
    const std::size_t words = s.words();
    const std::uint64_t* p = s.set(depth);
    std::size_t last = npos - 1;  // with a level vertex taken, any vertex may branch
    if (!has_level) {             // else the branching vertex must be at or before the last one
      last = npos;
      for (std::size_t w = words; w-- > 0 && last == npos;)
        if (const std::uint64_t here = p[w] & s.at_level()[w]; here != 0)
          last = w * 64 + 63 - static_cast<std::size_t>(std::countl_zero(here));
      if (last == npos) return;
    }
    for (std::size_t i = s.next(p, 0); i != npos; i = s.next(p, i + 1)) {
      if (i > last) return;
      const bool more =
          node(s.vertex(i), left, has_level, [&](const big_int& sum, bool with_level) {
            std::uint64_t* next = s.set(depth + 1);
            const std::uint64_t* adjacent = s.above(i);
            for (std::size_t w = 0; w < words; ++w) next[w] = w < i / 64 ? 0 : p[w] & adjacent[w];
            child(sum, left - 1, with_level, s, depth + 1);
          });
      if (!more) return;
    }
  }

  /// Whether the child of root v (the level's root `root`; P holds every vertex of the
  /// level's search) is cut, decided from its bounds alone, as child() would decide it.
  /// Counts the local set that child() would have built.
  bool root_child_cut(std::size_t root, std::size_t v, const vertex_set& p, const big_int& sum,
                      int left) {
    const root_bound& b = root_bound_of(root, v, p, left);
    const bool cut =
        !b.searched || below_floor_sum(sum + b.top) || !b.colour || over(sum + *b.colour);
    if (cut && b.local && b.searched) ++state_.local_sets;
    return cut;
  }

  /// The bounds of root `root` (vertex v), its level's roots' bounds computed up to it, in
  /// parallel, in runs that double as the searches go further.
  const root_bound& root_bound_of(std::size_t root, std::size_t v, const vertex_set& p,
                                  int left) {
    std::unique_ptr<level_roots>& slot = g_.roots[static_cast<std::size_t>(level_)];
    if (!slot) {
      slot = std::make_unique<level_roots>();
      vertex_set here = p;
      here &= g_.at_level[static_cast<std::size_t>(level_)];
      const std::size_t last = here.last();
      for (std::size_t u = p.first(); u != npos && u <= last; u = p.next(u + 1))
        slot->vertex.push_back(u);
    }
    level_roots& r = *slot;
    if (root >= r.vertex.size() || r.vertex[root] != v)
      throw std::logic_error("level_search: a root out of the level's order");
    if (root >= r.bound.size()) {
      // Runs double, up to max_root_run roots; each root of a run reads the stop.
      const std::size_t from = r.bound.size();
      const std::size_t to =
          std::min(r.vertex.size(), std::max(root + 1, from + std::min(from + 256, max_root_run)));
      struct scratch {
        local_set set;
        std::vector<std::uint32_t> place;
      };
      tbb::enumerable_thread_specific<scratch> scratches;
      std::vector<root_bound> run(to - from);  // appended whole: a throw leaves no entry
      beams::detail::with_worker_limit(state_.control, [&] {
        tbb::parallel_for(from, to, [&](std::size_t k) {
          if (state_.control.stopped()) return;
          scratch& s = scratches.local();
          if (s.place.size() != g_.n) s.place.assign(g_.n, unplaced);
          run[k - from] = bound_below(r.vertex[k], p, left, s.set, s.place);
        });
      });
      // Stopped part way, the run is dropped and the search ends here (its root cut).
      if (state_.interrupted()) {
        static const root_bound stopped_here;  // searched false: cut
        return stopped_here;
      }
      r.bound.insert(r.bound.end(), std::make_move_iterator(run.begin()),
                     std::make_move_iterator(run.end()));
    }
    return r.bound[root];
  }

  /// root_bound of root v's child, P the level's vertices, `set` and `place` scratch.
  root_bound bound_below(std::size_t v, const vertex_set& p, int left, local_set& set,
                         std::vector<std::uint32_t>& place) const {
    root_bound b;
    if (g_.above[v].listed() && state_.query.local_sets) {
      b.local = true;
      std::vector<std::uint32_t> members = later_neighbours(p, v);
      if (members.size() + 1 < static_cast<std::size_t>(left)) return b;
      if (g_.level[v] != level_ && !holds_level(members)) return b;
      set.build(g_, level_, std::move(members), place, need_);
      b.top = top_means(set, 0, left - 1);
      b.colour = colour_bound(set, 0, left - 1);
    } else {
      const neighbour_row& row = g_.above[v];
      const vertex_set next = row.listed() ? p.and_list(row.list()) : p.and_above(row.bits(), v);
      if (g_.level[v] != level_ && !holds_level(next)) return b;
      b.top = top_means(next, left - 1);
      b.colour = colour_bound(next, left - 1);
    }
    b.searched = true;
    return b;
  }

  /// Whether the chosen clique is a repeated family, skipped (family_query::repeat_roots_from).
  bool repeated() const {
    auto code_of = [&](int v) {
      return g_.pool->codes[static_cast<std::size_t>(g_.position[static_cast<std::size_t>(v)])];
    };
    // Most leaves hold a code that is no repeat: decided without building the list.
    if (code_period(code_of(chosen_.front())->bits, g_.pool->length) == g_.pool->length)
      return false;
    std::vector<const scored_code*> codes;
    for (int v : chosen_)
      codes.push_back(g_.pool->codes[static_cast<std::size_t>(
          g_.position[static_cast<std::size_t>(v)])]);
    return is_repeat_family(codes, g_.pool->length, state_.query);
  }

  const pool_graph& g_;
  int level_;
  search_state& state_;
  int need_;
  bool repeats_;  // some family of this length may be a repeat
  std::optional<big_int> floor_, limit_;
  const leaf_fn* on_leaf_ = nullptr;
  big_int partial_ = 0;
  std::vector<int> chosen_;
  bool done_ = false;
  std::vector<std::uint32_t> place_;                // scratch for local sets
  std::vector<std::unique_ptr<local_set>> locals_;  // one per depth
};

/// A class found: its family (ties = families seen), where its shown family lies.
struct found_class {
  family f;
  int pool = 0, level = 0;
  big_int sum;  // in that pool's scale
};

int compare_keys(const family& a, const family& b) {
  if (int c = compare(a.worst, b.worst); c != 0) return c;
  if (int c = compare_exact(a.mean, b.mean); c != 0) return c;
  return a.length < b.length ? -1 : (a.length > b.length ? 1 : 0);
}

bool shown_before(const family& a, const family& b) {
  return std::lexicographical_compare(a.codes.begin(), a.codes.end(), b.codes.begin(),
                                      b.codes.end(), candidate_less);
}

family family_of(const pool_graph& g, int level, const big_int& sum,
                 const std::vector<int>& chosen) {
  std::vector<int> members;
  for (int v : chosen) members.push_back(g.position[static_cast<std::size_t>(v)]);
  std::sort(members.begin(), members.end());
  const rational mean = rational(sum) / (g.denominator * static_cast<int>(chosen.size()));
  family f = make_family(*g.pool, members, level, mean, 1);
  f.ties_exact = false;
  return f;
}

/// The largest sum of pool g that does not rank after `mean` (equal allowed or not).
big_int sum_limit(const pool_graph& g, const rational& mean, int ncodes, bool equal_allowed) {
  const rational t = rational(mean * g.denominator) * ncodes;
  const big_int num = boost::multiprecision::numerator(t),
                den = boost::multiprecision::denominator(t);
  big_int floor = num / den;
  if (num < 0 && floor * den != num) --floor;
  if (!equal_allowed && floor * den == num) --floor;
  return floor;
}

/// Merges a family into a class of equal key found in another pool: ties add, the first in
/// candidate order is shown.
void merge_into(found_class& c, family f, int pool, int level, const big_int& sum) {
  c.f.ties += f.ties;
  if (shown_before(f, c.f)) {
    f.ties = c.f.ties;
    c.f = std::move(f);
    c.pool = pool;
    c.level = level;
    c.sum = sum;
  }
}

/// The codes of the pool's first `levels` worst levels, in candidate order, with those
/// levels: what order_pool makes of them (a subsequence of a sorted pool is sorted).
ordered_pool first_levels(const ordered_pool& pool, std::size_t levels) {
  ordered_pool out;
  out.length = pool.length;
  out.levels.assign(pool.levels.begin(),
                    pool.levels.begin() + static_cast<std::ptrdiff_t>(levels));
  for (std::size_t k = 0; k < pool.codes.size(); ++k)
    if (static_cast<std::size_t>(pool.level_of[k]) < levels) {
      out.codes.push_back(pool.codes[k]);
      out.level_of.push_back(pool.level_of[k]);
    }
  return out;
}

class clique_ranker {
 public:
  clique_ranker(const std::vector<ordered_pool>& pools, const family_query& query,
                const run_control& control)
      : query_(query), control_(control), state_(query, control) {
    // A pool over full_graph_vertices waits for the others' ranks, which prune it
    // (build_deferred).
    graphs_.resize(pools.size());
    std::vector<std::size_t> whole;
    std::vector<const ordered_pool*> from;
    for (std::size_t p = 0; p < pools.size(); ++p) {
      graphs_[p].pool = &pools[p];  // first_level -1: nothing to search yet
      graphs_[p].index = static_cast<int>(p);
      if (pools[p].codes.size() > query.full_graph_vertices) {
        deferred_.push_back(p);
        if (const exact_real& least = pools[p].levels.front();
            !deferred_floor_ || compare(least, *deferred_floor_) < 0)
          deferred_floor_ = least;
        continue;
      }
      whole.push_back(p);
      from.push_back(&pools[p]);
    }
    build_graphs(whole, from);
    state_.note = [this] { return note(); };
    if (control.stopped()) {  // a graph may lack edges: search none of them
      state_.stopped = true;
      state_.reason = "interrupted while building the compatibility graph: no family searched";
    }
  }

  void rank() {
    std::vector<std::size_t> whole;
    for (std::size_t p = 0; p < graphs_.size(); ++p)
      if (std::find(deferred_.begin(), deferred_.end(), p) == deferred_.end()) whole.push_back(p);
    rank_levels(whole);
    if (!deferred_.empty() && !state_.stopped) {
      build_deferred();
      if (state_.stopped) {  // the gap: the deferred pools hold families down to their floor
        if (!worst_bound_ || compare(*deferred_floor_, *worst_bound_) < 0)
          worst_bound_ = deferred_floor_;
        return;
      }
      deferred_floor_.reset();  // ranked from here, in increasing worst
      rank_levels(deferred_);
    }
    if (!state_.stopped) ranks_proven_ = true;
  }

  /// Builds graph which[k] from pool from[k], side by side under the worker limit: each
  /// graph is its pool's alone, and one graph's peeling and renaming, sequential, would
  /// otherwise leave a core idle.
  void build_graphs(const std::vector<std::size_t>& which,
                    const std::vector<const ordered_pool*>& from) {
    beams::detail::with_worker_limit(control_, [&] {
      tbb::parallel_for(std::size_t{0}, which.size(), [&](std::size_t k) {
        graphs_[which[k]] = build_graph(*from[k], static_cast<int>(which[k]), query_, control_);
      });
    });
  }

  /// Builds the graphs of the pools over full_graph_vertices, once the others have ranked.
  /// With `top` classes ranked, only from the codes that can still enter a rank: worst at
  /// most the top-th class's (a family's worst is its codes' largest, so a code above it
  /// makes families that rank after `top` classes already found). Refuses a graph of more
  /// than max_pruned_vertices.
  void build_deferred() {
    const std::size_t top = static_cast<std::size_t>(query_.top);
    std::optional<exact_real> cap;
    if (ranked_.size() == top) cap = ranked_.back().f.worst;
    std::vector<const ordered_pool*> shrunk;
    for (std::size_t p : deferred_) {
      const ordered_pool& pool = *graphs_[p].pool;
      // Levels ascend, so the codes at most the cap are those of its first levels.
      std::size_t levels = pool.levels.size();
      while (cap && levels > 0 && compare(pool.levels[levels - 1], *cap) > 0) --levels;
      const ordered_pool& kept = shrunk_.emplace_back(first_levels(pool, levels));
      if (kept.codes.size() > query_.pruned_graph_vertices)
        throw input_error(
            cap ? fmt::format("pairwise constraints: length {} has {} candidates with worst at "
                              "most {:.6g} (rank {}'s over the other lengths), more than the {} "
                              "the clique search takes of a length (and weight class) pruned to "
                              "the ranks; narrow the constraints or {}",
                              pool.length, kept.codes.size(), cap->to_double(), top,
                              query_.pruned_graph_vertices, param("length_range"))
                : fmt::format("pairwise constraints: length {} has {} candidates, more than the "
                              "{} the clique search takes per length (and weight class), and the "
                              "other lengths rank fewer than {} classes ({}) to prune it by; "
                              "narrow the constraints or {}",
                              pool.length, kept.codes.size(), query_.pruned_graph_vertices, top,
                              param("top"), param("length_range")));
      if (kept.codes.size() < pool.codes.size()) {
        front_pruned_.above = cap;
        front_pruned_.codes_over = query_.full_graph_vertices;
        if (front_pruned_.lengths.empty() || front_pruned_.lengths.back() != pool.length)
          front_pruned_.lengths.push_back(pool.length);
      }
      shrunk.push_back(&kept);
    }
    stage_ = fmt::format("compatibility graphs of the {} lengths over {} codes",
                         deferred_.size(), query_.full_graph_vertices);
    build_graphs(deferred_, shrunk);
    if (control_.stopped()) {  // a graph may lack edges: search none of the deferred
      for (std::size_t q : deferred_) graphs_[q].first_level = -1;
      state_.stopped = true;
      state_.reason =
          "interrupted while building the compatibility graphs of the longest lengths: the "
          "families shown are the best found, not proven optimal";
    }
  }

  /// Ranks the levels of the pools `which`, every (pool, level) in increasing worst, so that
  /// the best classes come first and the first level past the top-th class ends the pass.
  void rank_levels(const std::vector<std::size_t>& which) {
    const std::size_t top = static_cast<std::size_t>(query_.top);
    std::vector<std::pair<std::size_t, int>> order;
    for (std::size_t p : which)
      if (graphs_[p].first_level >= 0)
        for (int l = graphs_[p].first_level; l < static_cast<int>(graphs_[p].pool->levels.size());
             ++l)
          order.emplace_back(p, l);
    auto worst_of = [&](const std::pair<std::size_t, int>& x) -> const exact_real& {
      return graphs_[x.first].pool->levels[static_cast<std::size_t>(x.second)];
    };
    std::stable_sort(order.begin(), order.end(), [&](const auto& a, const auto& b) {
      return compare(worst_of(a), worst_of(b)) < 0;
    });
    for (const auto& entry : order) {
      // Plain names, not a structured binding: lambdas below capture them (clang 14 cannot
      // capture structured bindings).
      const auto p = entry.first;
      const auto level = entry.second;
      const pool_graph& g = graphs_[p];
      {
        if (state_.stopped) return;
        const exact_real& w = g.pool->levels[static_cast<std::size_t>(level)];
        if (ranked_.size() == top && compare(ranked_.back().f.worst, w) < 0) break;
        // Every level below w is exhausted: a family not ranked yet has worst >= w, or, in a
        // pool still deferred, at least its least code's.
        worst_bound_ =
            deferred_floor_ && compare(*deferred_floor_, w) < 0 ? *deferred_floor_ : w;
        stage_ = fmt::format("rank: length {}, worst level {} of {}", g.pool->length, level + 1,
                             g.pool->levels.size());
        auto limit = [&]() -> std::optional<big_int> {
          if (ranked_.size() < top) return std::nullopt;
          const found_class& kth = ranked_.back();
          if (compare(kth.f.worst, w) != 0) return std::nullopt;  // kth is worse: no limit
          const bool equal = kth.f.length == g.pool->length && kth.pool != g.index;
          return sum_limit(g, kth.f.mean, query_.ncodes, equal);
        };
        // The classes of this level one at a time, each the least sum above the previous:
        // a pass keeps the best leaf above the floor and cuts at its sum.
        std::optional<big_int> floor;
        while (!state_.stopped) {
          std::optional<big_int> cap = limit();
          if (floor && cap && *cap <= *floor) break;
          std::optional<found_class> best;
          big_int seen = 0;  // leaves of the previous class met on the way (a lower bound)
          level_search search(g, level, state_);
          search.run(floor, cap, [&](const big_int& sum, const std::vector<int>& chosen) {
            if (floor && sum <= *floor) {
              if (sum == *floor) ++seen;
              return cap;
            }
            best = found_class{family_of(g, level, sum, chosen), g.index, level, sum};
            cap = sum - 1;
            return cap;
          });
          if (floor && seen > 1) tie_seen(g.index, level, *floor, seen);
          if (!best && !floor && !cap && !state_.stopped) empty_.emplace_back(p, level);
          if (!best) break;
          floor = best->sum;
          record_ranked(std::move(*best));
        }
      }
    }
  }

  void front() {
    for (std::size_t p = 0; p < graphs_.size(); ++p) {
      const pool_graph& g = graphs_[p];
      if (g.first_level < 0) continue;
      std::optional<big_int> own;
      for (int level = g.first_level; level < static_cast<int>(g.pool->levels.size()); ++level) {
        if (state_.stopped) return;
        // Ranked without a limit and no clique found: the front's search would find none.
        if (std::find(empty_.begin(), empty_.end(), std::pair(p, level)) != empty_.end()) continue;
        const exact_real& w = g.pool->levels[static_cast<std::size_t>(level)];
        stage_ = fmt::format("Pareto front: length {}, worst level {} of {}", g.pool->length,
                             level + 1, g.pool->levels.size());
        // Points already found that would dominate (or, same length, equal) this level's.
        std::optional<big_int> limit;
        if (own) limit = *own - 1;
        std::vector<std::size_t> equal_to;  // same-length points a leaf may merge into
        for (std::size_t k = 0; k < front_.size(); ++k) {
          const found_class& q = front_[k];
          if (q.pool == g.index || compare(q.f.worst, w) > 0) continue;
          const bool same_length = q.f.length == g.pool->length;
          const big_int l = sum_limit(g, q.f.mean, query_.ncodes, same_length);
          if (!limit || l < *limit) limit = l;
          if (same_length) equal_to.push_back(k);
        }
        std::optional<found_class> best;
        level_search search(g, level, state_);
        search.run(std::nullopt, limit, [&](const big_int& sum, const std::vector<int>& chosen) {
          if (best && best->sum == sum) {
            best->f.ties += 1;  // only reached when equal sums are allowed
            return std::optional<big_int>(sum - 1);
          }
          best = found_class{family_of(g, level, sum, chosen), g.index, level, sum};
          return std::optional<big_int>(sum - 1);
        });
        if (!best) continue;
        own = best->sum;
        bool merged = false;
        for (std::size_t k : equal_to)
          if (compare_keys(front_[k].f, best->f) == 0) {
            merge_into(front_[k], best->f, g.index, level, best->sum);
            merged = true;
          }
        if (!merged) front_.push_back(std::move(*best));
      }
    }
  }

  /// Exact tie counts of every class shown (up to query.tie_limit).
  void count_ties(std::vector<found_class>& classes) {
    for (found_class& c : classes) {
      if (state_.stopped) return;
      big_int total = 0;
      bool capped = false;
      for (const pool_graph& g : graphs_) {
        if (g.pool->length != c.f.length || g.first_level < 0) continue;
        const auto at = std::lower_bound(g.pool->levels.begin(), g.pool->levels.end(), c.f.worst);
        if (at == g.pool->levels.end() || *at != c.f.worst) continue;
        const int level = static_cast<int>(at - g.pool->levels.begin());
        const rational t = rational(c.f.mean * g.denominator) * query_.ncodes;
        if (boost::multiprecision::denominator(t) != 1) continue;
        const big_int target = boost::multiprecision::numerator(t);
        stage_ = fmt::format("counting ties: length {}", g.pool->length);
        level_search search(g, level, state_);
        search.run(target - 1, target, [&](const big_int& sum, const std::vector<int>&) {
          if (sum == target) {
            ++total;
            if (query_.tie_limit > 0 && total >= query_.tie_limit) {
              capped = true;
              search.finish();
            }
          }
          return std::optional<big_int>(target);
        });
        if (capped) break;
      }
      if (state_.stopped) return;
      c.f.ties = total;
      c.f.ties_exact = !capped;
    }
  }

  clique_ranking result() {
    rank();
    front();
    if (query_.count_ties) {
      count_ties(ranked_);
      count_ties(front_);
    }
    clique_ranking out;
    for (found_class& c : ranked_) out.ranked.push_back(std::move(c.f));
    for (found_class& c : front_) out.pareto.push_back(std::move(c.f));
    out.complete = !state_.stopped;
    out.ranks_proven = ranks_proven_;
    if (!ranks_proven_) out.worst_bound = worst_bound_;
    out.reason = state_.reason;
    out.nodes = state_.nodes;
    out.local_sets = state_.local_sets;
    out.front_pruned = front_pruned_;
    for (const pool_graph& g : graphs_) out.settled_by_keys += g.settled_by_keys ? 1 : 0;
    return out;
  }

 private:
  /// Raises the seen tie count of the class (pool, level, sum) to `seen`.
  void tie_seen(int pool, int level, const big_int& sum, const big_int& seen) {
    for (found_class& c : ranked_)
      if (c.pool == pool && c.level == level && c.sum == sum && c.f.ties < seen) c.f.ties = seen;
  }

  void record_ranked(found_class found) {
    for (found_class& c : ranked_)
      if (compare_keys(c.f, found.f) == 0) {  // the same class from another weight class
        merge_into(c, std::move(found.f), found.pool, found.level, found.sum);
        return;
      }
    auto at = std::find_if(ranked_.begin(), ranked_.end(),
                           [&](const found_class& c) { return compare_keys(found.f, c.f) < 0; });
    ranked_.insert(at, std::move(found));
    if (ranked_.size() > static_cast<std::size_t>(query_.top)) ranked_.pop_back();
  }

  std::string note() const {
    std::string incumbent = "none yet";
    if (!ranked_.empty())
      incumbent =
          fmt::format("worst {:.6g}, mean {:.6g} (length {})", ranked_.front().f.worst.to_double(),
                      to_double(ranked_.front().f.mean), ranked_.front().f.length);
    // The gap: every family not ranked yet has worst >= the level being searched.
    const std::string bound =
        worst_bound_ && !ranks_proven_
            ? fmt::format("; bound worst >= {:.6g}", worst_bound_->to_double())
            : std::string();
    return fmt::format("{}; incumbent {}{}", stage_, incumbent, bound);
  }

  const family_query& query_;
  const run_control& control_;
  search_state state_;
  std::vector<pool_graph> graphs_;
  std::vector<std::size_t> deferred_;  // pools over full_graph_vertices, in pool order
  std::deque<ordered_pool> shrunk_;    // their codes that can enter a rank
  /// Until the deferred pools rank: the least worst of their codes, below which the gap
  /// (worst_bound_) never claims anything.
  std::optional<exact_real> deferred_floor_;
  family_ranking::pruned_pools front_pruned_;
  std::vector<found_class> ranked_, front_;
  /// (pool, level) searched by the ranking without a limit and holding no clique.
  std::vector<std::pair<std::size_t, int>> empty_;
  std::string stage_;
  bool ranks_proven_ = false;
  std::optional<exact_real> worst_bound_;
};

}  // namespace

clique_ranking rank_cliques(const std::vector<ordered_pool>& pools, const family_query& query,
                            const run_control& control) {
  clique_ranker ranker(pools, query, control);
  return ranker.result();
}

}  // namespace beams::search::detail
