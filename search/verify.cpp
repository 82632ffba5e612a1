// The verdicts: the report's family against exhaustive searches under named constraint sets.
#include "beams/search/verify.hpp"

#include <fmt/format.h>

#include "beams/analysis.hpp"
#include "beams/error.hpp"
#include "beams/identification.hpp"
#include "beams/search/identified.hpp"
#include "family_internal.hpp"
#include "finishing_control.hpp"

namespace beams::search {

namespace {

std::string us_text(const rational& value) {
  return fmt::format("{:g}", to_double(value));
}

/// Lines naming each run of the report's code that breaks a receiver limit.
std::vector<std::string> violations_of(const report_code& c, const receiver_limits& limits,
                                       const run_limits& runs) {
  std::vector<std::string> out;
  const std::string& bits = c.written;
  // Cyclic runs of the written code, starting after its last symbol's run ends.
  std::size_t start = 0;
  while (start < bits.size() && bits[start] == bits.back()) ++start;
  std::size_t k = start;
  const std::size_t n = bits.size();
  bool reported_on = false, reported_off = false;
  for (std::size_t done = 0; done < n;) {
    const char level = bits[k % n];
    int run = 0;
    while (done < n && bits[k % n] == level) ++run, ++k, ++done;
    const bool on = level == '1';
    const int lo = on ? runs.min_on : runs.min_off, hi = on ? runs.max_on : runs.max_off;
    if ((run < lo || run > hi) && !(on ? reported_on : reported_off)) {
      const rational us = run * (on ? limits.t1_us : limits.t0_us);
      const us_range& range = on ? limits.burst_us : limits.gap_us;
      std::string why;
      if (run > hi && on && range.max && us > *range.max)
        why = fmt::format("above the {} us burst limit", us_text(*range.max));
      else if (run > hi && !on && limits.max_zero_run && run > *limits.max_zero_run)
        why = fmt::format("more than {} zero{} in a row", *limits.max_zero_run,
                          *limits.max_zero_run == 1 ? "" : "s");
      else if (run > hi)
        why = fmt::format("above the {} us gap limit", range.max ? us_text(*range.max) : "?");
      else
        why = fmt::format("below the {} us {} minimum", range.min ? us_text(*range.min) : "?",
                          on ? "burst" : "gap");
      out.push_back(fmt::format("C_{} = {}: an {} run of {} bits lasts {} us, {}", c.index, bits,
                                on ? "ON" : "OFF", run, us_text(us), why));
      (on ? reported_on : reported_off) = true;
    }
  }
  return out;
}

/// The report's codes as written, in its symbol durations.
std::vector<code> written_family(const verify_result& r) {
  std::vector<code> out;
  for (const report_code& c : r.codes)
    out.push_back(code::from_bits(c.written, r.durations.t1, r.durations.t0));
  return out;
}

bool w_id_within(const std::optional<rational>& w_id, const rational& from) {
  return w_id && *w_id <= from;
}

std::vector<scored_pool> pools_in(const std::vector<scored_pool>& pools, length_range lengths) {
  std::vector<scored_pool> out;
  for (const scored_pool& p : pools)
    if (p.length >= lengths.from && p.length <= lengths.to) out.push_back(p);
  return out;
}

/// The constraints of one set beyond its lengths.
struct set_constraints {
  bool constant_weight = false;
  int min_distance = 0;
  /// Every code identified from this width on (the report family's own W_id, or a range's).
  std::optional<rational> identify_from;
};

constraint_verdict judge(const verify_result& report, const std::vector<scored_pool>& all_pools,
                         std::string name, std::string description, length_range lengths,
                         const set_constraints& constraints, const run_control& control,
                         bool& complete) {
  const bool constant_weight = constraints.constant_weight;
  const int min_distance = constraints.min_distance;
  constraint_verdict v;
  v.name = std::move(name);
  v.description = std::move(description);
  v.lengths = lengths;
  v.constant_weight = constant_weight;
  v.min_distance = min_distance;
  v.identify_from = constraints.identify_from;
  bool same_weight = true;
  for (const report_code& c : report.codes)
    same_weight = same_weight && c.scores.weight() == report.codes[0].scores.weight();
  bool far_apart = true;
  for (std::size_t a = 0; a < report.codes.size(); ++a)
    for (std::size_t b = a + 1; b < report.codes.size(); ++b)
      far_apart = far_apart &&
                  !detail::cyclic_distance_below(report.codes[a].scores.bits,
                                                 report.codes[b].scores.bits, report.length,
                                                 min_distance);
  // Identified from the requirement: always so from its own W_id, not always from a range's.
  const auto& w_id = report.identification_window;
  if (!report.within_limits)
    v.excluded = "it breaks the receiver limits";
  else if (report.length < lengths.from || report.length > lengths.to)
    v.excluded = fmt::format("its length {} is outside {}..{}", report.length, lengths.from,
                             lengths.to);
  else if (constant_weight && !same_weight)
    v.excluded = "its codes differ in weight";
  else if (!far_apart)
    v.excluded = fmt::format("two of its codes are closer than cyclic distance {}", min_distance);
  else if (constraints.identify_from && !w_id)
    v.excluded = "one of its codes is never identified";
  else if (constraints.identify_from && *w_id > *constraints.identify_from)
    v.excluded = fmt::format("its W_id {} is above {}", to_readable(*w_id, "ticks"),
                             to_readable(*constraints.identify_from, "ticks"));
  else if (constraints.identify_from && report.required_timing != report.timing &&
           !w_id_within(family_identification_window(written_family(report),
                                                     report.required_timing),
                        *constraints.identify_from))
    v.excluded = fmt::format("its timing margin is below the {} required",
                             to_readable(report.required_timing.tolerance, "ticks"));
  v.report_admissible = v.excluded.empty();
  std::vector<scored_pool> pools = pools_in(all_pools, lengths);
  family_query query;
  query.ncodes = report.ncodes;
  query.constant_weight = constant_weight;
  query.min_distance = min_distance;
  query.top = 1;
  query.count_ties = true;  // "uniquely" needs the exact count under a distance too
  std::optional<identification_constraint> identified;
  if (constraints.identify_from) {
    identified.emplace(*constraints.identify_from, report.durations, report.required_timing);
    identified->restrict(pools, query, control);
    if (control.stopped()) complete = false;  // codes may have been left unchecked
  }
  family_ranking ranking = rank_families(pools, query, control);
  if (!ranking.complete) complete = false;
  v.front = ranking.pareto;
  if (ranking.ranked.empty()) {
    return v;  // no family at all here (then the report's family is not admissible either)
  }
  v.best = ranking.ranked.front();
  v.best_worst = v.best->worst;
  if (!query.pairwise()) {
    v.worst_ties = families_with_worst(pools, query, v.best_worst, control);
    const mean_optimum m = best_mean(pools, query, control);
    v.best_mean = m.mean;
    v.mean_ties = m.ties;
  } else {
    // The front holds the least mean (with the least worst among such families); families
    // reaching the optimal worst or mean are not counted under a pairwise constraint.
    v.best_mean = v.front.front().mean;
    for (const family& f : v.front) v.best_mean = std::min(v.best_mean, f.mean);
  }
  v.optimal_worst = v.report_admissible && !(v.best_worst < report.worst);
  v.optimal_mean = v.report_admissible && !(v.best_mean < report.mean);
  v.optimal = v.report_admissible && v.best->worst == report.worst && v.best->mean == report.mean &&
              v.best->length == report.length;
  v.unique = v.optimal && v.best->ties == 1;
  bool dominated = false;
  for (const family& q : v.front) {
    const bool not_worse =
        q.worst <= report.worst && q.mean <= report.mean && q.length <= report.length;
    const bool same = q.worst == report.worst && q.mean == report.mean && q.length == report.length;
    if (not_worse && !same) dominated = true;
    const bool on_worst = q.worst < report.worst, on_mean = q.mean < report.mean;
    if (on_worst || on_mean) v.better.push_back({q, on_worst, on_mean});
  }
  v.on_front = v.report_admissible && !dominated;
  return v;
}

}  // namespace

verify_result verify_report(int ncodes, const run_control& control, const receiver_limits& limits,
                            const operating_range& range) {
  if (ncodes < 1)
    throw input_error(fmt::format("invalid {} {}: the report's family has NC >= 1 codes",
                                  param("ncodes"), ncodes));
  if (ncodes > (max_length - 6) / 2)  // no 2 NC + 6 in int before NC is known small
    throw input_error(
        fmt::format("invalid {} {}: the Pareto set reaches length 2NC+6 = {}, beyond {} bits",
                    param("ncodes"), ncodes, 2 * static_cast<long long>(ncodes) + 6, max_length));
  check_operating_range(range.window, range.identify_from);
  check_margin_requirement(range.min_margin, range.identify);
  verify_result r;
  r.ncodes = ncodes;
  r.range = range;
  r.length = 2 * ncodes + 2;
  r.limits = limits;
  r.durations = to_ticks(limits);
  r.runs = to_run_limits(limits);
  r.mean = 0;
  for (int i = 1; i <= ncodes; ++i) {
    report_code c;
    c.index = i;
    c.written = std::string(static_cast<std::size_t>(i), '1') + "0" +
                std::string(static_cast<std::size_t>(2 * ncodes - i), '1') + "0";
    const std::uint64_t canonical = canonical_rotation(from_bits(c.written), r.length);
    code_score s = score(canonical, r.length, r.durations, range.window);
    c.scores = {canonical, r.length, s.worst, s.mean};
    c.bound = variance_bound(code::from_bits(c.written, r.durations.t1, r.durations.t0));
    if (i == 1 || c.scores.worst > r.worst) r.worst = c.scores.worst;
    r.mean += c.scores.mean;
    if (!meets_limits(canonical, r.length, r.runs)) {
      r.within_limits = false;
      for (std::string& line : violations_of(c, limits, r.runs))
        r.violations.push_back(std::move(line));
    }
    r.codes.push_back(std::move(c));
  }
  r.mean /= ncodes;
  // Identification under the receiver's timing model (docs/design.md section 7); the sets
  // require the tolerance raised to the margin asked for, as search does.
  r.timing = range.timing.value_or(timing_model{});
  r.required_timing = required_timing(r.timing, range.min_margin);
  const std::vector<code> written = written_family(r);
  r.identification_window = beams::family_identification_window(written, r.timing);
  r.identify_from = range.identify_from ? range.identify_from : r.identification_window;
  if (r.identify_from) r.margin = family_margin(written, *r.identify_from, r.timing);

  family_query query;
  query.ncodes = ncodes;
  const int shortest = default_lengths(query, r.runs).from;
  const length_range widest{std::min(shortest, r.length), r.length + 4};
  std::uint64_t total = 0;
  for (int length = widest.from; length <= widest.to; ++length)
    total += count_candidates(length, r.runs);  // below 2^60 for lengths <= 64
  if (total > max_search_candidates)
    throw input_error(fmt::format(
        "verify {} {}: lengths {}..{} have {} candidates, more than the {} a search scores",
        param("ncodes"), ncodes, widest.from, widest.to, total, max_search_candidates));
  // The clique search's ceiling, known before anything is scored: the distance set takes
  // every candidate of length L, the identified sets the codes identified alone.
  std::optional<identification_constraint> alone;
  if (r.identify_from && range.identify)
    alone.emplace(*r.identify_from, r.durations, r.required_timing);
  for (int length = widest.from; length <= widest.to; ++length) {
    const std::uint64_t count = count_candidates(length, r.runs);
    std::uint64_t vertices = length == r.length ? count : 0;
    if (alone && count > max_clique_vertices) {
      std::uint64_t admitted = 0;
      for_each_candidate(length, r.runs, [&](std::uint64_t bits) {
        admitted += alone->admits(bits, length);
        return admitted <= max_clique_vertices;
      });
      vertices = std::max(vertices, admitted);
    }
    if (vertices > max_clique_vertices)
      throw input_error(fmt::format(
          "invalid {} {}: {} length {} has more than {} codes, the most the clique search "
          "takes; give a smaller {}",
          param("ncodes"), ncodes,
          length == r.length && count > max_clique_vertices ? "the distance set at"
                                                            : "an identified set at",
          length, max_clique_vertices, param("ncodes")));
  }
  bool complete = true;
  const std::vector<scored_pool> pools =
      score_pools(widest, r.runs, r.durations, range.window, control, complete);
  const int L = r.length;
  // Lengths scored in full: all, or (stopped) those before the last pool, which may be cut.
  const int scored_through =
      complete ? widest.to : (pools.empty() ? widest.from - 1 : pools.back().length - 1);
  // After a stop, the sets whose lengths were scored are still settled, all within one short
  // grace (finishing_control); a set not settled in it is named in r.unfinished.
  std::optional<detail::finishing_control> grace;
  auto settle = [&](std::string name, std::string description, length_range lengths,
                    const set_constraints& constraints) {
    if (lengths.to > scored_through) {
      r.unfinished.push_back(std::move(name));
      return;
    }
    if (control.stopped() && !grace) grace.emplace(control);
    bool finished = true;
    constraint_verdict v = judge(r, pools, name, std::move(description), lengths, constraints,
                                 grace ? grace->control() : control, finished);
    if (finished)
      r.sets.push_back(std::move(v));
    else
      r.unfinished.push_back(std::move(name));
  };
  settle("report-length",
            fmt::format("the report's requirements at its length {}: distinct necklaces, no 00, "
                        "bursts 22..500 us, gaps >= 26 us, 30.8 us bits",
                        L),
            {L, L}, {});
  settle("report-length-constant-weight",
            fmt::format("the same at length {}, every code with the same number of ones "
                        "(the report's checksum)",
                        L),
            {L, L}, {.constant_weight = true, .min_distance = 0, .identify_from = std::nullopt});
  settle("report-length-min-distance-2",
            fmt::format("the same at length {}, any two codes at cyclic Hamming distance >= 2 "
                        "(noise immunity; implied by constant weight)",
                        L),
            {L, L}, {.constant_weight = false, .min_distance = 2, .identify_from = std::nullopt});
  settle("lengths-up-to-report",
            fmt::format("the report's requirements, one length per family, any length {}..{}",
                        widest.from, L),
            {widest.from, L}, {});
  settle("pareto-up-to-2nc+6",
            fmt::format("the Pareto front in (worst, mean, length) over lengths {}..{}",
                        widest.from, widest.to),
            widest, {});
  // The identified sets: from range.identify_from, else from the report family's own W_id.
  const std::optional<rational>& from = r.identify_from;
  std::string from_text;
  if (range.identify_from) {
    from_text = to_readable(*from, "ticks");
  } else if (from) {
    const rational bits = *from / r.durations.t1;
    from_text = fmt::format(
        "the report family's own W_id = {}{}", to_readable(*from, "ticks"),
        r.durations.t1 == r.durations.t0 && denominator(bits) == 1
            ? fmt::format(" ({} bits)", to_string(bits))
            : "");
  }
  if (from && !r.timing.ideal()) from_text += " under the timing model";
  if (from && range.min_margin)
    from_text += fmt::format(" with a margin of at least {}",
                             to_readable(*range.min_margin, "ticks"));
  if (from && range.identify) {
    const set_constraints identified{
        .constant_weight = false, .min_distance = 0, .identify_from = from};
    settle("report-length-identified",
                           fmt::format("the report's requirements at its length {}, every code "
                                       "identified from {} on",
                                       L, from_text),
                           {L, L}, identified);
    settle("identified-up-to-2nc+6",
                           fmt::format("one length per family, any length {}..{}, every code "
                                       "identified from {} on",
                                       widest.from, widest.to, from_text),
                           widest, identified);
  }
  if (!r.unfinished.empty()) {
    std::string names;
    for (const std::string& n : r.unfinished) names += (names.empty() ? "" : ", ") + n;
    r.partial = true;
    r.partial_reason = fmt::format(
        "stopped: {} of {} constraint sets settled; not settled: {}", r.sets.size(),
        r.sets.size() + r.unfinished.size(), names);
  }
  return r;
}

}  // namespace beams::search
