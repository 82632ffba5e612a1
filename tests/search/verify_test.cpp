// Tests for the verdicts: values derived here (gap formulas, window analysis, subsets).
#include "beams/search/verify.hpp"

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <tuple>

#include "beams/analysis.hpp"
#include "beams/curve.hpp"
#include "beams/error.hpp"
#include "output/search_output.hpp"
#include "reference/identification_brute.hpp"
#include "search/search_test_util.hpp"

namespace {

using namespace beams;
using namespace beams::search;
using namespace beams::output;
using beams::search::testing::brute_candidates;
using beams::search::testing::string_distance;

/// Everything about the N-subsets of some lengths, by listing them (engine scores per code).
struct subset_facts {
  exact_real least_worst;
  big_int least_worst_count = 0;
  rational least_mean;
  big_int least_mean_count = 0;
  exact_real best_worst;  // rank 1 by (worst, mean, length)
  rational best_mean;
  int best_length = 0;
  big_int best_count = 0;
  bool any = false;
  std::set<std::tuple<exact_real, rational, int>> all;  // distinct (worst, mean, length)
};

subset_facts list_subsets(int n, int from, int to, bool constant_weight, int min_distance = 0) {
  subset_facts f;
  const receiver_limits limits;
  const run_limits runs = to_run_limits(limits);
  struct scored {
    std::string bits;
    int weight;
    code_score score;
  };
  std::vector<std::vector<scored>> by_length;
  std::vector<exact_real> worsts;
  big_int denominator = 1;
  for (int length = from; length <= to; ++length) {
    by_length.emplace_back();
    for (const std::string& c : brute_candidates(length, runs)) {
      code_score s = score_code(code::from_bits(c, 308, 308));
      worsts.push_back(s.worst);
      const big_int d = boost::multiprecision::denominator(s.mean);
      denominator = denominator / boost::multiprecision::gcd(denominator, d) * d;
      by_length.back().push_back(
          {c, static_cast<int>(std::count(c.begin(), c.end(), '1')), std::move(s)});
    }
  }
  std::sort(worsts.begin(), worsts.end());
  worsts.erase(std::unique(worsts.begin(), worsts.end()), worsts.end());
  REQUIRE(denominator < big_int(1) << 80);
  // Integer keys: worst rank, mean numerator over the common denominator (exact, fast).
  std::map<std::tuple<int, __int128, int>, big_int> classes;
  for (int length = from; length <= to; ++length) {
    const std::vector<scored>& codes = by_length[static_cast<std::size_t>(length - from)];
    std::vector<int> rank;
    std::vector<__int128> mean;
    for (const scored& c : codes) {
      rank.push_back(static_cast<int>(
          std::lower_bound(worsts.begin(), worsts.end(), c.score.worst) - worsts.begin()));
      const rational scaled = c.score.mean * denominator;
      mean.push_back(boost::multiprecision::numerator(scaled).convert_to<__int128>());
    }
    std::vector<std::size_t> pick;
    std::function<void(std::size_t)> choose = [&](std::size_t from_index) {
      if (static_cast<int>(pick.size()) == n) {
        int worst = 0;
        __int128 sum = 0;
        for (std::size_t i : pick) {
          if (constant_weight && codes[i].weight != codes[pick[0]].weight) return;
          for (std::size_t j : pick)
            if (j > i && min_distance > 1 &&
                string_distance(codes[i].bits, codes[j].bits) < min_distance)
              return;
          worst = std::max(worst, rank[i]);
          sum += mean[i];
        }
        ++classes[{worst, sum, length}];
        return;
      }
      for (std::size_t i = from_index; i < codes.size(); ++i) {
        pick.push_back(i);
        choose(i + 1);
        pick.pop_back();
      }
    };
    choose(0);
  }
  auto mean_of = [&](__int128 sum) { return rational(big_int(sum)) / (denominator * n); };
  for (const auto& [key, count] : classes) {
    const auto& [worst_rank, sum, length] = key;
    const exact_real worst = worsts[static_cast<std::size_t>(worst_rank)];
    const rational mean = mean_of(sum);
    if (!f.any) {  // the first key is rank 1 by (worst, mean, length)
      f.best_worst = worst, f.best_mean = mean, f.best_length = length, f.best_count = count;
      f.least_worst = worst;
      f.least_mean = mean;
    }
    f.any = true;
    if (worst == f.least_worst) f.least_worst_count += count;
    if (mean < f.least_mean) f.least_mean = mean, f.least_mean_count = 0;
    if (mean == f.least_mean) f.least_mean_count += count;
    f.all.emplace(worst, mean, length);
  }
  return f;
}

bool dominated(const subset_facts& f, const exact_real& w, const rational& m, int length) {
  for (const auto& [qw, qm, ql] : f.all)
    if (qw <= w && qm <= m && ql <= length && !(qw == w && qm == m && ql == length)) return true;
  return false;
}

void check_verdict(const verify_result& r, const constraint_verdict& v, const subset_facts& f) {
  CAPTURE(v.name);
  REQUIRE(v.best.has_value() == f.any);
  CHECK(v.best_worst == f.least_worst);
  if (v.min_distance <= 1) {
    REQUIRE(v.worst_ties.has_value());
    REQUIRE(v.mean_ties.has_value());
    CHECK(*v.worst_ties == f.least_worst_count);
    CHECK(*v.mean_ties == f.least_mean_count);
  }
  CHECK(v.best_mean == f.least_mean);
  CHECK(v.best->worst == f.best_worst);
  CHECK(v.best->mean == f.best_mean);
  CHECK(v.best->length == f.best_length);
  CHECK(v.best->ties == f.best_count);
  bool far_apart = true;
  for (const report_code& a : r.codes)
    for (const report_code& b : r.codes)
      if (a.index < b.index && string_distance(a.written, b.written) < v.min_distance)
        far_apart = false;
  const bool admissible =
      r.within_limits && v.lengths.from <= r.length && r.length <= v.lengths.to && far_apart;
  CHECK(v.report_admissible == admissible);
  CHECK(v.optimal_worst == (admissible && r.worst == f.least_worst));
  CHECK(v.optimal_mean == (admissible && r.mean == f.least_mean));
  const bool first =
      admissible && r.worst == f.best_worst && r.mean == f.best_mean && r.length == f.best_length;
  CHECK(v.optimal == first);
  CHECK(v.unique == (first && f.best_count == 1));
  CHECK(v.on_front == (admissible && !dominated(f, r.worst, r.mean, r.length)));
  for (const better_family& b : v.better) {
    CHECK(b.on_worst == (b.f.worst < r.worst));
    CHECK(b.on_mean == (b.f.mean < r.mean));
    CHECK((b.on_worst || b.on_mean));
    CHECK(!dominated(f, b.f.worst, b.f.mean, b.f.length));
  }
}

}  // namespace

