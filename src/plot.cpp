// The variance curve and the joint support drawn as SVG (report Figures 14-18, Tables 2/4).
//
// Both pictures are built on the chart of svg.hpp. The curve is sampled from the exact
// pieces: every piece end is a sample, and curved pieces get about one sample per pixel and
// a half, so the polyline is the exact curve to drawing precision (values are exact
// rationals rounded once, to pixels). The support shows each part of the mixture returned
// by analyze_window() with its exact weight printed beside it.
#include "beams/plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "beams/error.hpp"
#include "beams/svg.hpp"

// Styles are written with designated initializers that leave the other members at their
// defaults on purpose.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace beams {

namespace {

struct case_look {
  const char* label;
  const char* fill;
  const char* meaning;
};

// Light fills, one per case of the report's Table 2, and the generic labels.
constexpr case_look case_looks[] = {
    {"0", "#e3e3e3", "not every window sees the code"},
    {"A", "#d5ecd0", "never both ends in gaps: = bound"},
    {"B", "#fbdcb8", "both in gaps: two gaps, early end"},
    {"C", "#f6cfe0", "both in gaps: two gaps, late end"},
    {"D", "#cfe0f6", "both in gaps: one gap, early end"},
    {"E", "#ded3f2", "both in gaps: one gap, late end"},
    {"mixed", "#f3efc4", "several shapes at once"},
    {"none", "#ffffff", "nothing detected"},
};

const case_look& look_of(const std::string& label) {
  for (const case_look& l : case_looks)
    if (label == l.label) return l;
  return case_looks[6];
}

constexpr const char* palette[] = {"#1f77b4", "#ff7f0e", "#2ca02c",
                                   "#9467bd", "#8c564b", "#e377c2"};

std::string approx(double value) {
  return fmt::format("{:.4g}", value);
}

/// "5/2 ≈ 2.5" for a short fraction, "3" for an integer, "2662.1 (rounded)" for a long one
/// (a picture is read, not copied: the exact value is in the JSON of curve and analyze).
std::string exact_and_approx(const rational& value) {
  if (denominator(value) == 1) return to_string(value);
  const std::string exact = to_string(value);
  if (exact.size() > 11) return fmt::format("{:.6g} (rounded)", to_double(value));
  return fmt::format("{} ≈ {}", exact, approx(to_double(value)));
}

std::string exact_and_approx(const exact_real& value) {
  if (value.is_rational()) return exact_and_approx(value.rational_part());
  return fmt::format("{} ≈ {}", value.to_string(), approx(value.to_double()));
}

std::string name_of(const code& c, const std::string& code_name) {
  if (code_name.empty() || code_name == c.label() || code_name == c.bits()) return c.label();
  return fmt::format("{} = {}", code_name, c.label());
}

bool is_constant(const curve_piece& p) {
  return p.numerator[1] == 0 && p.numerator[2] == 0 && p.numerator[3] == 0 && p.denominator[1] == 0;
}

/// The curve's sample windows: every piece end and interior points about 1.5 px apart on
/// curved pieces; W = 0 (which detects nothing) is left out.
std::vector<rational> sample_windows(const variance_curve& curve, const svg::linear_scale& x) {
  std::vector<rational> windows;
  for (std::size_t k = 0; k < curve.pieces.size(); ++k) {
    const curve_piece& p = curve.pieces[k];
    double pixels = std::abs(x(to_double(p.to)) - x(to_double(p.from)));
    long steps = is_constant(p) ? 1 : std::max(2L, static_cast<long>(std::ceil(pixels / 1.5)));
    for (long s = (k == 0 ? 0 : 1); s <= steps; ++s) {
      rational w = p.from + (p.to - p.from) * rational(s, steps);
      if (w > 0) windows.push_back(w);
    }
  }
  return windows;
}

}  // namespace

plot_units plot_units_in(unit u, const unit_system& units) {
  plot_units out;
  if (u == unit::us) {
    out.window = "µs";
    out.variance = "µs²";
    out.window_per_tick = to_double(units.tick_us());
  } else if (u == unit::deg) {
    out.window = "deg";
    out.variance = "deg²";
    out.window_per_tick = to_double(units.degrees_per_tick("an axis in degrees"));
  }
  return out;
}

