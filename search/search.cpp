// The search pipeline: lengths, exact candidate counts, enumeration, parallel scoring, families.
#include "beams/search/search.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <charconv>
#include <map>

#include "beams/error.hpp"
#include "beams/range.hpp"
#include "beams/search/identified.hpp"
#include "finishing_control.hpp"
#include "parallel.hpp"

namespace beams::search {

namespace {

/// The largest weight class among the candidates of one length (enumerates them: used only
/// for the short lengths where the default range starts).
std::uint64_t largest_weight_class(int length, const run_limits& runs) {
  std::map<int, std::uint64_t> classes;
  for_each_candidate(length, runs, [&](std::uint64_t bits) {
    ++classes[weight(bits)];
    return true;
  });
  std::uint64_t best = 0;
  for (const auto& [w, n] : classes) best = std::max(best, n);
  return best;
}

/// Codes usable in one family at `length`: all candidates, or the largest weight class. Past
/// max_search_candidates the weight classes are not enumerated: the pigeonhole lower bound
/// count / (length - 1) (weights 1..length-1) stands in, so that no length is enumerated
/// that a search would refuse anyway.
std::uint64_t usable(int length, const family_query& query, const run_limits& runs) {
  const std::uint64_t count = count_candidates(length, runs);
  if (!query.constant_weight || count == 0) return count;
  if (count > max_search_candidates)
    return (count + static_cast<std::uint64_t>(length) - 2) /
           static_cast<std::uint64_t>(std::max(1, length - 1));
  return largest_weight_class(length, runs);
}

void check_query(const family_query& query) {
  if (query.ncodes < 1)
    throw input_error(fmt::format("invalid {} {}: at least 1 code", param("ncodes"), query.ncodes));
  // A family holds distinct candidates, and a search scores at most max_search_candidates:
  // this also keeps 2N + 2 and every count below far inside int.
  if (static_cast<std::uint64_t>(query.ncodes) > max_search_candidates)
    throw input_error(fmt::format(
        "invalid {} {}: at most {} codes (a search scores at most that many candidates)",
        param("ncodes"), query.ncodes, max_search_candidates));
  if (query.top < 1)
    throw input_error(fmt::format("invalid {} {}: at least 1 rank", param("top"), query.top));
  if (query.top > max_top)
    throw input_error(
        fmt::format("invalid {} {}: at most {} ranks", param("top"), query.top, max_top));
  if (query.min_distance < 0)
    throw input_error(fmt::format("invalid {} {}: a distance is >= 0", param("min_distance"),
                                  query.min_distance));
  if (query.min_distance > max_length)
    throw input_error(fmt::format(
        "invalid {} {}: codes have at most {} bits, so no two codes are that far apart",
        param("min_distance"), query.min_distance, max_length));
}

}  // namespace

length_range parse_length_range(std::string_view text) {
  const std::string name = param("length_range");
  const char* expected = "A:B in bits";
  const range_ends ends = split_range(text, name, expected);
  auto read = [&](std::string_view part) {
    long long value = 0;
    auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (part.empty() || ec != std::errc() || ptr != part.data() + part.size())
      throw input_error(fmt::format("invalid {} '{}': expected {}", name, text, expected));
    return checked_length(value, name);
  };
  length_range r{read(ends.from), read(ends.to)};
  if (r.from > r.to)
    throw input_error(
        fmt::format("contradictory {} '{}': {} is above {}", name, text, r.from, r.to));
  return r;
}

timing_model required_timing(const timing_model& timing, const std::optional<rational>& min_margin) {
  timing_model t = timing;
  if (min_margin && *min_margin > t.tolerance) t.tolerance = *min_margin;
  return t;
}

namespace {

/// The candidates of `length` that `keep` admits (all of them without a filter), in
/// enumeration order, the filter called in parallel under control's worker limit; `skipped`
/// counts the others. Once control stops, what is not yet checked is dropped.
std::vector<std::uint64_t> kept_candidates(int length, const run_limits& runs,
                                           const candidate_filter& keep,
                                           const run_control& control, std::uint64_t& skipped) {
  std::vector<std::uint64_t> all;
  for_each_candidate(length, runs, [&](std::uint64_t bits) {
    all.push_back(bits);
    return !control.stopped();
  });
  skipped = 0;
  if (!keep) return all;
  std::vector<char> kept(all.size(), 0);
  beams::detail::with_worker_limit(control, [&] {
    tbb::parallel_for(std::size_t{0}, all.size(), [&](std::size_t k) {
      kept[k] = !control.stopped() && keep(all[k], length);
    });
  });
  std::size_t n = 0;
  for (std::size_t k = 0; k < all.size(); ++k)
    if (kept[k]) all[n++] = all[k];
  skipped = all.size() - n;
  all.resize(n);
  return all;
}

}  // namespace

length_range default_lengths(const family_query& query, const run_limits& runs,
                             const candidate_filter& alone, const run_control& control) {
  check_query(query);
  const bool identified = static_cast<bool>(alone);
  const int report = std::min(2 * query.ncodes + 2, max_length);  // ncodes <= 5 * 10^6 (checked)
  const int upper = identified ? max_length : report;
  std::uint64_t most = 0;
  int most_at = 1;
  for (int length = 1; length <= upper; ++length) {
    const std::uint64_t n = usable(length, query, runs);
    if (n > most) most = n, most_at = length;
    if (n < static_cast<std::uint64_t>(query.ncodes)) continue;
    if (!identified) return {length, report};
    // Identified: on while the next length has at most max_default_vertices codes identified
    // alone (the vertices of its graph).
    // Only the worker limit: the lengths are the search's definition, and a count cut short
    // by a stop would take them on past lengths it did not finish counting.
    run_control workers;
    workers.threads = control.threads;
    int to = length;
    std::uint64_t skipped = 0;
    while (to < max_length &&
           kept_candidates(to + 1, runs, alone, workers, skipped).size() <= max_default_vertices)
      ++to;
    return {length, to};
  }
  throw input_error(fmt::format(
      "{} {}: no length up to {} has {} candidates{} (at most {}, at length {}); "
      "give {} or {}",
      param("ncodes"), query.ncodes, identified ? "64" : fmt::format("2N+2 = {}", report),
      query.ncodes, query.constant_weight ? " of one weight" : "", most, most_at,
      param("length"), param("length_range")));
}

std::string default_lengths_reason(const family_query& /*query*/, const run_limits& runs,
                                   const candidate_filter& alone, length_range lengths) {
  if (lengths.to >= max_length) return fmt::format("{} bits is the longest code", max_length);
  if (!alone)
    return fmt::format("2N+2 = {} bits, the report's longest (without identification longer "
                       "codes only lower sigma^2; ask for longer lengths to search them)",
                       lengths.to);
  return fmt::format("length {} has more than {} codes identified alone (of {} candidates), "
                     "the most the default lengths take; longer lengths are searched when asked "
                     "for ({}), pruned to the ranks",
                     lengths.to + 1, max_default_vertices, count_candidates(lengths.to + 1, runs),
                     param("length_range"));
}

std::vector<scored_pool> score_pools(length_range lengths, const run_limits& runs,
                                     symbol_ticks durations,
                                     const std::optional<window_option>& window,
                                     const run_control& control, bool& complete,
                                     const candidate_filter& keep) {
  // At most 2^L / L + 2^(L/2) necklaces of length L: over L <= 64 the sum stays below 2^60.
  std::uint64_t total = 0;
  for (int length = lengths.from; length <= lengths.to; ++length)
    total += count_candidates(length, runs);
  progress_meter meter(control, "scoring candidates", total);
  std::vector<scored_pool> pools;
  complete = true;
  for (int length = lengths.from; length <= lengths.to && complete; ++length) {
    std::uint64_t skipped = 0;
    const std::vector<std::uint64_t> candidates =
        kept_candidates(length, runs, keep, control, skipped);
    if (control.stopped()) {
      complete = false;
      break;
    }
    meter.add(skipped);
    bool scored_all = true;
    pools.push_back({length,
                     score_candidates(candidates, length, durations, window, control, &meter,
                                      scored_all),
                     skipped});
    complete = scored_all;
  }
  return pools;
}

void check_operating_range(const std::optional<window_option>& window,
                           const std::optional<rational>& identify_from) {
  if (window && (window->from < 0 || window->from > window->to))
    throw input_error(fmt::format("invalid {} {}:{}: expected 0 <= A <= B", param("window_range"),
                                  to_string(window->from), to_string(window->to)));
  if (identify_from && *identify_from < 0)
    throw input_error(fmt::format("invalid {} {}: a window width is >= 0 ticks",
                                  param("identify_from"), to_string(*identify_from)));
  if (window && identify_from && *identify_from > window->from)
    throw input_error(fmt::format(
        "invalid {} {}: above the start {} of the {}; below W_id sigma^2_id depends on the "
        "whole family, so start the range at {} or identify from {}",
        param("identify_from"), to_readable(*identify_from, "ticks"), to_readable(window->from, "ticks"),
        param("window_range"), to_string(*identify_from), to_string(window->from)));
}

void check_margin_requirement(const std::optional<rational>& min_margin, bool identified) {
  if (min_margin && *min_margin < 0)
    throw input_error(fmt::format("invalid {} {}: a margin is >= 0", param("min_margin_us"),
                                  to_readable(*min_margin, "ticks")));
  if (min_margin && !identified)
    throw input_error(fmt::format("{} needs identification (a margin is about identifying from "
                                  "the narrowest window): drop --no-identify",
                                  param("min_margin_us")));
}

search_result run_search(const search_settings& settings, const run_control& control) {
  check_query(settings.query);
  search_result result;
  result.settings = settings;
  result.durations = to_ticks(settings.limits);
  result.runs = to_run_limits(settings.limits);
  family_query query = settings.query;
  check_operating_range(settings.window, settings.identify_from);
  const timing_model timing = settings.required_timing();
  std::optional<identification_constraint> identified;
  candidate_filter keep;
  if (settings.identify_from) {
    identified.emplace(*settings.identify_from, result.durations, timing);
    identified->use_conflict_keys(settings.use_conflict_keys);
    keep = [&c = *identified](std::uint64_t bits, int length) { return c.admits(bits, length); };
  }
  result.lengths =
      settings.lengths ? *settings.lengths : default_lengths(query, result.runs, keep, control);
  result.reach_reason = settings.lengths
                            ? std::string("the lengths asked for")
                            : default_lengths_reason(query, result.runs, keep, result.lengths);
  if (!settings.include_repeats) query.repeat_roots_from = result.lengths.from;
  check_margin_requirement(settings.min_margin, settings.identify_from.has_value());
  if (settings.front == front_axis::margin && !settings.identify_from)
    throw input_error(fmt::format("{} margin needs identification (the margin is about "
                                  "identifying from the narrowest window): drop --no-identify",
                                  param("front_axis")));

  // Limits first, from exact counts (Burnside), before anything is enumerated or scored.
  std::uint64_t total = 0;
  for (int length = result.lengths.from; length <= result.lengths.to; ++length)
    total += count_candidates(length, result.runs);  // below 2^60 over every length <= 64
  if (total > max_search_candidates)
    throw input_error(
        fmt::format("lengths {}..{} have {} candidates, more than the {} one search scores; narrow "
                    "--length-range or the limits",
                    result.lengths.from, result.lengths.to, total, max_search_candidates));
  std::uint64_t most = 0;
  int most_at = result.lengths.from;
  length_range searched{0, 0};
  for (int length = result.lengths.from; length <= result.lengths.to; ++length) {
    const std::uint64_t count = count_candidates(length, result.runs);
    const std::uint64_t fit =
        query.constant_weight && count >= static_cast<std::uint64_t>(query.ncodes)
            ? largest_weight_class(length, result.runs)
            : count;
    const bool enough = fit >= static_cast<std::uint64_t>(query.ncodes);
    result.per_length.push_back({length, count, 0, enough});
    if (fit > most) most = fit, most_at = length;
    if (enough) {
      if (searched.from == 0) searched.from = length;
      searched.to = length;
    }
    // Under identification the codes identified alone are fewer; the graph checks its size.
    if (enough && query.pairwise() && !identified && fit > max_clique_vertices)
      throw input_error(fmt::format(
          "{}: length {} has {} candidates{}, the clique search takes at most {} per length; "
          "narrow --length-range or the limits",
          query.min_distance > 1 ? fmt::format("--min-distance {}", query.min_distance)
                                 : std::string("pairwise constraints"),
          length, fit, query.constant_weight ? " in its largest weight class" : "",
          max_clique_vertices));
  }
  if (searched.from == 0) {
    const char* kind = query.constant_weight ? " of one weight" : "";
    if (result.lengths.from == result.lengths.to)
      throw input_error(fmt::format(
          "{} {}: only {} candidate{}{} exist at length {} under these limits", param("ncodes"),
          query.ncodes, most, most == 1 ? "" : "s", kind, result.lengths.from));
    throw input_error(
        fmt::format("{} {}: at most {} candidate{}{} exist at one length in {}..{} (at length {}) "
                    "under these limits",
                    param("ncodes"), query.ncodes, most, most == 1 ? "" : "s", kind,
                    result.lengths.from, result.lengths.to, most_at));
  }

  bool complete = true;
  std::vector<scored_pool> pools = score_pools(searched, result.runs, result.durations,
                                               settings.window, control, complete, keep);
  // Lengths with too few codes are skipped by rank_families; keep only the searched ones.
  if (!complete) {
    result.partial = true;
    result.scored_all = false;
    result.partial_reason =
        "interrupted while scoring: the families are the best among the candidates scored";
  }
  // After a stop, what was scored is still ranked, within a short grace. The pools hold only
  // admitted codes already (filtered before scoring): constrain prepares them, adds the edges.
  std::optional<detail::finishing_control> grace;
  if (control.stopped()) grace.emplace(control);
  if (identified) identified->constrain(pools, query, grace ? grace->control() : control);
  if (!grace && control.stopped()) {
    grace.emplace(control);
    if (identified && !result.partial) {
      result.partial = true;
      result.partial_reason = "interrupted while applying the identification requirement: the "
                              "families are those ranked in the grace after the stop";
    }
  }
  const run_control& ranking_control = grace ? grace->control() : control;
  result.families = rank_families(pools, query, ranking_control);
  if (!result.families.complete && !result.partial) {
    result.partial = true;
    result.partial_reason = result.families.incomplete_reason;
  }
  for (length_summary& s : result.per_length)
    for (const scored_pool& p : pools)
      if (p.length == s.length) {
        s.scored = p.codes.size() + p.filtered_out;
        s.identified = p.codes.size();
      }
  // Each ranked family's W_id on its own, in parallel (a 32-code family has 992 pairs).
  std::vector<family>& ranked = result.families.ranked;
  beams::detail::with_worker_limit(ranking_control, [&] {
    tbb::parallel_for(std::size_t{0}, ranked.size(), [&](std::size_t k) {
      ranked[k].identification_window =
          family_identification_window(ranked[k], result.durations, timing);
    });
  });
  family_query front_query = settings.query;
  front_query.repeat_roots_from = query.repeat_roots_from;
  if (settings.front == front_axis::margin) {
    // `query` carries the search's identification edges; the margin, like the search's own,
    // is measured under the model without min_margin.
    result.families.pareto =
        margin_front(pools, query, result.durations, *settings.identify_from,
                     settings.timing, result.families, ranking_control, result.front_complete,
                     result.front_explored_to);
  } else {
    result.families.pareto = identification_front(
        pools, front_query, result.durations, timing, result.families, ranking_control,
        result.front_complete, result.front_explored_to, settings.use_conflict_keys);
  }
  if (settings.identify_from) {  // the ranked families' and the front's, which has its own
    std::vector<family*> families;
    for (family& f : result.families.ranked) families.push_back(&f);
    if (settings.front != front_axis::margin)
      for (family& f : result.families.pareto) families.push_back(&f);
    set_timing_margins(families, result.durations, *settings.identify_from, settings.timing,
                       ranking_control);
  }
  if (result.families.ranked.empty() && !result.partial)
    throw input_error(fmt::format(
        "no family of {} codes meets these constraints at lengths {}..{}{}{} (proven: every "
        "candidate was scored and every clique searched; nothing is claimed for longer codes, "
        "the lengths stop at {}: {}){}",
        query.ncodes, result.lengths.from, result.lengths.to,
        query.min_distance > 1
            ? fmt::format(" with {} {}", param("min_distance"), query.min_distance)
            : "",
        identified ? fmt::format(", identified from {}", to_readable(identified->from(), "ticks")) : "",
        result.lengths.to, result.reach_reason,
        identified ? fmt::format("; fewer codes, a larger {} (the narrowest window) or looser receiver limits may allow one",
                                 param("identify_from"))
                   : ""));
  return result;
}

}  // namespace beams::search