/// Whether every code of the family (bit strings, symbols of one tick) is identified from
/// every phase at width w, by the tick-string reference.
bool brute_identified_at(const std::vector<std::string>& bits, long w) {
  namespace ref = beams_test::reference;
  const ref::id_family f{bits, 1, 1};
  for (std::size_t i = 0; i < bits.size(); ++i)
    if (ref::analyze_identification(f, i, ref::id_rational(w), 0).p_identify != 1) return false;
  return true;
}

/// The least whole W (ticks) from which the family is identified; 0 if none <= cap.
long brute_w_id(const std::vector<std::string>& bits, long cap) {
  for (long w = 1; w <= cap; ++w)
    if (brute_identified_at(bits, w)) return w;
  return 0;
}

/// Rank 1 by (worst, mean, length) among the NC-code families of lengths from..to whose
/// codes are identified from w bits on (at w, identification being monotone in W), by a
/// clique listing over the pairs the reference accepts (W_id(i | F) is the max over pairs; symbols of one tick, since identification
/// scales with the durations), with the families of that rank counted.
struct identified_best {
  exact_real worst;
  rational mean;
  int length = 0;
  std::vector<std::string> codes;
  int count = 0;
};
identified_best brute_identified_best(int nc, int from, int to, long w) {
  const run_limits runs = to_run_limits(receiver_limits{});
  identified_best best;
  for (int length = from; length <= to; ++length) {
    std::vector<std::string> codes;
    std::vector<code_score> scores;
    for (const std::string& c : brute_candidates(length, runs))
      if (brute_identified_at({c}, w)) {
        codes.push_back(c);
        scores.push_back(score_code(code::from_bits(c, 308, 308)));
      }
    const std::size_t n = codes.size();
    std::vector<std::vector<char>> ok(n, std::vector<char>(n, 0));
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = a + 1; b < n; ++b)
        ok[a][b] = ok[b][a] = brute_identified_at({codes[a], codes[b]}, w);
    std::vector<std::size_t> pick;
    std::function<void(std::size_t)> grow = [&](std::size_t next) {
      if (static_cast<int>(pick.size()) == nc) {
        exact_real worst = scores[pick[0]].worst;
        rational mean = 0;
        for (std::size_t i : pick) worst = std::max(worst, scores[i].worst), mean += scores[i].mean;
        mean /= nc;
        const auto key = std::make_tuple(worst, mean, length);
        const auto held = std::make_tuple(best.worst, best.mean, best.length);
        if (best.count == 0 || key < held) {
          best = {worst, mean, length, {}, 0};
          for (std::size_t i : pick) best.codes.push_back(codes[i]);
        }
        if (key == std::make_tuple(best.worst, best.mean, best.length)) ++best.count;
        return;
      }
      for (std::size_t i = next; i < n; ++i) {
        bool fits = true;
        for (std::size_t j : pick) fits = fits && ok[i][j];
        if (!fits) continue;
        pick.push_back(i);
        grow(i + 1);
        pick.pop_back();
      }
    };
    grow(0);
  }
  return best;
}

