// Search benchmarks: necklace generation against filtering all 2^L strings; search wall time and
// memory.
#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <climits>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "beams/search/candidates.hpp"
#include "beams/search/scoring.hpp"
#include "../../search/fast_score.hpp"
#include "beams/search/search.hpp"
#include "beams/error.hpp"
#include "beams/units.hpp"
#include "bench/bench.hpp"

extern char** environ;

namespace beams::bench {

namespace {

std::uint64_t rotl(std::uint64_t x, int by, int length, std::uint64_t mask) {
  return by == 0 ? x : ((x << by) | (x >> (length - by))) & mask;
}

/// The baseline: look at every one of the 2^L strings, keep those meeting the default
/// limits (no 00, at most 16 ones in a row, both symbols) that are their least rotation.
/// The run tests are word-parallel bit tricks, so the baseline is a fair one.
std::uint64_t filter_all(int length) {
  const std::uint64_t mask = (std::uint64_t{1} << length) - 1;
  std::uint64_t count = 0;
  for (std::uint64_t x = 1; x < mask; ++x) {
    if ((x | rotl(x, 1, length, mask)) != mask) continue;  // a 00 somewhere (cyclically)
    std::uint64_t ones = x;                                // bit i set: 17 ones start at i
    for (int k = 1; k <= 16 && ones; ++k) ones &= rotl(x, k, length, mask);
    if (ones) continue;
    bool least = true;
    for (int r = 1; r < length && least; ++r) least = rotl(x, r, length, mask) >= x;
    if (least) ++count;
  }
  return count;
}

std::uint64_t generate(int length, const search::run_limits& limits) {
  return search::for_each_candidate(length, limits, [](std::uint64_t bits) {
    keep(bits);
    return true;
  });
}

struct measured {
  double seconds = 0;
  long peak_kb = 0;
  bool spawned = false;
};

/// The same search two ways in this process, alternately (as it is, and with one of its
/// methods off): medians, and whether the results agree.
struct path_comparison {
  double now = 0, before = 0;
  bool same = true;
};

/// The ranks and front of a search as text (its families' scores and codes), or the message
/// of the input_error an infeasible search ends in.
std::string outcome(const search::search_settings& settings) {
  try {
    const search::search_result r = search::run_search(settings, run_control{});
    std::string text;
    for (const auto* families : {&r.families.ranked, &r.families.pareto})
      for (const search::family& f : *families) {
        text += fmt::format("{} {} {}:", f.worst.to_double(), to_string(f.mean), f.length);
        for (const search::scored_code& c : f.codes) text += fmt::format(" {}", c.bits);
        text += "\n";
      }
    return text;
  } catch (const input_error& e) {
    return e.what();
  }
}

path_comparison compare_paths(const search::search_settings& settings,
                              const search::search_settings& before, int repeats) {
  std::vector<double> with, without;
  path_comparison e;
  std::string first;  // the outcome as the search is, this round
  for (int r = 0; r < repeats; ++r)
    for (const bool now : {true, false}) {
      const auto start = std::chrono::steady_clock::now();
      const std::string text = outcome(now ? settings : before);
      (now ? with : without)
          .push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
                         .count());
      if (now)
        first = text;
      else
        e.same = e.same && text == first;
    }
  std::sort(with.begin(), with.end());
  std::sort(without.begin(), without.end());
  e.now = with[with.size() / 2];
  e.before = without[without.size() / 2];
  return e;
}

/// The identified search with the conflict keys and without them (the exact test on every
/// pair, the path before issue 19's keys).
path_comparison compare_edge_paths(const search::search_settings& settings, int repeats) {
  search::search_settings before = settings;
  before.use_conflict_keys = false;
  return compare_paths(settings, before, repeats);
}

/// Median wall time and peak resident memory of `beams-design <args>`: run as a child process
/// (found beside this executable) so that wait4 reports its own peak; in process otherwise.
measured time_search(const std::vector<std::string>& args, const search::search_settings& settings,
                     int repeats) {
  measured m;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path cli = self.parent_path() / "beams-design";
  if (!ec && std::filesystem::exists(cli)) {
    std::vector<double> times;
    for (int r = 0; r < repeats; ++r) {
      std::vector<std::string> words{cli.string()};
      words.insert(words.end(), args.begin(), args.end());
      std::vector<char*> argv;
      for (std::string& w : words) argv.push_back(w.data());
      argv.push_back(nullptr);
      posix_spawn_file_actions_t actions;
      posix_spawn_file_actions_init(&actions);
      posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
      const auto start = std::chrono::steady_clock::now();
      pid_t pid = 0;
      if (posix_spawn(&pid, cli.c_str(), &actions, nullptr, argv.data(), environ) != 0) break;
      int status = 0;
      rusage usage{};
      wait4(pid, &status, 0, &usage);
      times.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      posix_spawn_file_actions_destroy(&actions);
      m.peak_kb = std::max(m.peak_kb, usage.ru_maxrss);
    }
    if (static_cast<int>(times.size()) == repeats) {
      std::sort(times.begin(), times.end());
      m.seconds = times[times.size() / 2];
      m.spawned = true;
      return m;
    }
  }
  m.seconds = median_seconds(
      [&] {
        try {
          keep(search::run_search(settings, run_control{}));
        } catch (const input_error&) {  // an infeasibility proof ends in one: timed all the same
        }
      },
      repeats);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  m.peak_kb = usage.ru_maxrss;
  return m;
}

}  // namespace

