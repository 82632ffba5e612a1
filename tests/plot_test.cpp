// Tests for the SVG pictures: well-formed XML, and the drawn shapes read back to the exact results.
#include "beams/plot.hpp"

#include <doctest/doctest.h>
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>

#include "beams/svg.hpp"
#include "cli_runner.hpp"
#include "scratch_dir.hpp"

using namespace beams;

namespace {

// A tiny XML reader: enough to check that tags balance and to look at elements.
struct element {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;
  std::vector<std::unique_ptr<element>> children;
  element* parent = nullptr;

  bool has_class(const std::string& word) const {
    auto it = attributes.find("class");
    if (it == attributes.end()) return false;
    std::istringstream words(it->second);
    for (std::string w; words >> w;)
      if (w == word) return true;
    return false;
  }
  double number(const std::string& key) const { return std::stod(attributes.at(key)); }
};

std::string decode(std::string_view text) {
  std::string out;
  for (std::size_t k = 0; k < text.size(); ++k) {
    if (text[k] != '&') {
      out += text[k];
      continue;
    }
    std::size_t end = text.find(';', k);
    if (end == std::string_view::npos) throw std::runtime_error("unterminated entity");
    std::string_view entity = text.substr(k + 1, end - k - 1);
    if (entity == "amp")
      out += '&';
    else if (entity == "lt")
      out += '<';
    else if (entity == "gt")
      out += '>';
    else if (entity == "quot")
      out += '"';
    else if (entity == "apos")
      out += '\'';
    else
      throw std::runtime_error("unknown entity &" + std::string(entity) + ";");
    k = end;
  }
  return out;
}

/// Parses the document; throws std::runtime_error on unbalanced or malformed markup.
std::unique_ptr<element> parse_xml(const std::string& text) {
  auto holder = std::make_unique<element>();  // a virtual parent of the root
  element* current = holder.get();
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t open = text.find('<', at);
    std::string between =
        text.substr(at, open == std::string::npos ? std::string::npos : open - at);
    if (between.find('>') != std::string::npos) throw std::runtime_error("stray '>' in text");
    if (current != holder.get())
      current->text += decode(between);
    else if (between.find_first_not_of(" \n\r\t") != std::string::npos)
      throw std::runtime_error("text outside root");
    if (open == std::string::npos) break;
    if (text.compare(open, 4, "<!--") == 0) {
      std::size_t end = text.find("-->", open);
      if (end == std::string::npos) throw std::runtime_error("unterminated comment");
      at = end + 3;
      continue;
    }
    if (text.compare(open, 2, "<?") == 0) {
      std::size_t end = text.find("?>", open);
      if (end == std::string::npos) throw std::runtime_error("unterminated declaration");
      at = end + 2;
      continue;
    }
    std::size_t close = open + 1;
    for (char quote = 0; close < text.size(); ++close) {
      if (quote) {
        if (text[close] == quote) quote = 0;
      } else if (text[close] == '"' || text[close] == '\'') {
        quote = text[close];
      } else if (text[close] == '>') {
        break;
      } else if (text[close] == '<') {
        throw std::runtime_error("'<' inside a tag");
      }
    }
    if (close >= text.size()) throw std::runtime_error("unterminated tag");
    std::string tag = text.substr(open + 1, close - open - 1);
    at = close + 1;
    if (tag.starts_with("/")) {
      if (current == holder.get() || tag.substr(1) != current->name)
        throw std::runtime_error("closing </" + tag.substr(1) + "> does not match <" +
                                 current->name + ">");
      current = current->parent;
      continue;
    }
    bool self_closing = tag.ends_with("/");
    if (self_closing) tag.pop_back();
    auto node = std::make_unique<element>();
    std::size_t k = 0;
    while (k < tag.size() && !std::isspace(static_cast<unsigned char>(tag[k])))
      node->name += tag[k++];
    if (node->name.empty()) throw std::runtime_error("empty tag name");
    while (true) {
      while (k < tag.size() && std::isspace(static_cast<unsigned char>(tag[k]))) ++k;
      if (k >= tag.size()) break;
      std::size_t eq = tag.find('=', k);
      if (eq == std::string::npos || eq + 1 >= tag.size() || tag[eq + 1] != '"')
        throw std::runtime_error("bad attribute in <" + node->name + ">");
      std::string key = tag.substr(k, eq - k);
      std::size_t end = tag.find('"', eq + 2);
      if (end == std::string::npos) throw std::runtime_error("unterminated attribute value");
      if (node->attributes.count(key)) throw std::runtime_error("duplicate attribute " + key);
      node->attributes[key] = decode(std::string_view(tag).substr(eq + 2, end - eq - 2));
      k = end + 1;
    }
    if (current == holder.get() && !holder->children.empty()) throw std::runtime_error("two roots");
    node->parent = current;
    element* raw = node.get();
    current->children.push_back(std::move(node));
    if (!self_closing) current = raw;
  }
  if (current != holder.get()) throw std::runtime_error("unclosed <" + current->name + ">");
  if (holder->children.size() != 1) throw std::runtime_error("no root element");
  auto root = std::move(holder->children.front());
  root->parent = nullptr;
  return root;
}

