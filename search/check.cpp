// Checking a user's family: receiver limits, distinctness under rotation, its least cyclic
// distance, its exact scores, and its rank against the exhaustive search for the same
// constraints (run_search, so the ranking is the one `search` prints).
#include "beams/search/check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>

#include "beams/error.hpp"
#include "beams/identification.hpp"

namespace beams::search {

namespace {

std::uint64_t rotate_left(std::uint64_t bits, int by, int length) {
  if (by == 0) return bits;
  const std::uint64_t mask = length == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << length) - 1;
  return ((bits << by) | (bits >> (length - by))) & mask;
}

/// Least Hamming distance between a and any rotation of b (both `length` bits).
int least_rotation_distance(std::uint64_t a, std::uint64_t b, int length) {
  int best = length;
  for (int r = 0; r < length; ++r)
    best = std::min(best, std::popcount(a ^ rotate_left(b, r, length)));
  return best;
}

/// The broken limits of one code, in words (its cyclic runs, in bits).
std::vector<std::string> violations_of(const std::string& bits, const run_limits& limits) {
  std::vector<std::string> out;
  if (bits.find('0') == std::string::npos) {
    out.push_back("no 0: the receiver sees one endless burst");
    return out;
  }
  // Start after a level change so that no run wraps around the end.
  std::size_t start = 0;
  while (bits[start] == bits[(start + bits.size() - 1) % bits.size()]) ++start;
  const std::size_t n = bits.size();
  for (std::size_t k = 0; k < n;) {
    const char level = bits[(start + k) % n];
    std::size_t len = 0;
    while (k < n && bits[(start + k) % n] == level) ++k, ++len;
    const int l = static_cast<int>(len);
    const bool on = level == '1';
    const int lo = on ? limits.min_on : limits.min_off, hi = on ? limits.max_on : limits.max_off;
    if (l < lo || l > hi) {
      const std::string what = fmt::format(
          "{} run of {} bit{} outside the allowed {}..{} bits", on ? "an ON" : "an OFF", l,
          l == 1 ? "" : "s", lo, hi >= max_length ? std::string("any") : std::to_string(hi));
      if (std::find(out.begin(), out.end(), what) == out.end()) out.push_back(what);
    }
  }
  return out;
}

bool class_better(const family& f, const exact_real& worst, const rational& mean, int length) {
  if (f.worst != worst) return f.worst < worst;
  if (f.mean != mean) return f.mean < mean;
  return f.length < length;
}

}  // namespace

family_file recomputed_family(const family_file& file) {
  family_file f = file;
  const symbol_ticks durations{f.timing.t1, f.timing.t0};
  std::optional<window_option> window;
  if (f.window_from && f.window_to) window = window_option{*f.window_from, *f.window_to};
  rational total = 0;
  f.worst.reset();
  for (family_beacon& b : f.beacons) {
    const code_score s = score(from_bits(b.bits), static_cast<int>(b.bits.size()), durations, window);
    b.worst = s.worst;
    b.mean = s.mean;
    total += s.mean;
    if (!f.worst || *f.worst < s.worst) f.worst = s.worst;
  }
  f.mean = total / static_cast<long long>(f.beacons.size());
  set_identification_windows(f);
  return f;
}