TEST_SUITE("verify") {
  TEST_CASE("verdicts for Nc = 3 and 4 agree with listing every family, all five constraint sets") {
    for (int nc : {3, 4}) {
      CAPTURE(nc);
      const verify_result r = verify_report(nc, run_control{});
      REQUIRE(r.sets.size() == 7);  // and the two identified sets, tested for Nc = 5 above
      const int length = 2 * nc + 2, from = r.sets[3].lengths.from;
      check_verdict(r, r.sets[0], list_subsets(nc, length, length, false));
      check_verdict(r, r.sets[1], list_subsets(nc, length, length, true));
      check_verdict(r, r.sets[2], list_subsets(nc, length, length, false, 2));
      check_verdict(r, r.sets[3], list_subsets(nc, from, length, false));
      check_verdict(r, r.sets[4], list_subsets(nc, from, length + 4, false));
    }
  }

  TEST_CASE(
      "the verdict for Nc = 5: optimal on worst in a tie, beaten on mean, unique with constant "
      "weight") {
    const verify_result r = verify_report(5, run_control{});
    CHECK(r.within_limits);
    check_verdict(r, r.sets[0], list_subsets(5, 12, 12, false));
    check_verdict(r, r.sets[1], list_subsets(5, 12, 12, true));
    check_verdict(r, r.sets[2], list_subsets(5, 12, 12, false, 2));
    const constraint_verdict& plain = r.sets[0];
    CHECK(plain.optimal_worst);
    CHECK(*plain.worst_ties == 6);  // 1^11 0 and the five codes with two zeros: C(6, 5)
    CHECK(!plain.optimal_mean);
    CHECK(!plain.unique);
    CHECK(plain.best->ties == 5);  // 1^11 0 with four of the five report codes
    const constraint_verdict& checksum = r.sets[1];
    CHECK(checksum.unique);
    CHECK(r.sets[2].unique);     // 1^11 0 is one bit away from every two-zero code
    CHECK(!r.sets[4].on_front);  // longer codes with fewer zeros per bit dominate
  }

  TEST_CASE("bad verify input is refused") {
    CHECK_THROWS_WITH_AS(verify_report(0, run_control{}), doctest::Contains("invalid ncodes 0"),
                         input_error);
    CHECK_THROWS_AS(verify_report(30, run_control{}), input_error);
    const auto r = beams::search::testing::run_cli("verify --ncodes 0");
    CHECK(r.status == 2);
    CHECK(r.err.find("--ncodes 0") != std::string::npos);
  }

  TEST_CASE("verify text leads with decimals, the exact rationals only with --exact") {
    const auto plain = beams::search::testing::run_cli("verify --ncodes 5");
    const auto exact = beams::search::testing::run_cli("verify --ncodes 5 --exact");
    REQUIRE(plain.status == 0);
    REQUIRE(exact.status == 0);
    // Without --exact: no fraction p/q anywhere and no "(~x)" beside one.
    const std::regex fraction("[0-9]+/[0-9]+");
    CHECK_MESSAGE(!std::regex_search(plain.out, fraction), plain.out);
    CHECK(plain.out.find("(~") == std::string::npos);
    CHECK(plain.out.find("--exact") != std::string::npos);  // it says where the exact ones are
    // The report family's worst, 23716/9 ticks^2 (verified above), as 6 digits: 2635.11.
    const std::string worst = fmt::format("{:.6g}", 23716.0 / 9);
    CHECK(worst == "2635.11");
    CHECK(plain.out.find("family: worst " + worst + " ticks^2") != std::string::npos);
    // With --exact: the exact values too, each code's as JSON gives them.
    CHECK(std::regex_search(exact.out, fraction));
    CHECK(exact.out.find("23716/9") != std::string::npos);
    const auto doc =
        json::parse(beams::search::testing::run_cli("verify --ncodes 5 --format json").out);
    const json& codes = doc.at("report_family").at("codes");
    REQUIRE(codes.size() == 5);
    for (std::size_t k = 0; k < codes.size(); ++k)
      for (const char* what : {"worst", "mean", "bound"}) {
        const std::string value = codes.at(k).at(what).as_string();
        CAPTURE(value);
        CHECK(exact.out.find(value) != std::string::npos);
        if (value.find('/') != std::string::npos) CHECK(plain.out.find(value) == std::string::npos);
      }
    // The codes' table: each column starts at the same place on every row.
    std::istringstream lines(plain.out);
    std::vector<std::string> table;
    for (std::string line; std::getline(lines, line);)
      if (line.starts_with("  code ") || line.starts_with("  C_")) table.push_back(line);
    REQUIRE(table.size() == 6);
    const std::size_t worst_end =
        table[0].find("worst ticks^2") + std::string("worst ticks^2").size();
    for (std::size_t k = 1; k < table.size(); ++k) {
      CAPTURE(table[k]);
      REQUIRE(table[k].size() > worst_end);
      CHECK(table[k][worst_end] == ' ');
      CHECK(table[k][worst_end - 1] != ' ');
    }
  }

  TEST_CASE("beams-design verify --format json carries the verdict fields") {
    const auto r = beams::search::testing::run_cli("verify --ncodes 5 --format json");
    REQUIRE(r.status == 0);
    const json doc = json::parse(r.out);
    const json& first = doc.at("sets").at(0);
    CHECK(first.at("name").as_string() == "report-length");
    CHECK(first.at("worst").as_string() == "23716/9");
    CHECK(first.at("mean").as_string() == "41503/18");
    CHECK(first.at("optimal_worst").as_bool());
    CHECK(!first.at("optimal_mean").as_bool());
    CHECK(!first.at("unique").as_bool());
    CHECK(first.at("better").size() >= 1);
    CHECK(doc.at("sets").at(1).at("unique").as_bool());
    CHECK(doc.at("sets").at(2).at("unique").as_bool());
    CHECK(doc.at("sets").at(2).at("worst_ties").is_null());
  }
}