section search_bench() {
  // Named objects and emplace, not temporaries: those trip GCC 12's -Wmaybe-uninitialized
  // inside Boost's cpp_int (a false positive).
  const search::receiver_limits beams_limits;
  const search::run_limits limits = search::to_run_limits(beams_limits);
  std::string md =
      "Candidates (default limits: no `00`, ON runs of 1..16 bits) generated by the pruned FKM "
      "necklace "
      "recursion, against the baseline that tests each of the 2^L strings (word-parallel run "
      "tests, then "
      "the least-rotation test). Both count the same necklaces; medians of repeated runs in this "
      "process.\n\n"
      "| L | candidates | generator (s) | candidates/s | filter 2^L (s) | candidates/s | speed-up "
      "|\n"
      "|---|---|---|---|---|---|---|\n";
  for (int length : {24, 26, 28, 30}) {
    const std::uint64_t expected = search::count_candidates(length, limits);
    std::uint64_t generated = 0, filtered = 0;
    const double t_gen = median_seconds([&] { generated = generate(length, limits); }, 5);
    const double t_all =
        median_seconds([&] { filtered = filter_all(length); }, length >= 30 ? 1 : 3);
    if (generated != expected || filtered != expected)
      md += fmt::format("| {} | MISMATCH: formula {}, generator {}, filter {} | | | | | |\n",
                        length, expected, generated, filtered);
    else
      md += fmt::format("| {} | {} | {:.3g} | {:.3g} | {:.3g} | {:.3g} | {:.0f}x |\n", length,
                        expected, t_gen, static_cast<double>(expected) / t_gen, t_all,
                        static_cast<double>(expected) / t_all, t_all / t_gen);
  }
  // Scoring, one core: the closed forms on the runs as the search uses them (one
  // closed_form_scorer per pool, the curve engine where they do not apply), the closed forms
  // before issue 19 (score_baseline) and the full exact curve (score_reference), on every
  // candidate of 24 bits, in the same run, results compared.
  {
    const search::symbol_ticks d = search::to_ticks(beams_limits);
    const std::vector<std::uint64_t> pool = search::list_candidates(24, limits);
    const unit_system deg_units(symbol_timing{}, turret_from_rps(10));
    const std::optional<window_range> one_period,
        degrees{window_range{deg_units.ticks_from_degrees(1), deg_units.ticks_from_degrees(10)}};
    constexpr int passes = 10;  // passes over the pool per timed run of the two closed forms
    md += fmt::format(
        "\nScoring, one core: every one of the {} candidates of 24 bits (default limits), "
        "worst and mean exact. Closed forms: the search's path, docs/model.md section 5 (the "
        "range read once per pool, the periods and gap pairs summed in closed form; the curve "
        "engine where they do not apply). Before issue 19: the previous closed forms "
        "(`score_baseline`: a floor division and a walk over the periods per gap pair and "
        "range end). Exact curve: `score_reference`, the path before any closed form. Medians "
        "of 7 runs of {} passes over the pool (exact curve: of 3 runs of one pass), in this "
        "process; every result compared with the exact curve.\n\n"
        "| range | closed forms (codes/s) | before issue 19 (codes/s) | exact curve (codes/s) | "
        "speed-up over before | results |\n"
        "|---|---|---|---|---|---|\n",
        pool.size(), passes);
    for (int which = 0; which < 2; ++which) {
      const std::optional<window_range>& w = which == 0 ? one_period : degrees;
      std::vector<code_score> fast(pool.size()), before(pool.size()), ref(pool.size());
      const double t_fast = median_seconds(
          [&] {
            for (int pass = 0; pass < passes; ++pass) {
              const search::detail::closed_form_scorer closed_forms(24, d, w);
              for (std::size_t k = 0; k < pool.size(); ++k) {
                std::optional<code_score> s = closed_forms(pool[k]);
                fast[k] = s ? std::move(*s) : search::detail::score_reference(pool[k], 24, d, w);
              }
            }
          },
          7);
      const double t_before = median_seconds(
          [&] {
            for (int pass = 0; pass < passes; ++pass)
              for (std::size_t k = 0; k < pool.size(); ++k)
                before[k] = search::detail::score_baseline(pool[k], 24, d, w);
          },
          7);
      const double t_ref = median_seconds(
          [&] {
            for (std::size_t k = 0; k < pool.size(); ++k)
              ref[k] = search::detail::score_reference(pool[k], 24, d, w);
          },
          3);
      std::size_t fast_differ = 0, before_differ = 0;
      for (std::size_t k = 0; k < pool.size(); ++k) {
        fast_differ += !(fast[k].worst == ref[k].worst && fast[k].mean == ref[k].mean);
        before_differ += !(before[k].worst == ref[k].worst && before[k].mean == ref[k].mean);
      }
      const double n = static_cast<double>(pool.size());
      md += fmt::format(
          "| {} | {:.3g} | {:.3g} | {:.3g} | {:.1f}x | {} |\n",
          which == 0 ? "one period above the longest gap" : "1..10 deg at 10 rev/s",
          n * passes / t_fast, n * passes / t_before, n / t_ref, t_before / t_fast,
          fast_differ == 0 && before_differ == 0
              ? "identical"
              : fmt::format("MISMATCH on {} (before issue 19: {})", fast_differ, before_differ));
    }
  }
  md +=
      "\nWhole searches (`beams-design search`, table output to /dev/null), median wall time and "
      "peak resident memory (ru_maxrss of the child process from wait4; Linux keeps the "
      "parent's high-water mark across exec, so a value equal to the bench's own resident size, "
      "about 23 MB, means at most that). Targets of the operating-range issue: the two "
      "distance searches below 10 s and 2 s, 8 codes identified from 11 bits over 8..24 below "
      "5 s, 32 codes at distance 2 over 2..10 degrees proven or with its gap within 60 s; issue "
      "19's: 5 and 7 codes over 1..10 degrees below 1 s each, 8 codes there proven impossible "
      "below 10 s, the 32-code search below 10 s, 8 codes from 11 bits over 8..24 below 1 s, "
      "with lengths to 32 proven. Under a window range the default lengths run to the last "
      "length with at most 8000 codes identified alone (26 bits from 1 degree, 25 from 2); "
      "`--length-range 8:32` reaches 32 bits: a length past those 8000 codes waits for the "
      "other lengths' ranks, which prune it to its codes that can still enter a rank (up to 120,000 "
      "per length; docs/design.md section 5). The "
      "times include the (worst, mean, W_id) front's threshold passes, capped at 10^6 pairs and "
      "5 x 10^6 nodes.\n\n"
      "For the identified searches the same settings also run in this process twice, "
      "alternately, medians of the same number of runs: as the search is now (*keys*: pairs "
      "refused by their conflict keys; under the ideal receiver the keys decide, and the pairs "
      "they leave skip the exact test, which only a pool the keys do not screen still asks, "
      "with the clearing keys first; docs/design.md section 5) and with "
      "`use_conflict_keys` off (*every pair exact*: the exact test on every pair, the path "
      "before issue 19's keys). Both have the new scoring and colouring, so the ratio is the "
      "keys' alone; the scoring's own gain is in the table above. Results are identical "
      "(checked here: the same ranks and front).\n\n"
      "| command | wall (s) | peak memory (MB) | in process: keys (s) | every pair exact (s) | "
      "speed-up |\n|---|---|---|---|---|---|\n";
  struct run {
    std::vector<std::string> args;
    search::search_settings settings;
    int repeats = 5;
    bool compare = true;  // identified: also the in-process comparison of the edge paths
  };
  std::vector<run> runs(9);
  runs[0].args = {"search", "--ncodes", "6"};
  runs[0].settings.query.ncodes = 6;
  runs[1].args = {"search", "--ncodes", "8", "--length-range", "16:24"};
  runs[1].settings.query.ncodes = 8;
  runs[1].settings.lengths = search::length_range{16, 24};
  // Issue 10's targets for the clique branch and bound (proven optimum, top 10 classes):
  // < 10 s and < 2 s. The previous algorithm (exact tie counting by clique enumeration) did
  // not finish the first in 120 s and took 24 s on the second.
  runs[2].args = {"search", "--ncodes", "16", "--min-distance", "2", "--length-range", "16:20"};
  runs[2].settings.query.ncodes = 16;
  runs[2].settings.query.min_distance = 2;
  runs[2].settings.lengths = search::length_range{16, 20};
  runs[3].args = {"search", "--ncodes", "12", "--min-distance", "3", "--length-range", "16:20"};
  runs[3].settings.query.ncodes = 12;
  runs[3].settings.query.min_distance = 3;
  runs[3].settings.lengths = search::length_range{16, 20};
  // The operating-range targets: identified from 11 bits (the report family's W_id) over
  // lengths 8..24 (< 5 s), and 32 codes at distance 2 identified over 2..10 degrees at
  // 10 rev/s (proven, or its gap, within 60 s; one run: it is the longest).
  runs[4].args = {"search", "--ncodes", "8", "--identify-from", "3388", "--length-range", "8:24"};
  runs[4].settings.query.ncodes = 8;
  runs[4].settings.identify_from.emplace(3388);
  runs[4].settings.lengths = search::length_range{8, 24};
  runs[4].repeats = 3;
  const turret_speed ten_rps = turret_from_rps(10);
  const unit_system units(symbol_timing{}, ten_rps);
  runs[5].args = {"search",       "--ncodes",       "32", "--min-distance", "2",
                  "--window-range-deg", "2:10", "--turret-rps", "10"};
  runs[5].settings.query.ncodes = 32;
  runs[5].settings.query.min_distance = 2;
  runs[5].settings.window =
      window_range{units.ticks_from_degrees(2), units.ticks_from_degrees(10)};
  runs[5].settings.identify_from = runs[5].settings.window->from;
  runs[5].settings.turret = ten_rps;
  runs[5].repeats = 1;
  runs[6].args = {"search", "--ncodes", "5", "--window-range-deg", "1:10", "--turret-rps", "10"};
  runs[6].settings.query.ncodes = 5;
  runs[6].settings.window =
      window_range{units.ticks_from_degrees(1), units.ticks_from_degrees(10)};
  runs[6].settings.identify_from = runs[6].settings.window->from;
  runs[6].settings.turret = ten_rps;
  // The most beacons the report's limits allow at 1..10 degrees (8 are proven impossible).
  runs[7] = runs[6];
  runs[7].args = {"search", "--ncodes", "7", "--window-range-deg", "1:10", "--turret-rps", "10"};
  runs[7].settings.query.ncodes = 7;
  runs[7].repeats = 3;
  // Issue 19: eight beacons are impossible at 1..10 degrees; the proof's time (the command
  // exits 2, saying so).
  const std::size_t eight_codes = 8;
  runs[eight_codes] = runs[6];
  runs[eight_codes].args = {"search", "--ncodes",     "8", "--window-range-deg",
                            "1:10",   "--turret-rps", "10"};
  runs[eight_codes].settings.query.ncodes = 8;
  runs[eight_codes].repeats = 3;
  // The reach: to 32 bits from 1 degree (109,304 codes identified alone at 32; the lengths
  // past 26 are pruned to the ranks for 5 codes; for 8, which rank none, the key-count
  // proof settles them without their graphs).
  // One run each, and no in-process comparison: every pair exact would take many minutes.
  for (int ncodes : {5, 8}) {
    run longest = runs[6];
    longest.args = {"search", "--ncodes", std::to_string(ncodes), "--window-range-deg", "1:10",
                    "--turret-rps", "10", "--length-range", "8:32"};
    longest.settings.query.ncodes = ncodes;
    longest.settings.lengths = search::length_range{8, 32};
    longest.repeats = 1;
    longest.compare = false;
    runs.push_back(longest);
  }
  // Every command first, so that the in-process comparisons below do not raise the
  // high-water mark the children's peak memory is read against.
  std::vector<measured> times;
  for (const run& r : runs) times.push_back(time_search(r.args, r.settings, r.repeats));
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const run& r = runs[i];
    const measured& m = times[i];
    std::string cmd = "beams-design";
    for (const std::string& a : r.args) cmd += " " + a;
    std::string compared = "- | - | -";
    if (r.settings.identify_from && r.compare) {
      const path_comparison e = compare_edge_paths(r.settings, r.repeats);
      compared = fmt::format("{:.3f} | {:.3f} | {:.1f}x{}", e.now, e.before, e.before / e.now,
                             e.same ? "" : " (RESULTS DIFFER)");
    }
    md += fmt::format("| `{}` | {:.3f}{} | {:.1f}{} | {} |\n", cmd, m.seconds,
                      r.repeats == 1 ? " (1 run)" : fmt::format(" (median of {})", r.repeats),
                      static_cast<double>(m.peak_kb) / 1024.0,
                      m.spawned ? "" : " (in process: peak of the whole bench)", compared);
  }
  // A mechanism against the same searches without it (the path before it), in this
  // process, alternately: one table each.
  auto without = [&](const std::string& intro, const std::string& columns,
                     const std::vector<const run*>& which, auto&& turn_off) {
    md += intro + "\n\n| search | " + columns + " | speed-up |\n|---|---|---|---|\n";
    for (const run* r : which) {
      search::search_settings before = r->settings;
      turn_off(before.query);
      const path_comparison e = compare_paths(r->settings, before, r->repeats);
      std::string cmd = "beams-design";
      for (const std::string& a : r->args) cmd += " " + a;
      md += fmt::format("| `{}` | {:.3f} | {:.3f} | {:.2f}x{} |\n", cmd, e.now, e.before,
                        e.before / e.now, e.same ? "" : " (RESULTS DIFFER)");
    }
  };
  // The key-count proof (docs/design.md section 5, "Lengths proven empty by counting keys").
  without("\nLengths proven empty by counting keys (docs/design.md section 5): the same searches "
          "in this process, alternately, as they are and with `family_query::key_count_proof` "
          "off (every length's graph built, the path before it); medians. The results are "
          "identical (checked here).",
          "with the proof (s) | every graph built (s)", {&runs[eight_codes], &runs.back()},
          [](search::family_query& q) { q.key_count_proof = false; });
  // The search's local sets (docs/design.md section 5, "The search below a sparse vertex
  // runs on local sets") and the roots' bounds ("The roots' bounds are computed once, side
  // by side"); and 7 codes to 32 bits, where the search is most of the time.
  run seven_long = runs[7];
  seven_long.args = {"search", "--ncodes",     "7",  "--window-range-deg",
                     "1:10",   "--turret-rps", "10", "--length-range",
                     "8:32"};
  seven_long.settings.lengths = search::length_range{8, 32};
  seven_long.repeats = 1;
  const std::vector<const run*> searched = {&runs[4], &runs[7], &runs[runs.size() - 2],
                                            &seven_long};
  without("\nThe search's local sets (docs/design.md section 5): the same searches in this "
          "process, alternately, as they are and with `family_query::local_sets` off (the "
          "pool's vertex sets at every node, the path before it); medians. The results are "
          "identical (checked here; a test checks the node counts too).",
          "local sets (s) | pool-wide sets (s)", searched,
          [](search::family_query& q) { q.local_sets = false; });
  without("\nThe roots' bounds (docs/design.md section 5): the same searches in this process, "
          "alternately, as they are and with `family_query::root_bounds` off (each root's "
          "child bounded by the search itself, at each pass, the path before it); medians. The "
          "results are identical (checked here; a test checks the node counts too).",
          "roots' bounds once (s) | at each root (s)", searched,
          [](search::family_query& q) { q.root_bounds = false; });
  // The truss (docs/design.md section 5, "Edges in too few triangles are peeled"): the
  // searches to 32 bits, whose long lengths' graphs are sparse.
  without(
      "\nThe truss (docs/design.md section 5): the searches to 32 bits in this process, "
      "alternately, as they are and with `family_query::truss_peeling` off (each graph "
      "peeled to its core only, the path before it); one run each. The results are "
      "identical (checked here; a test checks the ranks, front and exact tie counts too).",
      "truss (s) | core only (s)", {&runs[runs.size() - 2], &seven_long, &runs.back()},
      [](search::family_query& q) { q.truss_peeling = false; });
  return {"Code-family search", md};
}

}  // namespace beams::bench