void collect(const element& e, const std::string& name, const std::string& css_class,
             std::vector<const element*>& out) {
  if ((name.empty() || e.name == name) && (css_class.empty() || e.has_class(css_class)))
    out.push_back(&e);
  for (const auto& child : e.children) collect(*child, name, css_class, out);
}

std::vector<const element*> find_all(const element& root, const std::string& name,
                                     const std::string& css_class) {
  std::vector<const element*> out;
  collect(root, name, css_class, out);
  return out;
}

/// The translate(x,y) offsets of a transform attribute.
std::pair<double, double> translation(const element& e) {
  const std::string& t = e.attributes.at("transform");
  double x = 0, y = 0;
  REQUIRE(std::sscanf(t.c_str(), "translate(%lf,%lf)", &x, &y) == 2);
  return {x, y};
}

/// The affine map pixel -> data of one axis, recovered from its tick groups and labels (all
/// of them must agree with the line through the first and the last).
struct axis_map {
  double pixel0, value0, pixel1, value1;
  double data(double pixel) const {
    return value0 + (pixel - pixel0) * (value1 - value0) / (pixel1 - pixel0);
  }
  double pixel(double data) const {
    return pixel0 + (data - value0) * (pixel1 - pixel0) / (value1 - value0);
  }
  double data_per_pixel() const { return std::abs((value1 - value0) / (pixel1 - pixel0)); }
};

axis_map read_axis(const element& root, const std::string& tick_class, bool horizontal) {
  std::vector<std::pair<double, double>> ticks;  // pixel, value
  for (const element* g : find_all(root, "g", tick_class)) {
    auto [x, y] = translation(*g);
    std::vector<const element*> labels = find_all(*g, "text", "");
    REQUIRE(labels.size() == 1);
    ticks.push_back({horizontal ? x : y, std::stod(labels[0]->text)});
  }
  REQUIRE(ticks.size() >= 3);
  axis_map map{ticks.front().first, ticks.front().second, ticks.back().first, ticks.back().second};
  for (auto [pixel, value] : ticks) CHECK(map.pixel(value) == doctest::Approx(pixel).epsilon(1e-4));
  return map;
}

std::vector<std::pair<double, double>> polyline_points(const element& e) {
  std::vector<std::pair<double, double>> points;
  std::istringstream in(e.attributes.at("points"));
  for (std::string pair; in >> pair;) {
    std::size_t comma = pair.find(',');
    points.push_back({std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1))});
  }
  return points;
}

bool any_text_contains(const element& scope, const std::string& needle) {
  for (const element* t : find_all(scope, "text", ""))
    if (t->text.find(needle) != std::string::npos) return true;
  return false;
}

bool text_of_root_contains(const element& root, const std::string& needle) {
  return any_text_contains(root, needle);
}

bool text_of_legend_contains(const element& root, const std::string& needle) {
  for (const element* g : find_all(root, "g", "legend"))
    if (any_text_contains(*g, needle)) return true;
  return false;
}

rational from_double(double value) {
  return rational(value);
}

using run_result = beams::testing::cli_outcome;
using beams::testing::run_cli;

// Coordinates are written with two decimals; a value read back through the axes carries the
// rounding of the point and of the tick positions that define the axis map.
const double pixel_rounding = 0.006;
const double read_back_slack = 2 * pixel_rounding;

/// A text element's box in canvas pixels, estimated independently of the writer: 0.6 em per
/// character (DejaVu Sans digits are 0.64 em, most letters narrower), ascent 0.8 em, descent
/// 0.2 em; rotated by +-90 degrees about its anchor when the element says so. Offsets of
/// enclosing translate() groups and nested <svg x= y=> elements are added.
struct text_box {
  double x0, y0, x1, y1;
  std::string text, where;  // the text, and the class of its nearest classed group
};

std::size_t utf8_characters(const std::string& text) {
  return static_cast<std::size_t>(std::count_if(
      text.begin(), text.end(), [](char ch) { return (static_cast<unsigned char>(ch) & 0xC0) != 0x80; }));
}