// The slow verdicts in suites of their own, so that ctest runs them in parallel (each verify
// of NC = 7..9 searches lengths up to 24 under identification).
TEST_SUITE("verify_identified") {
  TEST_CASE("Nc = 5 identified from its own W_id: derived here, the report's family is rank 1") {
    // The report's family, its W_id by the reference: 11 bits (docs/design.md section 4).
    std::vector<std::string> report;
    for (int i = 1; i <= 5; ++i)
      report.push_back(std::string(static_cast<std::size_t>(i), '1') + "0" +
                       std::string(static_cast<std::size_t>(10 - i), '1') + "0");
    const long w = brute_w_id(report, 40);
    CHECK(w == 11);
    const verify_result r = verify_report(5, run_control{});
    REQUIRE(r.identification_window);
    CHECK(*r.identification_window == w * 308);
    auto set_named = [&](const std::string& name) -> const constraint_verdict& {
      for (const constraint_verdict& v : r.sets)
        if (v.name == name) return v;
      FAIL("no set " << name);
      return r.sets.front();
    };
    // Rotations: the report's written codes as necklaces, to compare with the best found.
    auto necklace = [](std::string c) {
      std::string least = c;
      for (std::size_t k = 1; k < c.size(); ++k) least = std::min(least, c.substr(k) + c.substr(0, k));
      return least;
    };
    std::vector<std::string> report_necklaces;
    for (const std::string& c : report) report_necklaces.push_back(necklace(c));
    std::sort(report_necklaces.begin(), report_necklaces.end());
    for (auto [name, from, to] : {std::tuple{"report-length-identified", 12, 12},
                                  std::tuple{"identified-up-to-2nc+6", 8, 16}}) {
      CAPTURE(name);
      const identified_best b = brute_identified_best(5, from, to, w);
      REQUIRE(b.count > 0);
      std::vector<std::string> found = b.codes;
      std::sort(found.begin(), found.end());
      const bool report_is_best = found == report_necklaces && b.count == 1;
      CHECK(report_is_best);  // the definite answer for Nc = 5
      const constraint_verdict& v = set_named(name);
      CHECK(v.unique == report_is_best);
      CHECK(v.optimal);
      REQUIRE(v.best);
      CHECK(v.best->worst == b.worst);
      CHECK(v.best->mean == b.mean);
      CHECK(v.best->length == b.length);
    }
  }

  TEST_CASE("verify over an operating range: range scores, identified from its start") {
    const verify_result plain = verify_report(3, run_control{});
    REQUIRE(plain.identification_window);
    REQUIRE(denominator(*plain.identification_window) == 1);  // whole ticks without timing
    const ticks w = numerator(*plain.identification_window).convert_to<ticks>();
    auto set_named = [](const verify_result& r, const std::string& name) {
      for (const constraint_verdict& v : r.sets)
        if (v.name == name) return v;
      FAIL("no set " << name);
      return r.sets.front();
    };
    for (const ticks start : {w, w - 1}) {
      CAPTURE(start);
      operating_range range;
      range.window = window_range{rational(start), rational(3 * w)};
      range.identify_from = rational(start);
      const verify_result r = verify_report(3, run_control{}, {}, range);
      // Every score is the code's own over the range, not over one period above its gap.
      int moved = 0;
      for (const report_code& c : r.codes) {
        const code_score on_range = score(c.scores.bits, c.scores.length, r.durations, range.window);
        CHECK(c.scores.worst == on_range.worst);
        CHECK(c.scores.mean == on_range.mean);
        if (c.scores.mean != score(c.scores.bits, c.scores.length, r.durations, {}).mean) ++moved;
      }
      CHECK(moved > 0);
      // Identified from the range's start: the report's family only when its W_id fits.
      const constraint_verdict at_length = set_named(r, "report-length-identified");
      CHECK(at_length.report_admissible == (start >= w));
      CHECK((at_length.excluded.find("W_id") != std::string::npos) == (start < w));
      // Rank 1 over the lengths equals the search of the same range and requirement.
      const constraint_verdict over = set_named(r, "identified-up-to-2nc+6");
      search_settings s;
      s.query.ncodes = 3;
      s.lengths = over.lengths;
      s.window = range.window;
      s.identify_from = range.identify_from;
      if (over.best) {
        const search_result searched = run_search(s, run_control{});
        REQUIRE_FALSE(searched.families.ranked.empty());
        CHECK(over.best->worst == searched.families.ranked.front().worst);
        CHECK(over.best->mean == searched.families.ranked.front().mean);
        CHECK(over.best->length == searched.families.ranked.front().length);
      } else {
        CHECK_THROWS_AS((void)run_search(s, run_control{}), input_error);  // none there either
      }
      // The output says what was scored and how to run it again.
      const std::string text = verify_text(r);
      CHECK(text.find("scores: exact sigma^2 in ticks^2 over W from") != std::string::npos);
      CHECK(verify_json(r).at("parameters").at("command").as_string().find("--window-range") !=
            std::string::npos);
    }
    operating_range no_sets;
    no_sets.window = window_range{rational(w), rational(3 * w)};
    no_sets.identify = false;
    CHECK(verify_report(3, run_control{}, {}, no_sets).sets.size() == plain.sets.size() - 2);
    // A requirement wider than any ticks value is kept exactly, not saturated.
    operating_range wide;
    wide.identify_from = rational(big_int("100000000000000000000000"));
    const verify_result far = verify_report(3, run_control{}, {}, wide);
    CHECK(set_named(far, "report-length-identified").identify_from == wide.identify_from);
    CHECK(set_named(far, "report-length-identified").report_admissible);
    operating_range above;
    above.window = window_range{rational(w), rational(3 * w)};
    above.identify_from = rational(w + 1);
    try {
      (void)verify_report(3, run_control{}, {}, above);
      FAIL("expected an input_error");
    } catch (const input_error& e) {
      const auto& p = e.parameters();
      CHECK(std::find(p.begin(), p.end(), "identify_from") != p.end());
    }
  }
}

