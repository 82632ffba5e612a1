// The field map as SVG (include/beams/field_plot.hpp): cells as rectangles merged along rows,
// contours by marching squares on log10 sigma.
#include "beams/field_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "beams/svg.hpp"

namespace beams {

namespace {

// Viridis at nine stops (matplotlib's), interpolated linearly.
std::string viridis(double t) {
  static constexpr std::array<std::array<int, 3>, 9> stops{{{68, 1, 84},
                                                            {71, 44, 122},
                                                            {59, 81, 139},
                                                            {44, 113, 142},
                                                            {33, 144, 141},
                                                            {39, 173, 129},
                                                            {92, 200, 99},
                                                            {170, 220, 50},
                                                            {253, 231, 37}}};
  t = std::clamp(t, 0.0, 1.0) * 8;
  const int k = std::min(7, static_cast<int>(t));
  const double f = t - k;
  int c[3];
  for (int i = 0; i < 3; ++i)
    c[i] = static_cast<int>(std::lround(stops[k][i] + f * (stops[k + 1][i] - stops[k][i])));
  return fmt::format("#{:02x}{:02x}{:02x}", c[0], c[1], c[2]);
}

const char* count_colour(int n) {
  static constexpr const char* colours[] = {"#f0f0f0", "#fdd0a2", "#fdae6b", "#c7e9c0", "#74c476",
                                            "#31a354", "#006d2c", "#00441b", "#002910"};
  return colours[std::clamp(n, 0, 8)];
}

struct panel {
  double left, top, scale, min_x, max_y;
  double px(double x) const { return left + (x - min_x) * scale; }
  double py(double y) const { return top + (max_y - y) * scale; }
};

}  // namespace

std::string plot_field_svg(const field_model& m, const field_evaluation& map,
                           const field_plot_options& options) {
  const field_grid& g = map.grid;
  // The drawn extent: the field and the beacons, with a margin.
  double min_x = m.shape.min_x(), max_x = m.shape.max_x(), min_y = m.shape.min_y(),
         max_y = m.shape.max_y();
  for (const field_beacon& b : m.beacons) {
    min_x = std::min(min_x, b.at.x), max_x = std::max(max_x, b.at.x);
    min_y = std::min(min_y, b.at.y), max_y = std::max(max_y, b.at.y);
  }
  const double margin = 0.04 * std::max(max_x - min_x, max_y - min_y);
  min_x -= margin, max_x += margin, min_y -= margin, max_y += margin;
  const double panel_width = 500;
  const double scale = panel_width / (max_x - min_x);
  const double panel_height = (max_y - min_y) * scale;
  const double top = 80, gap = 170;
  panel left{40, top, scale, min_x, max_y}, right{40 + panel_width + gap, top, scale, min_x, max_y};
  const double width = 40 + 2 * panel_width + gap + 150, height = top + panel_height + 120;

  // The colour scale.
  const field_summary& s = map.summary;
  double lo = 1, hi = 10;
  if (s.position_sigma_mm) {
    lo = s.position_sigma_mm->worst;
    for (const field_point_result& r : map.points)
      if (r.fix) lo = std::min(lo, r.position_sigma_mm);
    hi = std::min(s.position_sigma_mm->worst,
                  std::max(s.position_sigma_mm->p95, 1.5 * s.position_sigma_mm->median));
    lo = std::max(lo, 1e-12);
    if (!(hi > lo * 1.0001)) hi = lo * 10;
  }
  const double llo = std::log10(lo), lhi = std::log10(hi);
  auto colour_t = [&](double v) { return (std::log10(std::max(v, 1e-300)) - llo) / (lhi - llo); };

  svg::fragment body;
  svg::text_style title;
  title.size = 18;
  title.bold = true;
  body.text({40, 30}, options.title, title);
  svg::text_style small;
  small.size = 12;
  body.text({40, 52},
            fmt::format("fix on {:.2f}% of the field ({} points, grid {} mm); a collision on {:.2f}%; "
                        "position sigma median {} mm, worst {} mm",
                        100 * s.fix_fraction, s.points, svg::coordinate(g.step_mm),
                        100 * s.collision_fraction,
                        s.position_sigma_mm ? fmt::format("{:.3g}", s.position_sigma_mm->median) : "-",
                        s.position_sigma_mm ? fmt::format("{:.3g}", s.position_sigma_mm->worst) : "-"),
            small);

  // Cells, merged along rows where the colour repeats.
  auto cells = [&](const panel& p, auto colour_of, std::string_view css) {
    body.open_group(css);
    for (std::size_t j = 0; j < g.rows; ++j) {
      std::size_t i = 0;
      while (i < g.columns) {
        const std::string c = colour_of(map.points[j * g.columns + i]);
        std::size_t e = i + 1;
        while (e < g.columns && colour_of(map.points[j * g.columns + e]) == c) ++e;
        if (!c.empty()) {
          const field_point a = g.at(i, j);
          const double x = p.px(a.x - g.step_mm / 2), y = p.py(a.y + g.step_mm / 2);
          svg::style look;
          look.fill = c;
          look.stroke_width = 0;
          body.rect(x, y, static_cast<double>(e - i) * g.step_mm * p.scale + 0.3,
                    g.step_mm * p.scale + 0.3, look);
        }
        i = e;
      }
    }
    body.close_group();
  };
  cells(left,
        [&](const field_point_result& r) -> std::string {
          if (!r.inside) return "";
          if (!r.fix) return "#c8c8c8";
          return viridis(colour_t(r.position_sigma_mm));
        },
        "sigma-cells");
  cells(left,
        [&](const field_point_result& r) -> std::string {
          return r.inside && r.collision ? "url(#collision-hatch)" : "";
        },
        "collision-cells");
  cells(right,
        [&](const field_point_result& r) -> std::string {
          return r.inside ? count_colour(r.identified) : "";
        },
        "count-cells");

  // Contours at the 1-2-5 levels inside the scale, by marching squares on log10 sigma.
  std::vector<double> levels;
  for (int e = static_cast<int>(std::floor(llo)) - 1; e <= static_cast<int>(std::ceil(lhi)); ++e)
    for (double f : {1.0, 2.0, 5.0}) {
      const double v = f * std::pow(10.0, e);
      if (v > lo && v < hi) levels.push_back(v);
    }
  body.open_group("contours");
  auto value = [&](std::size_t i, std::size_t j) {
    const field_point_result& r = map.points[j * g.columns + i];
    return r.fix ? std::log10(std::max(r.position_sigma_mm, 1e-300)) : std::nan("");
  };
  for (double level : levels) {
    const double l = std::log10(level);
    svg::style look;
    look.stroke = "#ffffff";
    look.stroke_width = 0.9;
    look.opacity = 0.85;
    for (std::size_t j = 0; j + 1 < g.rows; ++j)
      for (std::size_t i = 0; i + 1 < g.columns; ++i) {
        const double v[4] = {value(i, j), value(i + 1, j), value(i + 1, j + 1), value(i, j + 1)};
        if (std::isnan(v[0]) || std::isnan(v[1]) || std::isnan(v[2]) || std::isnan(v[3])) continue;
        const field_point c[4] = {g.at(i, j), g.at(i + 1, j), g.at(i + 1, j + 1), g.at(i, j + 1)};
        std::vector<svg::point> crossing;
        for (int k = 0; k < 4; ++k) {
          const int n = (k + 1) % 4;
          if ((v[k] < l) != (v[n] < l)) {
            const double t = (l - v[k]) / (v[n] - v[k]);
            crossing.push_back({left.px(c[k].x + t * (c[n].x - c[k].x)),
                                left.py(c[k].y + t * (c[n].y - c[k].y))});
          }
        }
        if (crossing.size() == 2) body.line(crossing[0], crossing[1], look);
        if (crossing.size() == 4) {
          body.line(crossing[0], crossing[1], look);
          body.line(crossing[2], crossing[3], look);
        }
      }
  }
  body.close_group();

  // The field outline and the beacons on both panels.
  for (const panel* p : {&left, &right}) {
    std::vector<svg::point> outline;
    for (const field_point& c : m.shape.corners()) outline.push_back({p->px(c.x), p->py(c.y)});
    outline.push_back(outline.front());
    svg::style edge;
    edge.stroke = "#222222";
    edge.stroke_width = 1.5;
    edge.css_class = "field-outline";
    body.polyline(outline, edge);
    for (std::size_t b = 0; b < m.beacons.size(); ++b) {
      svg::style mark;
      mark.fill = "#d62728";
      mark.stroke = "#000000";
      mark.css_class = "beacon";
      const svg::point at{p->px(m.beacons[b].at.x), p->py(m.beacons[b].at.y)};
      body.circle(at, 6, mark);
      svg::text_style label;
      label.size = 12;
      label.bold = true;
      label.anchor = "middle";
      const std::string text =
          b < options.beacon_labels.size() ? options.beacon_labels[b] : m.beacons[b].name;
      body.text({at.x, at.y - 10}, text, label);
    }
  }
  svg::text_style heading;
  heading.size = 14;
  heading.bold = true;
  body.text({left.left, top - 8}, "position sigma (mm), log scale; grey: no fix; hatched: collision",
            heading);
  body.text({right.left, top - 8}, "beacons identified (P_id >= minimum), collisions not removed",
            heading);

  // Colour bar.
  const double bar_x = left.left + panel_width + 20, bar_w = 18;
  for (int k = 0; k < 100; ++k) {
    svg::style look;
    look.fill = viridis((k + 0.5) / 100);
    look.stroke_width = 0;
    body.rect(bar_x, top + panel_height * (1 - (k + 1) / 100.0), bar_w, panel_height / 100 + 0.5,
              look);
  }
  svg::text_style tick;
  tick.size = 11;
  std::vector<double> marks = levels;
  marks.insert(marks.begin(), lo);
  marks.push_back(hi);
  for (std::size_t k = 0; k < marks.size(); ++k) {
    const double y = top + panel_height * (1 - colour_t(marks[k]));
    svg::style line;
    line.stroke = "#222222";
    body.line({bar_x + bar_w, y}, {bar_x + bar_w + 4, y}, line);
    const bool top_mark = k + 1 == marks.size() && s.position_sigma_mm && hi < s.position_sigma_mm->worst;
    body.text({bar_x + bar_w + 6, y + 4}, fmt::format("{}{:.3g}", top_mark ? ">= " : "", marks[k]), tick);
  }
  // Count legend.
  const double legend_x = right.left + panel_width + 20;
  for (int n = 0; n <= static_cast<int>(m.beacons.size()); ++n) {
    svg::style look;
    look.fill = count_colour(n);
    look.stroke = "#888888";
    body.rect(legend_x, top + 22 * n, 16, 16, look);
    body.text({legend_x + 22, top + 22 * n + 12}, fmt::format("{}", n), tick);
  }
  body.text({40, top + panel_height + 30},
            "Geometry is floating point (distances, bearings, W(d), Sigma); P_id and sigma_id^2 are "
            "exact at each window rounded to the window resolution.",
            small);
  body.text({40, top + panel_height + 48},
            fmt::format("White contours at {} mm.", [&] {
              std::string t;
              for (double v : levels) t += (t.empty() ? "" : ", ") + fmt::format("{:.3g}", v);
              return t.empty() ? std::string("(none in range)") : t;
            }()),
            small);
  const std::string defs =
      "<pattern id=\"collision-hatch\" width=\"6\" height=\"6\" patternUnits=\"userSpaceOnUse\" "
      "patternTransform=\"rotate(45)\"><line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"6\" stroke=\"#d62728\" "
      "stroke-width=\"2\"/></pattern>\n";
  return svg::document(width, height, body, defs);
}

}  // namespace beams