std::string plot_curve_svg(const code& c, const variance_curve& curve,
                           const curve_plot_options& options) {
  const double kx = options.units.window_per_tick, ky = options.units.variance_per_tick2();
  double x_from = to_double(curve.from), x_to = to_double(curve.to);
  if (x_to <= x_from) x_from = std::max(0.0, x_from - 0.5), x_to = x_from + 1;
  const int x_ticks = std::clamp(static_cast<int>((x_to - x_from)), 6, 14);
  x_from *= kx, x_to *= kx;
  const rational bound = variance_bound(c);

  svg::chart::layout frame;
  frame.width = options.width;
  frame.height = options.height;
  // Sample on a provisional scale to find the height of the curve, then build the chart.
  svg::linear_scale provisional{x_from / kx, x_to / kx, frame.margin_left,
                                frame.width - frame.margin_right};
  std::vector<rational> windows = sample_windows(curve, provisional);
  std::vector<svg::point> samples;
  samples.reserve(windows.size());
  double y_max = to_double(bound) * ky;
  for (const rational& w : windows) {
    double v = to_double(curve_value(curve, w)) * ky;
    samples.push_back({to_double(w) * kx, v});
    y_max = std::max(y_max, v);
  }
  for (const point_series& s : options.series)
    for (const point_series::point& p : s.points)
      if (std::isfinite(p.variance)) y_max = std::max(y_max, p.variance * ky);
  double y_to = y_max > 0 ? y_max * 1.12 : 1.0;

  svg::chart chart(frame, x_from, x_to, 0, y_to);
  chart.set_tick_targets(x_ticks, 6);
  std::string title = options.title.empty() ? fmt::format("σ²(W) of the angle error, code {}",
                                                          name_of(c, options.code_name))
                                            : options.title;
  chart.set_title(title,
                  fmt::format("exact piecewise curve ({} pieces), W from {:.6g} to {:.6g} {}; "
                              "shaded: the case of the joint (er, ef) support (report Table 2)",
                              curve.pieces.size(), x_from, x_to, options.units.window));
  chart.set_axis_labels(fmt::format("window width W ({})", options.units.window),
                        fmt::format("σ² of e = (er + ef)/2  ({})", options.units.variance));

  // Case bands: adjacent pieces with one label form one band.
  std::vector<std::string> labels_seen;
  for (std::size_t k = 0; k < curve.pieces.size();) {
    std::size_t end = k;
    while (end + 1 < curve.pieces.size() &&
           curve.pieces[end + 1].case_label == curve.pieces[k].case_label)
      ++end;
    const std::string& label = curve.pieces[k].case_label;
    const case_look& look = look_of(label);
    chart.add_band(to_double(curve.pieces[k].from) * kx, to_double(curve.pieces[end].to) * kx,
                   label,
                   {.fill = look.fill, .css_class = fmt::format("band case-{}", label)});
    if (std::find(labels_seen.begin(), labels_seen.end(), label) == labels_seen.end())
      labels_seen.push_back(label);
    k = end + 1;
  }

  chart.add_line({x_from, to_double(bound) * ky}, {x_to, to_double(bound) * ky},
                 {.stroke = "#c0392b", .stroke_width = 1.6, .dash = "7 5", .css_class = "bound"});
  chart.add_polyline(samples, {.stroke = "#1a1a1a", .stroke_width = 2, .css_class = "curve"});

  for (std::size_t s = 0; s < options.series.size(); ++s) {
    const point_series& series = options.series[s];
    std::string colour = series.colour.empty() ? palette[s % std::size(palette)] : series.colour;
    std::vector<svg::point> points;
    for (const point_series::point& p : series.points)
      if (std::isfinite(p.window) && std::isfinite(p.variance))
        points.push_back({p.window * kx, p.variance * ky});
    chart.add_markers(points, 3,
                      {.stroke = colour,
                       .fill = "#ffffff",
                       .stroke_width = 1.3,
                       .css_class = fmt::format("series series-{}", s)});
    chart.add_legend({svg::legend_entry::sample::marker,
                      {.stroke = colour, .fill = "#ffffff", .stroke_width = 1.3},
                      series.label});
  }

  const curve_extreme& worst = curve.worst;
  double worst_w = worst.exact ? worst.where.to_double() : worst.where_approx;
  double worst_v = worst.exact ? worst.value.to_double() : worst.approx;
  bool has_worst = !curve.pieces.empty() && std::isfinite(worst_v);
  if (has_worst) {
    svg::point at{worst_w * kx, worst_v * ky};
    chart.add_markers(std::span(&at, 1), 5.5,
                      {.stroke = "#c0392b",
                       .fill = "#c0392b",
                       .stroke_width = 1,
                       .opacity = 0.9,
                       .css_class = "worst"});
    const std::string text = fmt::format("worst {}", approx(worst_v * ky));
    // Right of the point, or left of it when it would cross the frame.
    const bool left = chart.x()(at.x) + 8 + svg::text_width(text, 11.5) > chart.right();
    chart.add_label(at, left ? -8 : 8, -8, text,
                    {.size = 11.5,
                     .anchor = left ? "end" : "start",
                     .fill = "#c0392b",
                     .css_class = "worst-label"});
  }

  chart.add_legend(
      {svg::legend_entry::sample::line, {.stroke = "#1a1a1a", .stroke_width = 2}, "σ²(W), exact"});
  chart.add_legend({svg::legend_entry::sample::line,
                    {.stroke = "#c0392b", .stroke_width = 1.6, .dash = "7 5"},
                    "bound Σg³/(6P)"});
  if (has_worst)
    chart.add_legend({svg::legend_entry::sample::marker,
                      {.stroke = "#c0392b", .fill = "#c0392b"},
                      "worst case on the range"});
  for (const case_look& look : case_looks)
    if (std::find(labels_seen.begin(), labels_seen.end(), look.label) != labels_seen.end())
      chart.add_legend({svg::legend_entry::sample::swatch,
                        {.stroke = "#999999", .fill = look.fill, .stroke_width = 0.5},
                        fmt::format("{}: {}", look.label, look.meaning)});

  if (std::any_of(labels_seen.begin(), labels_seen.end(), [](const std::string& l) {
        return l == "B" || l == "C" || l == "D" || l == "E";
      })) {
    chart.add_note("B-E: a window can start and end in gaps:");
    chart.add_note("two different gaps (B, C) or one gap and");
    chart.add_note("its copy a period later (D, E); its end");
    chart.add_note("falls before (early) or at/after (late)");
    chart.add_note("the point matching its start");
    chart.add_note("");
  }
  chart.add_note(
      fmt::format("period P = {} ticks, longest gap G = {}", c.period(), c.longest_gap()));
  chart.add_note(fmt::format("bound = {} ticks²", exact_and_approx(bound)));
  if (has_worst) {
    chart.add_note(worst.exact ? fmt::format("worst = {} ticks²", exact_and_approx(worst.value))
                               : fmt::format("worst ≈ {:.6g} (root of a cubic)", worst.approx));
    chart.add_note(worst.exact ? fmt::format("   at W = {} ticks", exact_and_approx(worst.where))
                               : fmt::format("   at W ≈ {:.6g} ticks", worst.where_approx));
    if (!options.units.in_ticks())  // the same point in the axes' unit
      chart.add_note(fmt::format("   = {} {} at W = {} {}", approx(worst_v * ky),
                                 options.units.variance, approx(worst_w * kx),
                                 options.units.window));
  }
  if (!curve.pieces.empty())
    chart.add_note(curve.mean.exact
                       ? fmt::format("mean on range = {} ticks²",
                                     exact_and_approx(curve.mean.value))
                       : fmt::format("mean on range ≈ {:.4g} (float:", curve.mean.approx));
  if (!curve.pieces.empty() && !curve.mean.exact) chart.add_note("   a logarithm below G)");
  return chart.render();
}