family_check check_family(const check_request& request, const run_control& control) {
  if (request.bits.empty()) throw input_error("check: the family has no codes");
  if (request.bits.size() > max_check_beacons)
    throw input_error(fmt::format("invalid {}: {} beacons, more than the {} check takes",
                                  param("family"), request.bits.size(), max_check_beacons));
  family_check out;
  out.runs = to_run_limits(request.limits);
  out.durations = to_ticks(request.limits);
  for (const std::string& text : request.bits) {
    beacon_check b;
    b.bits = text;
    const std::uint64_t bits = from_bits(text);  // input_error for bad text or > 64 bits
    b.length = static_cast<int>(text.size());
    if (text.find('1') == std::string::npos)
      throw input_error(fmt::format("invalid code '{}': no 1 (the beacon is never seen)", text));
    b.necklace = canonical_rotation(bits, b.length);
    if (!meets_limits(bits, b.length, out.runs)) {
      b.violations = violations_of(text, out.runs);
      if (b.violations.empty()) b.violations.push_back("breaks the receiver limits");
      out.within_limits = false;
    }
    const code_score s = score(bits, b.length, out.durations, request.window);
    b.worst = s.worst;
    b.mean = s.mean;
    out.beacons.push_back(std::move(b));
  }
  const std::size_t n = out.beacons.size();
  bool one_length = true;
  out.constant_weight = true;
  rational total = 0;
  out.worst = out.beacons.front().worst;
  for (const beacon_check& b : out.beacons) {
    one_length = one_length && b.length == out.beacons.front().length;
    out.constant_weight =
        out.constant_weight && std::popcount(b.necklace) == std::popcount(out.beacons[0].necklace);
    total += b.mean;
    out.worst = std::max(out.worst, b.worst);
  }
  out.mean = total / static_cast<long long>(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (out.beacons[i].length == out.beacons[j].length &&
          out.beacons[i].necklace == out.beacons[j].necklace &&
          ++out.rotation_pairs <= max_listed_rotation_pairs)
        out.rotations.emplace_back(i, j);
  out.distinct = out.rotation_pairs == 0;
  if (one_length && n >= 2) {
    int least = max_length;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        least = std::min(least,
                         least_rotation_distance(out.beacons[i].necklace, out.beacons[j].necklace,
                                                 out.beacons[i].length));
    out.min_distance = least;
  }

  // Identification under the request's timing model, and the margin from identify_from.
  std::vector<code> codes;
  for (const beacon_check& b : out.beacons)
    codes.push_back(to_code(from_bits(b.bits), b.length, out.durations));
  out.family_w_id = rational(0);
  for (std::size_t i = 0; i < n; ++i) {
    out.w_id.push_back(identification_window(codes, i, request.timing));
    if (!out.w_id.back() || !out.family_w_id)
      out.family_w_id.reset();
    else
      out.family_w_id = std::max(*out.family_w_id, *out.w_id.back());
  }
  if (request.identify_from) {
    out.identified = out.family_w_id && *out.family_w_id <= *request.identify_from;
    out.margin = family_margin(codes, *request.identify_from, request.timing);
  }

  // The rank among the families the search admits under the same constraints.
  if (!one_length) {
    out.not_ranked = "its codes have different lengths (a searched family has one length)";
    return out;
  }
  if (!out.within_limits) {
    out.not_ranked = "it breaks the receiver limits, so the search does not admit it";
    return out;
  }
  if (!out.distinct) {
    out.not_ranked = "two of its codes are rotations of each other";
    return out;
  }
  if (request.constant_weight && !out.constant_weight) {
    out.not_ranked = "it is not constant weight, which the constraints require";
    return out;
  }
  if (request.min_distance > 1 && out.min_distance && *out.min_distance < request.min_distance) {
    out.not_ranked = fmt::format("its least cyclic distance {} is below the required {}",
                                 *out.min_distance, request.min_distance);
    return out;
  }
  if (!out.identified) {
    out.not_ranked = fmt::format(
        "not every code is identified from {} (its W_id is {}), which the constraints require",
        to_readable(*request.identify_from, "ticks"),
        out.family_w_id ? to_readable(*out.family_w_id, "ticks") : std::string("never"));
    return out;
  }
  search_settings settings;
  settings.limits = request.limits;
  settings.identify_from = request.identify_from;
  settings.timing = request.timing;
  settings.query.ncodes = static_cast<int>(n);
  settings.query.constant_weight = request.constant_weight;
  settings.query.min_distance = request.min_distance;
  settings.query.top = std::max(1, request.top);
  const int length = out.beacons.front().length;
  settings.lengths = request.lengths ? *request.lengths : length_range{length, length};
  if (length < settings.lengths->from || length > settings.lengths->to) {
    out.not_ranked = fmt::format("its length {} is outside the lengths {}..{} it is ranked among",
                                 length, settings.lengths->from, settings.lengths->to);
    return out;
  }
  settings.window = request.window;
  settings.include_repeats = true;  // the family is ranked among all, repeats included
  const search_result result = run_search(settings, control);
  out.partial = result.partial;
  out.ranked = true;
  const std::vector<family>& ranked = result.families.ranked;
  if (!ranked.empty()) out.optimum = ranked.front();
  std::size_t better = 0;
  for (const family& f : ranked)
    if (class_better(f, out.worst, out.mean, length)) ++better;
  out.rank = better + 1;
  out.rank_beyond_top =
      better == ranked.size() && ranked.size() >= static_cast<std::size_t>(settings.query.top);
  out.ties_optimum =
      out.optimum && out.optimum->worst == out.worst && out.optimum->mean == out.mean;
  return out;
}

}  // namespace beams::search