void collect_boxes(const element& e, double dx, double dy, const std::string& where,
                   std::vector<text_box>& out) {
  double ox = dx, oy = dy;
  std::string here = where;
  if (e.name == "svg" && e.parent != nullptr) {
    ox += e.attributes.count("x") ? e.number("x") : 0;
    oy += e.attributes.count("y") ? e.number("y") : 0;
  }
  if (e.name == "g") {
    if (e.attributes.count("transform")) {
      auto [tx, ty] = translation(e);
      ox += tx, oy += ty;
    }
    if (e.attributes.count("class")) here = e.attributes.at("class");
  }
  if (e.name == "text") {
    const double size = e.number("font-size");
    const double w = 0.6 * size * static_cast<double>(utf8_characters(e.text));
    const double x = ox + e.number("x"), y = oy + e.number("y");
    const std::string anchor =
        e.attributes.count("text-anchor") ? e.attributes.at("text-anchor") : "start";
    double rotate = 0;
    if (e.attributes.count("transform"))
      REQUIRE(std::sscanf(e.attributes.at("transform").c_str(), "rotate(%lf", &rotate) == 1);
    const double a = anchor == "start" ? 0 : (anchor == "middle" ? -w / 2 : -w);
    text_box b{0, 0, 0, 0, e.text, here};
    auto set = [&b](double x0, double y0, double x1, double y1) {
      b.x0 = x0, b.y0 = y0, b.x1 = x1, b.y1 = y1;
    };
    if (rotate == 0)
      set(x + a, y - 0.8 * size, x + a + w, y + 0.2 * size);
    else if (rotate == -90)  // reads upwards: along -y, glyphs rise to the left
      set(x - 0.8 * size, y - a - w, x + 0.2 * size, y - a);
    else if (rotate == 90)  // reads downwards, glyphs rise to the right
      set(x - 0.2 * size, y + a, x + 0.8 * size, y + a + w);
    else
      FAIL("unexpected rotation " << rotate);
    if (!e.text.empty()) out.push_back(b);
  }
  for (const auto& child : e.children) collect_boxes(*child, ox, oy, here, out);
}

/// Every text inside the canvas (the root's viewBox), and no two label boxes overlapping
/// (data annotations placed by the picture, "annotations", are left out of the overlap test).
void check_readable(const std::string& svg_text) {
  std::unique_ptr<element> root;
  REQUIRE_NOTHROW(root = parse_xml(svg_text));
  double vx = 0, vy = 0, vw = 0, vh = 0;
  REQUIRE(std::sscanf(root->attributes.at("viewBox").c_str(), "%lf %lf %lf %lf", &vx, &vy, &vw,
                      &vh) == 4);
  REQUIRE(root->attributes.count("font-family") == 1);
  for (const element* e : find_all(*root, "", ""))
    if (e != root.get()) CHECK_MESSAGE(e->attributes.count("font-family") == 0, e->name);
  std::vector<text_box> boxes;
  collect_boxes(*root, 0, 0, "", boxes);
  REQUIRE(!boxes.empty());
  for (const text_box& b : boxes) {
    CAPTURE(b.text);
    CHECK(b.x0 >= vx - 0.5);
    CHECK(b.y0 >= vy - 0.5);
    CHECK(b.x1 <= vx + vw + 0.5);
    CHECK(b.y1 <= vy + vh + 0.5);
  }
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      const text_box &a = boxes[i], &b = boxes[j];
      if (a.where == "annotations" || b.where == "annotations") continue;
      const bool overlap = a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
      CHECK_MESSAGE(!overlap, "'" << a.text << "' (" << a.where << ") overlaps '" << b.text
                                  << "' (" << b.where << ")");
    }
}

/// The data shapes of class `css_class` (polyline vertices, line ends, circle centres), in
/// document order, in pixels of the canvas of `scope`.
std::vector<std::pair<double, double>> shape_pixels(const element& scope,
                                                    const std::string& css_class) {
  std::vector<std::pair<double, double>> out;
  for (const element* e : find_all(scope, "", css_class)) {
    if (e->name == "polyline")
      for (auto p : polyline_points(*e)) out.push_back(p);
    else if (e->name == "line")
      out.insert(out.end(),
                 {{e->number("x1"), e->number("y1")}, {e->number("x2"), e->number("y2")}});
    else if (e->name == "circle")
      out.push_back({e->number("cx"), e->number("cy")});
  }
  return out;
}

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The x axis label.
std::string x_axis_label(const element& scope) {
  const std::vector<const element*> labels = find_all(scope, "text", "x-label");
  REQUIRE(labels.size() == 1);
  return labels.front()->text;
}

