// Tests of the field (docs/field.md): the pose covariance against independent algebra, its
// growth toward the beacons' circle, symmetry, the textbook bearing-only covariance, collisions,
// exact identification at each window, Monte Carlo against Sigma, ToTal, and the assignment
// against brute force (tests/reference/field_brute.hpp).
#include "beams/field.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <numbers>
#include <string>
#include <vector>

#include "beams/error.hpp"
#include "beams/family_file.hpp"
#include "beams/field_file.hpp"
#include "beams/identification.hpp"
#include "beams/json.hpp"
#include "beams/text_file.hpp"
#include "cli_runner.hpp"
#include "reference/field_brute.hpp"
#include "scratch_dir.hpp"

namespace {

using namespace beams;
namespace ref = beams_test::reference;

constexpr double deg = std::numbers::pi / 180;

// Unit-tick bits, a turret of 720 ticks per turn (2 ticks per degree), a Gaussian-gain law of
// 8 deg at 1 m gone at 6 m: windows of about 4..16 ticks, near the report family's W_id of 11.
field_model small_model(const std::vector<std::string>& bits, const std::vector<field_point>& at) {
  field_model m;
  m.shape = field_shape::rectangle(2000, 1000);
  for (const std::string& b : bits) m.family.push_back(code::from_bits(b));
  for (std::size_t k = 0; k < bits.size(); ++k) m.family_ids.push_back(static_cast<int>(k + 1));
  m.units = unit_system(timing_in_ticks(1, 1, rational(1)), turret_from_period_us(rational(720)));
  m.law = window_law::gaussian(8, 1000, 6000);
  m.min_p_identify = rational(1, 2);
  for (std::size_t k = 0; k < at.size(); ++k)
    m.beacons.push_back({"B" + std::to_string(k + 1), at[k], k});
  return m;
}

const std::vector<std::string> report5 = {"101111111110", "110111111110", "111011111110",
                                          "111101111110", "111110111110"};
const std::vector<field_point> three = {{-100, -100}, {2100, -100}, {1000, 1100}};

double rel(double a, double b) { return std::fabs(a - b) / std::max({std::fabs(a), std::fabs(b), 1e-300}); }

void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

// The best assignment by brute force: every permutation of the family's codes over the
// beacons (all codes when as many as beacons), each point scored with the engine's one-window
// analysis at the map's rounded windows (not its curves), the covariance by the reference.
struct brute_assignment {
  std::size_t covered = 0;
  double worst = 0;
  std::vector<std::size_t> codes;
};
brute_assignment brute_force_assignment(const field_model& m, const field_grid& g) {
  const field_evaluation geometry = evaluate_field(m, g);
  const double rad_per_tick = to_double(m.units.degrees_per_tick("test")) * deg;
  const double extra2 = m.sigma_extra_deg * deg * m.sigma_extra_deg * deg;
  std::map<std::pair<std::size_t, std::int64_t>, identification_analysis> analyses;
  auto analysis = [&](std::size_t c, std::int64_t key) -> const identification_analysis& {
    auto it = analyses.find({c, key});
    if (it == analyses.end())
      it = analyses
               .emplace(std::pair{c, key},
                        analyze_identification(m.family, c, window_of_key(m, key), m.timing))
               .first;
    return it->second;
  };
  const std::size_t nb = m.beacons.size();
  REQUIRE(m.family.size() == nb);
  std::vector<std::size_t> perm(nb);
  for (std::size_t k = 0; k < nb; ++k) perm[k] = k;
  brute_assignment best;
  bool have = false;
  do {
    std::size_t cov = 0;
    double worst = 0;
    for (std::size_t k = 0; k < geometry.points.size(); ++k) {
      const field_point_result& r = geometry.points[k];
      if (!r.inside) continue;
      const field_point p = g.at(k % g.columns, k / g.columns);
      std::vector<std::array<double, 2>> b;
      std::vector<double> var;
      for (std::size_t i = 0; i < nb; ++i) {
        const beacon_view& v = r.beacons[i];
        if (!v.seen || v.collides) continue;
        const identification_analysis& an = analysis(perm[i], v.window_key);
        if (an.p_identify <= 0 || an.p_identify < m.min_p_identify) continue;
        b.push_back({m.beacons[i].at.x, m.beacons[i].at.y});
        var.push_back(to_double(an.identified.moments.var_error) * rad_per_tick * rad_per_tick +
                      extra2);
      }
      if (b.size() < 3) continue;
      const auto s = ref::bearing_only_position_covariance(p.x, p.y, b, var);
      if (!s) continue;
      ++cov;
      worst = std::max(worst, std::sqrt((*s)[0] + (*s)[2]));
    }
    if (!have || cov > best.covered || (cov == best.covered && worst < best.worst * (1 - 1e-9)))
      have = true, best = {cov, worst, perm};
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

}  // namespace

TEST_SUITE("field") {
  TEST_CASE("for three beacons Sigma equals H^-1 R H^-T, with R from the engine's exact analysis") {
    field_model m = small_model(report5, three);
    m.sigma_extra_deg = 0.02;
    const field_grid g = make_field_grid(m.shape, 250);
    const field_evaluation e = evaluate_field(m, g);
    const double rad_per_tick = 0.5 * deg;
    int checked = 0;
    for (std::size_t k = 0; k < e.points.size(); ++k) {
      const field_point_result& r = e.points[k];
      if (!r.fix) continue;
      REQUIRE(r.usable == 3);
      const field_point p = g.at(k % g.columns, k / g.columns);
      std::array<std::array<double, 2>, 3> b;
      std::array<double, 3> var;
      for (int i = 0; i < 3; ++i) {
        b[i] = {m.beacons[i].at.x, m.beacons[i].at.y};
        // The window exactly, and the engine's one-window analysis there (not the curve).
        const identification_analysis a =
            analyze_identification(m.family, m.beacons[i].code, window_of_key(m, r.beacons[i].window_key));
        CHECK(std::fabs(to_double(a.p_identify) - r.beacons[i].p_identify) <= 1e-15);
        var[i] = to_double(a.identified.moments.var_error) * rad_per_tick * rad_per_tick +
                 0.02 * deg * 0.02 * deg;
      }
      const auto s = ref::three_beacon_covariance(p.x, p.y, b, var);
      REQUIRE(s);
      CHECK(rel(r.covariance[0], (*s)[0][0]) < 1e-6);
      CHECK(rel(r.covariance[3], (*s)[1][1]) < 1e-6);
      CHECK(rel(r.covariance[5], (*s)[2][2]) < 1e-6);
      CHECK(std::fabs(r.covariance[1] - (*s)[0][1]) < 1e-6 * std::sqrt((*s)[0][0] * (*s)[1][1]));
      ++checked;
    }
    CHECK(checked > 5);
  }

  TEST_CASE("position sigma grows without bound toward the circle through the three beacons") {
    // Beacons on the circle of centre (500, 500) and radius 500 sqrt(2); points on a ray from
    // the centre toward the circle at distance eps from it.
    const std::vector<field_point> b = {{0, 0}, {1000, 0}, {0, 1000}};
    const std::vector<double> var(3, 1e-6);
    const double radius = 500 * std::sqrt(2.0);
    const double ux = std::cos(1.0), uy = std::sin(1.0);
    double previous = 0;
    for (double eps : {100.0, 10.0, 1.0, 0.1, 0.01}) {
      const field_point p{500 + (radius - eps) * ux, 500 + (radius - eps) * uy};
      const auto s = bearing_covariance(p, b, var);
      REQUIRE(s);
      const double sigma = position_sigma(*s);
      CHECK(sigma > 5 * previous);  // about 1/eps
      previous = sigma;
    }
    CHECK(previous > 1e4);
    // On the circle itself there is no fix.
    CHECK_FALSE(bearing_covariance({500 + radius * ux, 500 + radius * uy}, b, var));
  }

  TEST_CASE("a mirror-symmetric layout gives mirror-symmetric maps") {
    // Beacons 1 and 2 mirror each other about x = 1000 and send codes that are each other's
    // reversal; beacon 3 on the axis sends a code equal to its own reversal (up to rotation).
    // Reversal maps the family onto itself, so P_id and sigma_id^2 agree across the mirror.
    field_model m = small_model({"1110100", "0010111", "1111110"}, three);
    m.sigma_extra_deg = 0.05;
    const field_grid g = make_field_grid(m.shape, 100);
    const field_evaluation e = evaluate_field(m, g);
    int fixes = 0;
    for (std::size_t j = 0; j < g.rows; ++j)
      for (std::size_t i = 0; i < g.columns; ++i) {
        const field_point_result& a = e.points[j * g.columns + i];
        const field_point_result& b = e.points[j * g.columns + (g.columns - 1 - i)];
        REQUIRE(a.fix == b.fix);
        CHECK(a.identified == b.identified);
        CHECK(a.collision == b.collision);
        CHECK(a.beacons[0].p_identify == b.beacons[1].p_identify);
        CHECK(a.beacons[2].p_identify == b.beacons[2].p_identify);
        if (!a.fix) continue;
        ++fixes;
        CHECK(rel(a.position_sigma_mm, b.position_sigma_mm) < 1e-9);
        CHECK(rel(a.heading_sigma_deg, b.heading_sigma_deg) < 1e-9);
      }
    CHECK(fixes > 10);
  }

  TEST_CASE("ideal codes and sigma_extra alone give the textbook bearing-only covariance") {
    field_model m = small_model(report5, {{-100, -100}, {2100, -100}, {1000, 1100}, {-100, 1100}});
    m.ideal_codes = true;
    m.sigma_extra_deg = 0.1;
    const field_grid g = make_field_grid(m.shape, 200);
    const field_evaluation e = evaluate_field(m, g);
    int checked = 0;
    for (std::size_t k = 0; k < e.points.size(); ++k) {
      const field_point_result& r = e.points[k];
      if (!r.fix) continue;
      const field_point p = g.at(k % g.columns, k / g.columns);
      std::vector<std::array<double, 2>> b;
      for (std::size_t i = 0; i < m.beacons.size(); ++i)
        if (r.beacons[i].usable()) b.push_back({m.beacons[i].at.x, m.beacons[i].at.y});
      const auto s = ref::bearing_only_position_covariance(
          p.x, p.y, b, std::vector<double>(b.size(), 0.1 * deg * 0.1 * deg));
      REQUIRE(s);
      CHECK(rel(r.covariance[0], (*s)[0]) < 1e-9);
      CHECK(rel(r.covariance[3], (*s)[2]) < 1e-9);
      CHECK(r.code_sigma_mm == 0);
      CHECK(rel(r.extra_sigma_mm, r.position_sigma_mm) < 1e-9);
      ++checked;
    }
    CHECK(checked > 20);
  }

  TEST_CASE("collisions lie exactly where two windows overlap on the circle") {
    // Two beacons close together, seen from most of the field at a small angle apart.
    field_model m = small_model(report5, {{900, 1100}, {1100, 1100}, {-100, -100}, {2100, -100}});
    m.law = window_law::table({{500, 30}, {1500, 12}, {3000, 6}});
    m.ideal_codes = true;  // collisions depend on the windows only
    const field_grid g = make_field_grid(m.shape, 50);
    const field_evaluation e = evaluate_field(m, g);
    int collisions = 0, apart = 0;
    for (std::size_t k = 0; k < e.points.size(); ++k) {
      const field_point_result& r = e.points[k];
      const field_point p = g.at(k % g.columns, k / g.columns);
      bool any = false;
      for (std::size_t a = 0; a < m.beacons.size(); ++a)
        for (std::size_t b = a + 1; b < m.beacons.size(); ++b) {
          auto bearing = [&](std::size_t i) {
            return std::atan2(m.beacons[i].at.y - p.y, m.beacons[i].at.x - p.x) / deg;
          };
          auto window = [&](std::size_t i) {
            return m.law.window_deg(std::hypot(m.beacons[i].at.x - p.x, m.beacons[i].at.y - p.y));
          };
          if (window(a) > 0 && window(b) > 0 &&
              ref::arcs_overlap(bearing(a), window(a), bearing(b), window(b)))
            any = true;
        }
      CHECK(r.collision == any);
      (any ? collisions : apart)++;
    }
    CHECK(collisions > 10);
    CHECK(apart > 10);
  }

  TEST_CASE("the window law: table interpolation, clamping, range; Gaussian through its point") {
    const window_law t = window_law::table({{1000, 6}, {2000, 4}, {4000, 1}});
    CHECK(t.window_deg(500) == 6);
    CHECK(t.window_deg(1500) == doctest::Approx(5));
    CHECK(t.window_deg(3000) == doctest::Approx(2.5));
    CHECK(t.window_deg(4001) == 0);
    const window_law gl = window_law::gaussian(5, 1000, 6000);
    CHECK(gl.window_deg(1000) == doctest::Approx(5));
    CHECK(gl.window_deg(6000) == 0);
    CHECK(gl.window_deg(2000) < 5);
    CHECK_THROWS_AS(window_law::table({{1000, 4}, {2000, 5}}), input_error);
    CHECK_THROWS_AS(window_law::table({{1000, 4}}), input_error);
    CHECK_THROWS_AS(window_law::gaussian(5, 2000, 1000), input_error);
  }

  TEST_CASE("ToTal and Gauss-Newton recover the pose from exact bearings") {
    const std::array<field_point, 3> b{{{-100, -100}, {2100, -100}, {1000, 1100}}};
    const double x = 700, y = 300, heading = 0.4;
    std::array<double, 3> alpha;
    std::vector<double> all;
    for (int k = 0; k < 3; ++k) {
      alpha[k] = std::atan2(b[k].y - y, b[k].x - x) - heading;
      all.push_back(alpha[k]);
    }
    const auto pose = total_pose(b, alpha);
    REQUIRE(pose);
    CHECK((*pose)[0] == doctest::Approx(x).epsilon(1e-9));
    CHECK((*pose)[1] == doctest::Approx(y).epsilon(1e-9));
    CHECK((*pose)[2] == doctest::Approx(heading).epsilon(1e-9));
    const auto ls = least_squares_pose({b[0], b[1], b[2]}, all, {1, 1, 1}, {650, 350, 0.3});
    REQUIRE(ls);
    CHECK((*ls)[0] == doctest::Approx(x).epsilon(1e-7));
    CHECK((*ls)[1] == doctest::Approx(y).epsilon(1e-7));
  }

  TEST_CASE("the exact angle error of a phase averages to the analysis' moments") {
    // Over the phases k/4 of a period (W integer: the error is affine between integer cuts,
    // so the midpoint rule on quarter ticks is exact for the mean of an affine function).
    const code c = code::from_bits("110111111110");
    const rational w(9);
    const window_analysis a = analyze_window(c, w);
    rational sum = 0, count = 0;
    for (int k = 0; k < 4 * c.period(); ++k) {
      const rational tau = rational(2 * k + 1, 8);
      const auto e = window_angle_error(c, tau, w);
      if (!e) continue;
      sum += *e;
      count += 1;
    }
    CHECK(count / (4 * c.period()) == a.p_detect);
    CHECK(sum / count == a.moments.mean_error);
  }

  TEST_CASE("Monte Carlo agrees with Sigma within its confidence interval at small errors") {
    field_model m = small_model(report5, three);
    m.sigma_extra_deg = 0.01;
    const field_grid g = make_field_grid(m.shape, 400);
    const field_evaluation e = evaluate_field(m, g);
    const field_monte_carlo mc = monte_carlo_field(m, e, 400, 7);
    REQUIRE(mc.compared >= 3);
    CHECK(mc.ratio_median == doctest::Approx(1).epsilon(0.1));
    CHECK(mc.within_interval >= 0.6);
    // Deterministic for a seed, whatever the thread count.
    run_control one;
    one.threads = 1;
    const field_monte_carlo again = monte_carlo_field(m, e, 400, 7, one);
    for (std::size_t k = 0; k < mc.points.size(); ++k)
      CHECK(mc.points[k].position_sigma_mm == again.points[k].position_sigma_mm);
  }

  TEST_CASE("the map does not depend on the thread count") {
    field_model m = small_model(report5, three);
    const field_grid g = make_field_grid(m.shape, 200);
    run_control one;
    one.threads = 1;
    const field_evaluation a = evaluate_field(m, g), b = evaluate_field(m, g, one);
    for (std::size_t k = 0; k < a.points.size(); ++k) {
      CHECK(a.points[k].fix == b.points[k].fix);
      CHECK(a.points[k].position_sigma_mm == b.points[k].position_sigma_mm);
    }
  }

  TEST_CASE("the assignment is optimal against brute force over all permutations") {
    field_model m = small_model({"101111111110", "110111111110", "111011111110", "111101111110"},
                                {{-100, -100}, {2100, -100}, {1000, 1100}, {-100, 1100}});
    m.min_p_identify = 1;
    m.sigma_extra_deg = 0.01;
    const field_grid g = make_field_grid(m.shape, 400);
    const field_assignment a = assign_field_codes(m, g);
    const brute_assignment brute = brute_force_assignment(m, g);
    const std::size_t best_cov = brute.covered;
    const double best_worst = brute.worst;
    CHECK(a.covered == best_cov);
    CHECK(rel(a.worst_sigma_mm, best_worst) < 1e-6);
    CHECK(a.leaves <= a.assignments);
    CHECK(a.assignments == 24);
  }

  TEST_CASE("the field file: members, a relative family path, and refusals naming the member") {
    const std::string family =
        R"({"format":"beams-family","version":1,"timing":{"tick_us":"1","t1_ticks":1,"t0_ticks":1},)"
        R"("beacons":[{"id":1,"bits":"101111111110"},{"id":2,"bits":"110111111110"},{"id":3,"bits":"111011111110"}]})";
    auto loader = [&](const std::string& path) {
      CHECK(path == "dir/fam.json");
      return parse_family_text(family, path);
    };
    const std::string base =
        R"({"format":"beams-field","version":1,"field":{"width_mm":3000,"height_mm":2000},)"
        R"("family":"fam.json","turret":{"period_us":"720"},"window":{"table":[[500,10],[4000,2]]},)"
        R"("beacons":[{"x_mm":-62,"y_mm":-62,"id":1},{"x_mm":3062,"y_mm":1000,"id":2},{"x_mm":-62,"y_mm":2062,"id":3}],)"
        R"("sigma_extra_deg":0.05,"timing_model":{"tolerance_us":"1/4"}})";
    const field_file f = parse_field_text(base, "f.json", "dir", loader);
    CHECK(f.model.beacons.size() == 3);
    CHECK(f.model.beacons[1].code == 1);
    CHECK(f.model.timing.tolerance * f.model.units.tick_us() == rational(1, 4));
    CHECK(f.model.law.is_table());
    auto refused = [&](std::string text, const std::string& member) {
      try {
        parse_field_text(text, "f.json", "dir", loader);
        FAIL("accepted: " << text);
      } catch (const input_error& e) {
        CHECK_MESSAGE(std::string(e.what()).find(member) != std::string::npos, e.what());
      }
    };
    auto with = [&](const std::string& from, const std::string& to) {
      std::string t = base;
      t.replace(t.find(from), from.size(), to);
      return t;
    };
    refused(with("\"id\":3}", "\"id\":9}"), "beacons[2].id");
    refused(with("\"id\":3}", "\"id\":1}"), "already on another beacon");
    refused(with("\"width_mm\":3000", "\"width_mm\":-1"), "width_mm");
    refused(with("[4000,2]", "[400,2]"), "window.table");
    refused(with("\"period_us\":\"720\"", "\"period_us\":\"0\""), "turret.period_us");
    refused(with("\"beams-field\"", "\"beams-family\""), "format");
    refused(with("\"tolerance_us\":\"1/4\"", "\"tolerance_rel\":\"1\""), "tolerance_rel");
    refused(with("\"sigma_extra_deg\":0.05", "\"sigma_extra_deg\":-1"), "sigma_extra_deg");
    refused("{", "not JSON");
  }
}

TEST_SUITE("field") {
  TEST_CASE("search --field: the range from the field, a family identified from its narrow end, "
            "and the assignment of brute force") {
    beams::testing::scratch_dir dir;
    const std::string family_text =
        R"({"format":"beams-family","version":1,"timing":{"tick_us":"1","t1_ticks":1,"t0_ticks":1},)"
        R"("beacons":[{"id":1,"bits":"101111111110"},{"id":2,"bits":"110111111110"},{"id":3,"bits":"111011111110"}]})";
    // 720 ticks per turn (2 ticks per degree); beacons at most 2506 mm from a cell centre, so
    // every beacon is seen everywhere (the table reaches 3000 mm).
    const std::string field_text =
        R"({"format":"beams-field","version":1,"field":{"width_mm":2000,"height_mm":1000},)"
        R"("family":"placeholder.family.json","turret":{"period_us":"720"},)"
        R"("window":{"table":[[500,15],[3000,8]]},)"
        R"("beacons":[{"name":"A","x_mm":-100,"y_mm":-100,"id":1},{"name":"B","x_mm":2100,"y_mm":-100,"id":2},)"
        R"({"name":"C","x_mm":1000,"y_mm":1100,"id":3}],)"
        R"("sigma_extra_deg":0.05,"timing_model":{"tolerance_us":"1/8"},"grid_mm":250})";
    write_file(dir.path("placeholder.family.json"), family_text);
    write_file(dir.path("f.field.json"), field_text);
    const std::string saved = dir.path("found.family.json");
    const beams::testing::cli_outcome o =
        beams::testing::run_cli({"search", "--field", dir.path("f.field.json"), "--length-range",
                                 "6:10", "--burst-us", "1:", "--gap-us", "1:", "--top", "1",
                                 "--threads", "2", "--save", saved, "--monte-carlo", "100",
                                 "--seed", "3", "--plot", dir.path("map.svg"), "--format", "json"});
    INFO(o.output);
    REQUIRE(o.status == 0);
    const json j = json::parse(o.out);
    CHECK(j.at("format").as_string() == "beams-field-design");

    // 1. The range: an independent min and max of the rounded windows over the cell centres.
    const std::vector<std::array<double, 2>> beacons{{-100, -100}, {2100, -100}, {1000, 1100}};
    std::int64_t lo = std::numeric_limits<std::int64_t>::max(), hi = 0;
    for (int row = 0; row < 4; ++row)
      for (int column = 0; column < 8; ++column) {
        const double x = 125 + 250.0 * column, y = 125 + 250.0 * row;
        for (const auto& b : beacons) {
          const double d = std::hypot(b[0] - x, b[1] - y);
          REQUIRE(d < 3000);
          // deg: the first row's window nearer than 500 mm, else the table's one segment
          const double w = d <= 500 ? 15 : 15 + (d - 500) / 2500 * (8 - 15);
          const std::int64_t key = std::llround(w / 0.5 / 0.001);
          lo = std::min(lo, key), hi = std::max(hi, key);
        }
      }
    const rational from(lo, 1000), to(hi, 1000);
    const json& range = j.at("window_range");
    CHECK(parse_rational(range.at("from_ticks").as_string(), "from") == from);
    CHECK(parse_rational(range.at("to_ticks").as_string(), "to") == to);
    CHECK(parse_rational(range.at("identify_from_ticks").as_string(), "identify") == from);

    // 2. The family found (the one --save wrote) is identified from the narrow end under the
    // file's timing model, by the library's own W_id; and it is the family on the beacons.
    const family_file found = parse_family_text(read_text_file(saved, 1 << 20, "saved"), saved);
    REQUIRE(found.beacons.size() == 3);
    const timing_model timing = make_timing_model(rational(1, 8), 0, 0, 1);
    const std::optional<rational> w_id = family_identification_window(found.codes(), timing);
    REQUIRE(w_id);
    CHECK(*w_id <= from);
    std::vector<std::string> on_beacons, in_family;
    for (const json& b : j.at("field").at("beacons").items()) on_beacons.push_back(b.at("bits").as_string());
    for (const family_beacon& b : found.beacons) in_family.push_back(b.bits);
    std::sort(on_beacons.begin(), on_beacons.end());
    std::sort(in_family.begin(), in_family.end());
    CHECK(on_beacons == in_family);

    // 3. The assignment: brute force over the permutations of the found family's codes.
    const field_file f = parse_field_text(field_text, "f.field.json", dir.dir, [](const std::string& p) {
      return parse_family_text(read_text_file(p, 1 << 20, "family"), p);
    });
    const field_file with_found = with_family(f, found, {0, 1, 2});
    const field_grid g = make_field_grid(f.model.shape, 250);
    const brute_assignment brute = brute_force_assignment(with_found.model, g);
    const json& best = j.at("assignment").at("best");
    CHECK(static_cast<std::size_t>(best.at("covered").as_double()) == brute.covered);
    REQUIRE(brute.covered > 0);
    CHECK(rel(best.at("worst_sigma_mm").as_double(), brute.worst) < 1e-6);
    // The map printed is the map under that assignment.
    CHECK(static_cast<std::size_t>(j.at("field").at("summary").at("fix").as_double()) == brute.covered);
    CHECK(rel(j.at("field").at("summary").at("position_sigma_mm").at("worst").as_double(),
              brute.worst) < 1e-6);

    // 4. One command: the map picture and the Monte Carlo of the designed layout are those of
    // `plot field` and `field --monte-carlo` on a field file naming the saved family with the
    // assigned ids (written here from the printed assignment).
    std::string ids;
    for (const json& b : j.at("field").at("beacons").items()) {
      std::size_t id = 0;
      for (const family_beacon& fb : found.beacons)
        if (fb.bits == b.at("bits").as_string()) id = static_cast<std::size_t>(fb.id);
      REQUIRE(id > 0);
      ids += (ids.empty() ? "" : ",") + std::to_string(id);
    }
    std::string designed = field_text;
    designed.replace(designed.find("placeholder.family.json"), 23, "found.family.json");
    std::size_t at = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      at = designed.find("\"id\":", at) + 5;
      const std::size_t end = designed.find('}', at);
      designed.replace(at, end - at, ids.substr(2 * k, 1));
    }
    write_file(dir.path("designed.field.json"), designed);
    const auto field_mc = beams::testing::run_cli({"field", "--field", dir.path("designed.field.json"),
                                                   "--monte-carlo", "100", "--seed", "3",
                                                   "--format", "json"});
    REQUIRE(field_mc.status == 0);
    REQUIRE_FALSE(j.at("field").at("monte_carlo").is_null());
    CHECK(j.at("field").at("monte_carlo").dump() ==
          json::parse(field_mc.out).at("monte_carlo").dump());
    const std::string svg = read_text_file(dir.path("map.svg"), 1 << 24, "map");
    CHECK(svg.find("<svg") != std::string::npos);
    for (const char* name : {"A (id ", "B (id ", "C (id "}) CHECK(svg.find(name) != std::string::npos);
    // Without --field these options are refused, naming them.
    const auto alone = beams::testing::run_cli({"search", "--ncodes", "3", "--plot", dir.path("x.svg")});
    CHECK(alone.status == 2);
    CHECK(alone.err.find("--plot") != std::string::npos);
  }
}

TEST_SUITE("field") {
  TEST_CASE("windows several periods above W_id: exact values, reduced by whole periods, equal "
            "the engine's one-window analysis") {
    // Unit-tick report family (period 12, W_id 11): a range of five periods, so the curves are
    // computed over one period above W_id and longer windows reduced into it.
    const field_model m = small_model(report5, three);
    const field_identification ident(m, rational(5), rational(70));
    for (std::size_t c : {0u, 1u, 2u}) CHECK(ident.curve(c).to < 70);  // reduced: one period
    for (std::size_t c : {0u, 1u, 2u})
      for (std::int64_t key = 5000; key <= 70000; key += 1237) {
        const rational w = window_of_key(m, key);
        const identification_analysis a = analyze_identification(m.family, c, w, m.timing);
        const field_identification::fast_value f = ident.at_key(c, key);
        const field_identification::value v = ident.at(c, w);
        CHECK_MESSAGE(v.p_identify == a.p_identify, "code ", c, " W ", to_string(w));
        CHECK(rel(f.p_identify, to_double(a.p_identify)) < 1e-12);
        if (a.p_identify > 0) {
          REQUIRE(v.variance);
          CHECK_MESSAGE(*v.variance == a.identified.moments.var_error, "code ", c, " W ", to_string(w));
          CHECK(rel(f.variance, to_double(a.identified.moments.var_error)) < 1e-12);
          CHECK(*v.bias == a.identified.moments.mean_error);
        }
      }
  }
}