TEST_SUITE("verify_timing") {
  TEST_CASE("verify judges identification under the timing model and a required margin") {
    const receiver_limits limits;
    const symbol_ticks d = to_ticks(limits);
    // The report's family for Nc = 3, written here from its definition.
    std::vector<code> report;
    for (int i = 1; i <= 3; ++i)
      report.push_back(code::from_bits(std::string(static_cast<std::size_t>(i), '1') + "0" +
                                           std::string(static_cast<std::size_t>(6 - i), '1') + "0",
                                       d.t1, d.t0));
    const timing_model timing{rational(30), rational(0), rational(200)};  // +-3 us, 20 us marks
    operating_range range;
    range.timing = timing;
    const verify_result r = verify_report(3, run_control{}, limits, range);
    const auto ideal_w = family_identification_window(report);
    const auto timed_w = family_identification_window(report, timing);
    REQUIRE(ideal_w);
    REQUIRE(timed_w);
    CHECK(*timed_w > *ideal_w);  // the tolerance costs width
    REQUIRE(r.identification_window);
    CHECK(*r.identification_window == *timed_w);
    REQUIRE(r.identify_from);
    CHECK(*r.identify_from == *timed_w);
    // Identified from its own W_id under +-3 us: its margin covers them.
    REQUIRE(r.margin);
    REQUIRE(r.margin->tolerance);
    CHECK(*r.margin->tolerance >= timing.tolerance);
    // The identified set over the lengths is the search's, under the same model.
    const constraint_verdict* over = nullptr;
    for (const constraint_verdict& v : r.sets)
      if (v.name == "identified-up-to-2nc+6") over = &v;
    REQUIRE(over);
    REQUIRE(over->best);
    search_settings s;
    s.query.ncodes = 3;
    s.lengths = over->lengths;
    s.identify_from = r.identify_from;
    s.timing = timing;
    const search_result searched = run_search(s, run_control{});
    REQUIRE_FALSE(searched.families.ranked.empty());
    CHECK(over->best->worst == searched.families.ranked.front().worst);
    CHECK(over->best->mean == searched.families.ranked.front().mean);
    // A margin above the report family's: the report is no longer a candidate, and every
    // family the identified sets show reaches that margin (recomputed here).
    operating_range strict = range;
    strict.min_margin = *r.margin->tolerance + 1;
    const verify_result m = verify_report(3, run_control{}, limits, strict);
    int judged = 0;
    for (const constraint_verdict& v : m.sets) {
      if (!v.identify_from) continue;
      ++judged;
      CHECK_FALSE(v.report_admissible);
      CHECK(v.excluded.find("margin") != std::string::npos);
      std::vector<family> shown = v.front;
      if (v.best) shown.push_back(*v.best);
      for (const family& f : shown) {
        std::vector<code> codes;
        for (const scored_code& c : f.codes) codes.push_back(to_code(c.bits, c.length, d));
        const auto fm = family_margin(codes, *m.identify_from, timing);
        REQUIRE(fm);
        CHECK((!fm->tolerance || *fm->tolerance >= *strict.min_margin));
      }
    }
    CHECK(judged == 2);
    // The outputs name the model and reproduce the run.
    const std::string command = verify_json(m).at("parameters").at("command").as_string();
    CHECK(command.find("--tolerance-us 3 ") != std::string::npos);
    CHECK(command.find("--mark-excess-us 20") != std::string::npos);
    CHECK(command.find("--min-margin-us") != std::string::npos);
    CHECK(verify_text(m).find("timing: ") != std::string::npos);
  }
}