/// One picture drawn twice, its window given in a unit (`in_unit`) and in ticks (`in_ticks`,
/// the same window): the shapes of `classes` lie on the same pixels, the x axis label names
/// `unit`, and every pixel reads back on the unit's axes as `per_tick` times its value on the
/// ticks' axes (the y axis by per_tick^y_power: 2 for a variance, 1 for a duration, 0 when
/// it is not converted). `panel` picks a nested <svg> (0: the root).
void check_axes_in_unit(const std::string& in_unit, const std::string& in_ticks,
                        const std::string& unit, double per_tick, int y_power,
                        const std::vector<std::string>& classes, std::size_t panel = 0) {
  std::unique_ptr<element> root_u = parse_xml(in_unit), root_t = parse_xml(in_ticks);
  const element& u = *find_all(*root_u, "svg", "").at(panel);
  const element& t = *find_all(*root_t, "svg", "").at(panel);
  CHECK(x_axis_label(u).find("(" + unit + ")") != std::string::npos);
  CHECK(x_axis_label(t).find("(ticks)") != std::string::npos);
  const axis_map xu = read_axis(u, "x-tick", true), xt = read_axis(t, "x-tick", true);
  const axis_map yu = read_axis(u, "y-tick", false), yt = read_axis(t, "y-tick", false);
  const double y_factor = std::pow(per_tick, y_power);
  for (const std::string& css_class : classes) {
    CAPTURE(css_class);
    const auto pu = shape_pixels(u, css_class), pt = shape_pixels(t, css_class);
    REQUIRE(!pu.empty());
    REQUIRE(pu.size() == pt.size());
    for (std::size_t k = 0; k < pu.size(); ++k) {
      CHECK(pu[k].first == doctest::Approx(pt[k].first).epsilon(1e-4));
      CHECK(pu[k].second == doctest::Approx(pt[k].second).epsilon(1e-4));
      const double scale_x = std::abs(xt.data(pt[k].first)) + 1;
      CHECK(std::abs(xu.data(pu[k].first) - per_tick * xt.data(pt[k].first)) <=
            per_tick * (2e-3 * scale_x));
      const double scale_y = std::abs(yt.data(pt[k].second)) + xt.data_per_pixel();
      CHECK(std::abs(yu.data(pu[k].second) - y_factor * yt.data(pt[k].second)) <=
            y_factor * 2e-3 * scale_y);
    }
  }
}
}  // namespace