std::string plot_family_curves_svg(const std::vector<family_curve>& codes,
                                   const curve_plot_options& options) {
  if (codes.empty()) throw input_error("plot curve: no code to draw");
  const double kx = options.units.window_per_tick, ky = options.units.variance_per_tick2();
  double from = to_double(codes.front().curve.from), to = to_double(codes.front().curve.to);
  for (const family_curve& f : codes)
    from = std::min(from, to_double(f.curve.from)), to = std::max(to, to_double(f.curve.to));
  if (to <= from) from = std::max(0.0, from - 0.5), to = from + 1;
  svg::chart::layout frame;
  frame.width = options.width;
  frame.height = options.height;
  svg::linear_scale provisional{from, to, frame.margin_left, frame.width - frame.margin_right};
  std::vector<std::vector<svg::point>> lines;
  double y_max = 0;
  for (const family_curve& f : codes) {
    std::vector<svg::point> samples;
    for (const rational& w : sample_windows(f.curve, provisional)) {
      const double v = to_double(curve_value(f.curve, w)) * ky;
      samples.push_back({to_double(w) * kx, v});
      y_max = std::max(y_max, v);
    }
    lines.push_back(std::move(samples));
  }
  svg::chart chart(frame, from * kx, to * kx, 0, y_max > 0 ? y_max * 1.12 : 1.0);
  chart.set_tick_targets(std::clamp(static_cast<int>(to - from), 6, 14), 6);
  chart.set_title(options.title.empty()
                      ? fmt::format("σ²(W) of the angle error, family {} ({} codes)",
                                    options.code_name.empty() ? "" : options.code_name,
                                    codes.size())
                      : options.title,
                  fmt::format("exact piecewise curves, W from {:.6g} to {:.6g} {}; the family's "
                              "worst is the highest of the marked points",
                              from * kx, to * kx, options.units.window));
  chart.set_axis_labels(fmt::format("window width W ({})", options.units.window),
                        fmt::format("σ² of e = (er + ef)/2  ({})", options.units.variance));
  for (std::size_t k = 0; k < codes.size(); ++k) {
    const std::string colour = palette[k % std::size(palette)];
    const std::string dash = k < std::size(palette) ? "" : "6 3";
    chart.add_polyline(lines[k], {.stroke = colour,
                                  .stroke_width = 2,
                                  .dash = dash,
                                  .css_class = fmt::format("curve code-{}", k + 1)});
    const curve_extreme& worst = codes[k].curve.worst;
    const double w = worst.exact ? worst.where.to_double() : worst.where_approx;
    const double v = worst.exact ? worst.value.to_double() : worst.approx;
    if (!codes[k].curve.pieces.empty() && std::isfinite(v)) {
      svg::point at{w * kx, v * ky};
      chart.add_markers(std::span(&at, 1), 4.5,
                        {.stroke = colour, .fill = colour, .css_class = "worst"});
    }
    chart.add_legend({svg::legend_entry::sample::line,
                      {.stroke = colour, .stroke_width = 2, .dash = dash},
                      codes[k].name});
  }
  chart.add_note("Dots: each code's worst on the range.");
  return chart.render();
}