TEST_SUITE("verify_scores") {
  TEST_CASE("the report family's scores match the gap formulas and the window analysis") {
    for (int nc : {3, 5, 7}) {
      CAPTURE(nc);
      const verify_result r = verify_report(nc, run_control{});
      REQUIRE(r.codes.size() == static_cast<std::size_t>(nc));
      // Two isolated one-bit gaps g = 308 in P = (2nc+2) * 308: the bound sum(g^3)/(6P) and the
      // one-period mean sum(g^3)/(6P) - (sum g^2)^2/(8P^2) (docs/model.md section 5).
      const rational g = 308, period = rational(2 * nc + 2) * 308;
      const rational bound = 2 * g * g * g / (6 * period);
      const rational mean = bound - (2 * g * g) * (2 * g * g) / (8 * period * period);
      CHECK(r.mean == mean);
      CHECK(r.worst == exact_real(bound));
      for (const report_code& c : r.codes) {
        const code written = code::from_bits(c.written, 308, 308);
        CHECK(c.bound == bound);
        // At W = one gap no window starts and ends in gaps (no 00): sigma^2 is the bound there,
        // and a few other widths of the range stay below it.
        CHECK(analyze_window(written, rational(308)).moments.var_error == bound);
        for (int k = 1; k <= 8; ++k)
          CHECK(analyze_window(written, rational(308) + period * k / 9).moments.var_error <= bound);
      }
    }
  }
}

TEST_SUITE("verify_limits") {
  TEST_CASE("from Nc = 9 the report family breaks the 500 us burst limit, and verify says so") {
    for (int nc : {8, 9}) {
      CAPTURE(nc);
      const verify_result r = verify_report(nc, run_control{});
      CHECK(r.within_limits == (nc < 9));
      if (nc == 9) {
        REQUIRE(r.violations.size() == 1);
        CHECK(r.violations[0].find("C_1") != std::string::npos);
        CHECK(r.violations[0].find("17 bits") != std::string::npos);
        CHECK(r.violations[0].find("523.6 us") != std::string::npos);
        for (const constraint_verdict& v : r.sets) {
          CHECK(!v.report_admissible);
          CHECK(!v.optimal);
          CHECK(!v.unique);
          CHECK(v.best->worst > r.worst);  // every admissible family needs a third zero somewhere
        }
      }
    }
  }
}