TEST_SUITE("plot") {
  TEST_CASE("every picture reads: one font, text inside the canvas, no label boxes overlapping") {
    std::vector<std::string> pictures;
    for (const char* command :
         {"plot curve --code paper:4 --t1 1 --t0 1 --from 0 --to 26",
          "plot curve --code paper:2", "plot curve --code 011101110111 --from-us 0 --to-us 2000",
          "plot curve --code paper:3 --turret-rps 10 --from-deg 0.5 --to-deg 3",
          "plot support --code 1101 --t1 1 --t0 2 --window 5/2",
          "plot identify --family paper:1 paper:2 paper:3 --t1 1 --t0 1",
          "plot identify --family 111111111110 011111111111 101111111111"}) {
      CAPTURE(command);
      const run_result r = run_cli(command);
      REQUIRE(r.status == 0);
      check_readable(r.out);
      pictures.push_back(r.out);
    }
    // Degrees and microseconds given: the axes say so.
    CHECK(pictures[2].find("window width W (µs)") != std::string::npos);
    CHECK(pictures[3].find("window width W (deg)") != std::string::npos);
    CHECK(pictures[3].find("(deg²)") != std::string::npos);
  }

  TEST_CASE("every window-width picture draws its axes in the unit the window was given in") {
    // The conversions, computed here: degrees per tick = 360 * tick_us / turret period in us,
    // the period 10^6 / rps us; us per tick = tick_us. BeAMS ticks are 0.1 us.
    const rational tick_us(1, 10);
    const rational deg_per_tick = rational(360) * tick_us / (rational(1000000) / 10);  // 10 rps
    const double deg = to_double(deg_per_tick), us = to_double(tick_us);
    auto ticks = [](const rational& value, const rational& per_tick) {
      return to_string(value / per_tick);
    };
    {  // plot curve, degrees and microseconds
      CAPTURE("curve");
      const std::string unit_run =
          run_cli("plot curve --code paper:3 --turret-rps 10 --from-deg 0.5 --to-deg 3").out;
      const std::string tick_run =
          run_cli("plot curve --code paper:3 --from " + ticks(rational(1, 2), deg_per_tick) +
                  " --to " + ticks(rational(3), deg_per_tick))
              .out;
      check_axes_in_unit(unit_run, tick_run, "deg", deg, 2, {"curve", "bound", "worst"});
      check_axes_in_unit(
          run_cli("plot curve --code 011101110111 --from-us 10 --to-us 2000").out,
          run_cli("plot curve --code 011101110111 --from " + ticks(rational(10), tick_us) +
                  " --to " + ticks(rational(2000), tick_us))
              .out,
          "µs", us, 2, {"curve", "bound"});
    }
    {  // plot support: er and ef are durations, in the window's unit
      CAPTURE("support");
      check_axes_in_unit(
          run_cli("plot support --code paper:2 --turret-rps 10 --window-deg 1.2").out,
          run_cli("plot support --code paper:2 --window " + ticks(rational(6, 5), deg_per_tick))
              .out,
          "deg", deg, 1, {"segment", "atom", "domain"});
      check_axes_in_unit(run_cli("plot support --code paper:2 --window-us 380").out,
                         run_cli("plot support --code paper:2 --window 3800").out, "µs", us, 1,
                         {"segment", "atom", "domain"});
    }
    {  // plot identify: one panel (the root is svg 0), its W axis converted, P_id not
      CAPTURE("identify");
      const std::string unit_run =
          run_cli(
              "plot identify --family paper:1 paper:2 --turret-rps 10 --from-deg 0.9 "
              "--to-deg 1.6")
              .out;
      const std::string tick_run = run_cli("plot identify --family paper:1 paper:2 --from " +
                                           ticks(rational(9, 10), deg_per_tick) + " --to " +
                                           ticks(rational(8, 5), deg_per_tick))
                                       .out;
      for (std::size_t panel : {1, 2})
        check_axes_in_unit(unit_run, tick_run, "deg", deg, 2,
                           {"plain-variance", "identified-variance", "p-identify"}, panel);
    }
    {  // simulate --plot: the sweep's unit
      CAPTURE("simulate");
      beams::testing::scratch_dir scratch;
      const std::string a = scratch.path("us.svg"), b = scratch.path("ticks.svg");
      REQUIRE(run_cli({"simulate", "--code", "paper:2", "--random", "200", "--from-us", "100",
                       "--to-us", "800", "--step-us", "50", "--plot", a})
                  .status == 0);
      REQUIRE(run_cli({"simulate", "--code", "paper:2", "--random", "200", "--from", "1000", "--to",
                       "8000", "--step", "500", "--plot", b})
                  .status == 0);
      check_axes_in_unit(file_text(a), file_text(b), "µs", us, 2, {"curve", "series-0"});
    }
  }

  TEST_CASE("identify: P_id on its own 0..1 axis, sigma^2_id broken where nothing is identified") {
    const run_result r = run_cli("plot identify --family paper:1 paper:2 --t1 1 --t0 1 --from 0 --to 20");
    REQUIRE(r.status == 0);
    std::unique_ptr<element> root = parse_xml(r.out);
    const std::vector<const element*> panels = find_all(*root, "svg", "");
    REQUIRE(panels.size() == 3);  // the root and two panels
    for (std::size_t k = 1; k < panels.size(); ++k) {
      const element& panel = *panels[k];
      CHECK(find_all(panel, "g", "x-axis").size() == 1);
      CHECK(find_all(panel, "g", "y-axis").size() == 1);
      CHECK(find_all(panel, "g", "y2-axis").size() == 1);
      const axis_map x = read_axis(panel, "x-tick", true);
      const axis_map p = read_axis(panel, "y2-tick", false);
      // The right axis runs 0..1 (and a little headroom), P_id drawn on it stays in 0..1.
      const std::vector<const element*> p_lines = find_all(panel, "polyline", "p-identify");
      REQUIRE(p_lines.size() == 1);
      double most = 0;
      for (auto [px, py] : polyline_points(*p_lines[0])) {
        CHECK(p.data(py) >= -0.01);
        CHECK(p.data(py) <= 1.01);
        most = std::max(most, p.data(py));
      }
      CHECK(most == doctest::Approx(1).epsilon(0.01));  // identified from W_id on
      // Below 3 ticks the window shows at most one gap of these codes' runs: some phase is
      // not identified, and where P_id = 0 no sigma^2_id point is drawn.
      std::vector<const element*> blue = find_all(panel, "polyline", "identified-variance");
      REQUIRE(!blue.empty());
      for (const element* line : blue)
        for (auto [px, py] : polyline_points(*line)) CHECK(x.data(px) > 1.0 - 1e-6);
    }
  }

  TEST_CASE("curve --family draws every code in one figure, one legend entry each") {
    char dir[] = "/tmp/beams_plot_XXXXXX";
    REQUIRE(mkdtemp(dir) != nullptr);
    const std::string fam = std::string(dir) + "/f.json";
    REQUIRE(run_cli({"search", "--ncodes", "3", "--save", fam}).status == 0);
    const run_result r = run_cli({"plot", "curve", "--family", fam});
    std::remove(fam.c_str());
    rmdir(dir);
    REQUIRE(r.status == 0);
    check_readable(r.out);
    std::unique_ptr<element> root = parse_xml(r.out);
    CHECK(find_all(*root, "polyline", "curve").size() == 3);
    CHECK(find_all(*root, "g", "x-axis").size() == 1);
    CHECK(find_all(*root, "g", "y-axis").size() == 1);
    CHECK(find_all(*root, "text", "legend-label").size() == 3);
  }

  TEST_CASE("the tiny XML reader rejects what it should, so the other checks mean something") {
    CHECK_NOTHROW(
        parse_xml("<?xml version=\"1.0\"?>\n<a><b x=\"1\"/><c>t &amp; u</c><!-- <x> --></a>\n"));
    CHECK_THROWS(parse_xml("<a><b></a></b>"));
    CHECK_THROWS(parse_xml("<a><b></a>"));
    CHECK_THROWS(parse_xml("<a></a><b></b>"));
    CHECK_THROWS(parse_xml("<a x=1></a>"));
    CHECK_THROWS(parse_xml("<a>x < y</a>"));
    CHECK_THROWS(parse_xml("<a>&nbsp;</a>"));
    CHECK(parse_xml("<a><c>t &amp; u</c></a>")->children[0]->text == "t & u");
  }

  TEST_CASE("svg helpers: escaping, coordinates, nice ticks whose labels read back") {
    CHECK(svg::escape("a<b & \"c\" 'd'>") == "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;");
    CHECK(svg::coordinate(1.0) == "1");
    CHECK(svg::coordinate(-0.001) == "0");
    CHECK(svg::coordinate(2.345) == "2.35");  // 2.345 is just above in binary
    CHECK(svg::coordinate(12.5) == "12.5");
    for (auto [from, to] :
         {std::pair{0.0, 26.0}, {0.0, 0.0311}, {-1.14, 0.14}, {308.0, 4004.0}, {0.0, 2951.5}}) {
      std::vector<double> ticks = svg::nice_ticks(from, to, 8);
      double step = svg::nice_step(from, to, 8);
      REQUIRE(ticks.size() >= 3);
      CHECK(ticks.size() <= 20);
      double mantissa = step / std::pow(10.0, std::floor(std::log10(step)));
      CHECK((std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
             std::abs(mantissa - 5) < 1e-9));
      for (double t : ticks) {
        CHECK(t >= from - 1e-12);
        CHECK(t <= to + 1e-12);
        CHECK(std::stod(svg::tick_label(t, step)) == doctest::Approx(t).epsilon(1e-12));
      }
    }
    svg::fragment f;
    f.open_group("g");
    f.text({1, 2}, "x < y & z", {});
    f.comment("a -- b");
    f.close_group();
    CHECK_NOTHROW(parse_xml(svg::document(10, 10, f)));
  }

  TEST_CASE("curve: well-formed, and the polyline read back through the axes is curve_value") {
    std::vector<std::pair<code, rational>> cases;
    for (int i = 1; i <= 5; ++i) cases.push_back({code::paper(i, 5), rational(26)});
    cases.push_back({code::from_bits("1100101110", 3, 2), rational(40)});
    cases.push_back({code::from_bits("1001", 1, 1), rational(9)});
    for (const auto& [c, to] : cases) {
      CAPTURE(c.label());
      variance_curve curve = compute_curve(c, 0, to);
      std::string text = plot_curve_svg(c, curve);
      std::unique_ptr<element> root;
      REQUIRE_NOTHROW(root = parse_xml(text));
      CHECK(root->name == "svg");
      axis_map x = read_axis(*root, "x-tick", true);
      axis_map y = read_axis(*root, "y-tick", false);
      std::vector<const element*> lines = find_all(*root, "polyline", "curve");
      REQUIRE(lines.size() == 1);
      std::vector<std::pair<double, double>> points = polyline_points(*lines[0]);
      double dw = read_back_slack * x.data_per_pixel(), dv = read_back_slack * y.data_per_pixel();
      // Dense: curved pieces get a vertex at least every 2 pixels.
      for (std::size_t k = 1; k < points.size(); ++k) {
        double w = x.data((points[k - 1].first + points[k].first) / 2);
        const curve_piece& piece =
            *std::find_if(curve.pieces.begin(), curve.pieces.end(),
                          [&](const curve_piece& p) { return w < to_double(p.to); });
        bool flat = piece.numerator[1] == 0 && piece.numerator[2] == 0 && piece.numerator[3] == 0 &&
                    piece.denominator[1] == 0;
        if (!flat) CHECK_MESSAGE(points[k].first - points[k - 1].first <= 2, "W=", w);
        CHECK(points[k].first > points[k - 1].first);
      }
      for (auto [px, py] : points) {
        double w = x.data(px);
        rational exact_w = from_double(w);
        if (exact_w <= 0) exact_w = from_double(dw);
        double v = to_double(curve_value(curve, exact_w));
        // The drawn point is off by at most the rounding of both coordinates.
        double lo = std::max(0.0, w - dw), hi = std::min(to_double(to), w + dw);
        double v_lo = to_double(curve_value(curve, from_double(std::max(lo, dw)))),
               v_hi = to_double(curve_value(curve, from_double(hi)));
        double slack = std::abs(v_hi - v_lo) + dv + 1e-12;
        CHECK_MESSAGE(std::abs(y.data(py) - v) <= slack, "W=", w);
      }
      // Every piece end is a vertex of the polyline (kinks are drawn, not cut).
      for (const curve_piece& p : curve.pieces) {
        double px = x.pixel(to_double(p.to));
        bool found = std::any_of(points.begin(), points.end(), [&](const auto& pt) {
          return std::abs(pt.first - px) <= pixel_rounding;
        });
        CHECK_MESSAGE(found, "piece end W=", to_string(p.to));
      }
      // The bound line and the worst point.
      std::vector<const element*> bound = find_all(*root, "line", "bound");
      REQUIRE(bound.size() == 1);
      CHECK(y.data(bound[0]->number("y1")) ==
            doctest::Approx(to_double(variance_bound(c))).epsilon(1e-3));
      std::vector<const element*> worst = find_all(*root, "circle", "worst");
      REQUIRE(worst.size() == 1);
      CHECK(std::abs(x.data(worst[0]->number("cx")) - curve.worst.where.to_double()) <= dw);
      CHECK(std::abs(y.data(worst[0]->number("cy")) - curve.worst.value.to_double()) <= dv);
    }
  }

  TEST_CASE("curve: a band per run of equal case labels, each piece inside a band of its label") {
    for (int i = 1; i <= 5; ++i) {
      code c = code::paper(i, 5);
      variance_curve curve = compute_curve(c, 0, 26);
      std::unique_ptr<element> root = parse_xml(plot_curve_svg(c, curve));
      axis_map x = read_axis(*root, "x-tick", true);
      std::set<std::string> labels;
      for (const curve_piece& p : curve.pieces) {
        labels.insert(p.case_label);
        double mid = x.pixel(to_double((p.from + p.to) / 2));
        std::vector<const element*> bands = find_all(*root, "rect", "case-" + p.case_label);
        bool inside = std::any_of(bands.begin(), bands.end(), [&](const element* b) {
          return b->number("x") <= mid && mid <= b->number("x") + b->number("width");
        });
        CHECK_MESSAGE(inside, "code ", i, " piece ", to_string(p.from), " case ", p.case_label);
      }
      // Report codes 1-4 show 0, A, B, C, D, E; code 5 has no B or C (report eq. 115).
      std::set<std::string> expected = i == 5 ? std::set<std::string>{"0", "A", "D", "E"}
                                              : std::set<std::string>{"0", "A", "B", "C", "D", "E"};
      CHECK(labels == expected);
      for (const std::string& label : labels) {
        CHECK(!find_all(*root, "rect", "case-" + label).empty());
        CHECK(text_of_legend_contains(*root, label + ":"));
      }
      // Adjacent bands never share a label.
      std::vector<const element*> bands = find_all(*root, "rect", "band");
      std::sort(bands.begin(), bands.end(),
                [](auto* a, auto* b) { return a->number("x") < b->number("x"); });
      for (std::size_t k = 1; k < bands.size(); ++k)
        CHECK(bands[k]->attributes.at("class") != bands[k - 1]->attributes.at("class"));
    }
  }

  TEST_CASE("curve: extra point series are drawn where they belong, with their legend") {
    code c = code::paper(3, 5);
    variance_curve curve = compute_curve(c, 0, 13);
    curve_plot_options options;
    options.series.push_back({"turret lattice", {{1.5, 0.02}, {6, 0.0277}, {12.25, 0.01}}, ""});
    options.series.push_back({"second", {{2, 0.03}}, "#00ff00"});
    std::unique_ptr<element> root = parse_xml(plot_curve_svg(c, curve, options));
    axis_map x = read_axis(*root, "x-tick", true);
    axis_map y = read_axis(*root, "y-tick", false);
    std::vector<const element*> first = find_all(*root, "circle", "series-0");
    REQUIRE(first.size() == 3);
    for (std::size_t k = 0; k < 3; ++k) {
      CHECK(x.data(first[k]->number("cx")) ==
            doctest::Approx(options.series[0].points[k].window).epsilon(1e-3));
      CHECK(y.data(first[k]->number("cy")) ==
            doctest::Approx(options.series[0].points[k].variance).epsilon(1e-3));
    }
    CHECK(find_all(*root, "circle", "series-1").size() == 1);
    CHECK(text_of_legend_contains(*root, "turret lattice"));
  }

  TEST_CASE("support: one dot per atom, one stroke per segment, exact weights printed") {
    struct window_case {
      int paper;
      const char* window;
      const char* label;
    };
    // Report Table 4 (lambda = 1/2) with code 2, and more.
    for (window_case w : {window_case{2, "1/2", "0"},
                          {2, "3/2", "A"},
                          {2, "5/2", "B"},
                          {2, "7/2", "C"},
                          {2, "23/2", "D"},
                          {2, "25/2", "E"},
                          {5, "11/2", "D"},
                          {1, "1/3", "0"}}) {
      code c = code::paper(w.paper, 5);
      window_analysis a = analyze_window(c, parse_rational(w.window, "W"));
      CAPTURE(w.window);
      CHECK(a.case_label == w.label);
      std::unique_ptr<element> root;
      REQUIRE_NOTHROW(root = parse_xml(plot_support_svg(c, a)));
      std::size_t atoms = 0;
      std::multiset<std::string> weights, kinds;
      for (const support_piece& p : a.support) {
        atoms += p.kind == support_kind::atom;
        weights.insert(to_string(p.weight));
        if (p.kind != support_kind::atom) kinds.insert(to_string(p.kind));
      }
      CHECK(find_all(*root, "circle", "atom").size() == atoms);
      std::multiset<std::string> drawn_kinds, drawn_weights;
      for (const element* e : find_all(*root, "line", "segment")) {
        for (const char* kind : {"entering", "leaving", "slanted"})
          if (e->has_class(kind)) drawn_kinds.insert(kind);
      }
      for (const element* e : find_all(*root, "text", "weight")) drawn_weights.insert(e->text);
      CHECK(drawn_kinds == kinds);
      CHECK(drawn_weights == weights);
      CHECK(text_of_root_contains(*root, fmt::format("case {}", w.label)));
    }
  }

  TEST_CASE("support: the atom sits at the origin and level-0 segments on their exact endpoints") {
    code c = code::paper(2, 5);
    window_analysis a = analyze_window(c, rational(23, 2));  // case D: no overlapping parts
    std::unique_ptr<element> root = parse_xml(plot_support_svg(c, a));
    axis_map x = read_axis(*root, "x-tick", true);
    axis_map y = read_axis(*root, "y-tick", false);
    std::vector<const element*> atoms = find_all(*root, "circle", "atom");
    REQUIRE(atoms.size() == 1);
    CHECK(std::abs(x.data(atoms[0]->number("cx"))) < 1e-2);
    CHECK(std::abs(y.data(atoms[0]->number("cy"))) < 1e-2);
    std::vector<const element*> segments = find_all(*root, "line", "segment");
    std::size_t k = 0;
    for (const support_piece& p : a.support) {
      if (p.kind == support_kind::atom) continue;
      REQUIRE(k < segments.size());
      const element& s = *segments[k++];
      CHECK(x.data(s.number("x1")) == doctest::Approx(to_double(p.er_from)).epsilon(1e-2));
      CHECK(y.data(s.number("y1")) == doctest::Approx(to_double(p.ef_from)).epsilon(1e-2));
      CHECK(x.data(s.number("x2")) == doctest::Approx(to_double(p.er_to)).epsilon(1e-2));
      CHECK(y.data(s.number("y2")) == doctest::Approx(to_double(p.ef_to)).epsilon(1e-2));
    }
  }

  TEST_CASE("support: nothing detected still gives a well-formed picture saying so") {
    code c = code::paper(1, 5);
    window_analysis a = analyze_window(c, 0);
    std::string text = plot_support_svg(c, a);
    std::unique_ptr<element> root = parse_xml(text);
    CHECK(find_all(*root, "circle", "atom").empty());
    CHECK(text.find("nothing to draw") != std::string::npos);
  }

  TEST_CASE(
      "the plot subcommand writes what the library draws and refuses bad input with status 2") {
    run_result curve = run_cli("plot curve --code paper:4 --t1 1 --t0 1 --from 0 --to 26");
    REQUIRE(curve.status == 0);
    curve_plot_options options;
    options.code_name = "paper:4";
    CHECK(curve.output ==
          plot_curve_svg(code::paper(4, 5), compute_curve(code::paper(4, 5), 0, 26), options));
    run_result support = run_cli("plot support --code 1101 --t1 1 --t0 2 --window 5/2");
    REQUIRE(support.status == 0);
    support_plot_options look;
    look.code_name = "1101";
    code c = code::from_bits("1101", 1, 2);
    CHECK(support.output == plot_support_svg(c, analyze_window(c, rational(5, 2)), look));
    CHECK(run_cli("plot curve --help").status == 0);
    CHECK(run_cli("plot support --help").output.find("--window") != std::string::npos);
    for (const char* bad : {"plot", "plot histogram", "plot support --code paper:1",
                            "plot support --code paper:1 --window -1", "plot curve --code 2 --to 3",
                            "plot curve --code paper:1 --from 5 --to 3"}) {
      run_result r = run_cli(bad);
      CHECK_MESSAGE(r.status == 2, bad);
      CHECK_MESSAGE(r.output.starts_with("beams-design: error: "), bad, " -> ", r.output);
    }
    run_result unwritable = run_cli("plot curve --code paper:1 --output /nonexistent/dir/x.svg");
    CHECK(unwritable.status == 1);
    CHECK(unwritable.output.find("/nonexistent/dir/x.svg") != std::string::npos);
  }
}