namespace {

struct support_look {
  const char* colour;
  const char* legend;
};

support_look look_of(support_kind kind) {
  switch (kind) {
    case support_kind::atom:
      return {"#111111", "atom (0, 0): no error"};
    case support_kind::entering:
      return {"#d95f02", "entering only: er ≠ 0, ef = 0"};
    case support_kind::leaving:
      return {"#1b9e77", "leaving only: ef ≠ 0, er = 0"};
    case support_kind::slanted:
      return {"#7570b3", "both: er − ef constant"};
  }
  return {"#000000", ""};
}

/// Where a segment lies: the line it is on and its extent along that line.
struct placement {
  support_kind kind;
  rational line;    // er - ef for slanted parts; 0 for axis parts
  rational lo, hi;  // extent in er (entering, slanted) or ef (leaving)
};

placement place(const support_piece& p) {
  placement out{p.kind, 0, 0, 0};
  if (p.kind == support_kind::leaving) {
    out.lo = std::min(p.ef_from, p.ef_to);
    out.hi = std::max(p.ef_from, p.ef_to);
  } else {
    out.lo = std::min(p.er_from, p.er_to);
    out.hi = std::max(p.er_from, p.er_to);
  }
  if (p.kind == support_kind::slanted) out.line = p.er_from - p.ef_from;
  return out;
}

}  // namespace

std::string plot_support_svg(const code& c, const window_analysis& analysis,
                             const support_plot_options& options) {
  // Everything is placed in ticks and drawn in options.units: per_tick converts a duration.
  const plot_units& units = options.units;
  const double per_tick = units.window_per_tick;
  const double gap = (c.longest_gap() > 0 ? static_cast<double>(c.longest_gap()) : 1.0) * per_tick;
  const double pad = 0.14 * gap;
  svg::chart::layout frame;
  frame.margin_left = 80;
  frame.margin_right = 290;
  frame.margin_top = 78;
  frame.margin_bottom = 64;
  frame.width = options.size + frame.margin_left + frame.margin_right;
  frame.height = options.size + frame.margin_top + frame.margin_bottom;
  svg::chart chart(frame, -pad, gap + pad, -gap - pad, pad);
  chart.set_tick_targets(6, 6);
  chart.set_axis_labels(fmt::format("entering error er ({})", units.window),
                        fmt::format("leaving error ef ({})", units.window));

  // In ticks the exact values; in us or deg their decimals (the exact ones are in ticks, in
  // analyze's JSON).
  auto duration = [&](const rational& value) {
    return units.in_ticks()
               ? fmt::format("{} ticks", exact_and_approx(value))
               : fmt::format("{} {}", approx(to_double(value) * per_tick), units.window);
  };
  auto variance = [&](const exact_real& ticks2) {
    return units.in_ticks() ? exact_and_approx(ticks2)
                            : fmt::format("{} {}", approx(ticks2.to_double() * per_tick * per_tick),
                                          units.variance);
  };
  std::string window_text = duration(analysis.window);
  std::string title =
      options.title.empty()
          ? fmt::format("Joint support of (er, ef): code {}, W = {}", name_of(c, options.code_name),
                        units.in_ticks() ? to_string(analysis.window) + " ticks" : window_text)
          : options.title;
  std::string subtitle =
      analysis.detected()
          ? fmt::format("case {};  P(detect) = {};  σ² = {};  bound {}", analysis.case_label,
                        exact_and_approx(analysis.p_detect), variance(analysis.moments.var_error),
                        variance(exact_real(analysis.bound)))
          : fmt::format("W = {}: no window of this width sees the beacon, nothing to draw",
                        window_text);
  chart.set_title(title, subtitle);

  const svg::linear_scale& x = chart.x();
  const svg::linear_scale& y = chart.y();
  svg::fragment& ink = chart.overlay();

  // Context: the axes through the origin, the square |er|, |ef| <= G, the line e = 0.
  chart.add_line({-pad, 0}, {gap + pad, 0}, {.stroke = "#888888", .stroke_width = 0.8});
  chart.add_line({0, -gap - pad}, {0, pad}, {.stroke = "#888888", .stroke_width = 0.8});
  chart.add_polyline(
      std::vector<svg::point>{{0, 0}, {gap, 0}, {gap, -gap}, {0, -gap}, {0, 0}},
      {.stroke = "#9a9a9a", .stroke_width = 1, .dash = "5 4", .css_class = "domain"});
  chart.add_line(
      {0, 0}, {gap, -gap},
      {.stroke = "#b5b5b5", .stroke_width = 1, .dash = "2 4", .css_class = "zero-error"});
  chart.add_label({gap, -gap}, -4, 16, "e = 0", {.size = 11, .anchor = "end", .fill = "#888888"});

  // Segments: width and opacity by density relative to the densest one in this picture.
  double max_density = 0;
  for (const support_piece& p : analysis.support) {
    if (p.kind == support_kind::atom) continue;
    placement where = place(p);
    if (where.hi > where.lo)
      max_density = std::max(max_density, to_double(p.weight / (where.hi - where.lo)));
  }
  // Overlapping parts on one line get parallel levels; labels go outside the outermost one.
  const double level_spacing = 11;
  std::vector<placement> places;
  std::vector<int> levels;
  for (const support_piece& p : analysis.support) {
    placement where = place(p);
    int level = 0;
    if (p.kind != support_kind::atom) {
      for (bool clash = true; clash;) {
        clash = false;
        for (std::size_t k = 0; k < places.size(); ++k)
          if (levels[k] == level && places[k].kind == where.kind && places[k].line == where.line &&
              places[k].lo < where.hi && where.lo < places[k].hi) {
            clash = true;
            ++level;
            break;
          }
      }
    }
    places.push_back(where);
    levels.push_back(level);
  }
  for (std::size_t i = 0; i < analysis.support.size(); ++i) {
    const support_piece& p = analysis.support[i];
    if (p.kind == support_kind::atom) continue;
    const placement& where = places[i];
    int outer = 0;  // the highest level among parts on this line that overlap this one
    for (std::size_t k = 0; k < places.size(); ++k)
      if (places[k].kind == where.kind && places[k].line == where.line && places[k].lo < where.hi &&
          where.lo < places[k].hi)
        outer = std::max(outer, levels[k]);
    double relative = where.hi > where.lo && max_density > 0
                          ? to_double(p.weight / (where.hi - where.lo)) / max_density
                          : 1.0;
    // Offset direction in pixels: entering parts stack upwards, leaving parts leftwards,
    // slanted parts down and to the right (away from the origin corner).
    double ux = 0, uy = 0;
    switch (p.kind) {
      case support_kind::entering:
        uy = -1;
        break;
      case support_kind::leaving:
        ux = -1;
        break;
      default:
        ux = uy = std::sqrt(0.5);
    }
    double offset = levels[i] * level_spacing;
    svg::point a{x(to_double(p.er_from) * per_tick) + ux * offset,
                 y(to_double(p.ef_from) * per_tick) + uy * offset};
    svg::point b{x(to_double(p.er_to) * per_tick) + ux * offset, y(to_double(p.ef_to) * per_tick) + uy * offset};
    support_look look = look_of(p.kind);
    ink.line(a, b,
             {.stroke = look.colour,
              .stroke_width = 2 + 6 * relative,
              .opacity = 0.45 + 0.55 * relative,
              .css_class = fmt::format("segment {}", to_string(p.kind))});
    // End ticks across the stroke show where adjacent parts on one line meet.
    double reach = (2 + 6 * relative) / 2 + 3;
    for (svg::point end : {a, b})
      ink.line({end.x - ux * reach, end.y - uy * reach}, {end.x + ux * reach, end.y + uy * reach},
               {.stroke = "#333333", .stroke_width = 1.2, .css_class = "segment-end"});
    svg::point mid{(a.x + b.x) / 2 - ux * offset, (a.y + b.y) / 2 - uy * offset};
    double away = outer * level_spacing + 11;
    svg::text_style text{.size = 12, .fill = look.colour, .bold = true, .css_class = "weight"};
    if (p.kind == support_kind::entering) {
      text.anchor = "middle";
      ink.text({mid.x, mid.y - away - 1}, to_string(p.weight), text);
    } else if (p.kind == support_kind::leaving) {
      text.anchor = "end";
      ink.text({mid.x - away, mid.y + 4}, to_string(p.weight), text);
    } else {
      ink.text({mid.x + away * 0.75 + 3, mid.y + away * 0.75 + 9}, to_string(p.weight), text);
    }
  }
  for (const support_piece& p : analysis.support) {
    if (p.kind != support_kind::atom) continue;
    svg::point at{x(to_double(p.er_from) * per_tick), y(to_double(p.ef_from) * per_tick)};
    double radius = 3 + 14 * std::sqrt(to_double(p.weight));
    ink.circle(at, radius,
               {.stroke = "#ffffff",
                .fill = "#111111",
                .stroke_width = 1,
                .opacity = 0.9,
                .css_class = "atom"});
    ink.text({at.x - radius - 4, at.y - radius + 2}, to_string(p.weight),
             {.size = 12, .anchor = "end", .fill = "#111111", .bold = true, .css_class = "weight"});
  }

  for (support_kind kind :
       {support_kind::atom, support_kind::entering, support_kind::leaving, support_kind::slanted}) {
    support_look look = look_of(kind);
    if (kind == support_kind::atom)
      chart.add_legend({svg::legend_entry::sample::marker, {.fill = look.colour}, look.legend});
    else
      chart.add_legend({svg::legend_entry::sample::line,
                        {.stroke = look.colour, .stroke_width = 5},
                        look.legend});
  }
  chart.add_legend({svg::legend_entry::sample::line,
                    {.stroke = "#9a9a9a", .dash = "5 4"},
                    fmt::format("|er|, |ef| ≤ longest gap {}",
                                units.in_ticks() ? std::to_string(c.longest_gap())
                                                 : duration(rational(c.longest_gap())))});
  chart.add_legend({svg::legend_entry::sample::line,
                    {.stroke = "#b5b5b5", .dash = "2 4"},
                    "e = (er + ef)/2 = 0: errors cancel"});
  chart.add_note("numbers: exact probability of each part");
  chart.add_note("dot area grows with the atom's probability;");
  chart.add_note("stroke width and darkness with probability");
  chart.add_note(
      fmt::format("per {} (uniform along each segment)", units.in_ticks() ? "tick" : units.window));
  chart.add_note("parallel strokes: separate parts of the");
  chart.add_note("mixture on one line (report cases B, C)");
  if (!analysis.support.empty()) chart.add_note(fmt::format("{} parts", analysis.support.size()));
  return chart.render();
}

}  // namespace beams
