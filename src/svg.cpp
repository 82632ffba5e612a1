// A small SVG writer: shapes, text, and charts with axes, ticks, bands and a legend.
//
// Everything is written as text by hand (no plotting dependency). A chart keeps its layers
// (bands, grid, data, annotations, legend) as separate fragments and assembles them in
// painting order when rendered; data shapes go through the axis scales and are clipped to
// the plot area with a clipPath.
#include "beams/svg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cmath>

// Styles are written with designated initializers that leave the other members at their
// defaults on purpose.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace beams::svg {

std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char ch : text) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

std::string coordinate(double value) {
  if (!std::isfinite(value)) return "0";
  std::string text = fmt::format("{:.2f}", value);
  while (text.back() == '0') text.pop_back();
  if (text.back() == '.') text.pop_back();
  if (text == "-0") text = "0";
  return text;
}

namespace {

/// Characters of UTF-8 text (continuation bytes not counted).
std::size_t characters(std::string_view text) {
  return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char ch) {
    return (static_cast<unsigned char>(ch) & 0xC0) != 0x80;
  }));
}

/// The tick target, at most `target`, whose labels fit between their ticks on an axis of
/// `pixels` (horizontal: the widest label plus a gap; vertical: a line height plus a gap).
int fitting_target(double from, double to, int target, double pixels, bool horizontal,
                   double size) {
  for (; target > 2; --target) {
    const std::vector<double> ticks = nice_ticks(from, to, target);
    if (ticks.size() < 2) return target;
    const double step = nice_step(from, to, target);
    const double spacing = pixels * step / (to - from);
    double need = 1.25 * size;
    if (horizontal) {
      need = 0;
      for (double v : ticks) need = std::max(need, text_width(tick_label(v, step), size));
      need += 8;
    }
    if (spacing >= need) return target;
  }
  return 2;
}

std::string paint(const std::string& colour) {
  return colour.empty() ? "none" : escape(colour);
}

std::string style_attributes(const style& s) {
  std::string out;
  if (!s.css_class.empty()) out += fmt::format(" class=\"{}\"", escape(s.css_class));
  out += fmt::format(" stroke=\"{}\" fill=\"{}\"", paint(s.stroke), paint(s.fill));
  if (!s.stroke.empty()) out += fmt::format(" stroke-width=\"{}\"", coordinate(s.stroke_width));
  if (s.opacity < 1) out += fmt::format(" opacity=\"{}\"", coordinate(s.opacity));
  if (!s.dash.empty()) out += fmt::format(" stroke-dasharray=\"{}\"", escape(s.dash));
  return out;
}

}  // namespace

double text_width(std::string_view text, double size) {
  return 0.62 * size * static_cast<double>(characters(text));
}

void fragment::rect(double x, double y, double width, double height, const style& s) {
  body_ += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"{}/>\n", coordinate(x),
                       coordinate(y), coordinate(std::max(0.0, width)),
                       coordinate(std::max(0.0, height)), style_attributes(s));
}

void fragment::line(point from, point to, const style& s) {
  body_ += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"{}/>\n", coordinate(from.x),
                       coordinate(from.y), coordinate(to.x), coordinate(to.y), style_attributes(s));
}

void fragment::polyline(std::span<const point> points, const style& s) {
  if (points.size() < 2) return;
  std::string list;
  list.reserve(points.size() * 14);
  for (const point& p : points) {
    if (!list.empty()) list += ' ';
    list += coordinate(p.x);
    list += ',';
    list += coordinate(p.y);
  }
  body_ += fmt::format("<polyline points=\"{}\"{} stroke-linejoin=\"round\"/>\n", list,
                       style_attributes(s));
}

void fragment::circle(point center, double radius, const style& s) {
  body_ += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\"{}/>\n", coordinate(center.x),
                       coordinate(center.y), coordinate(radius), style_attributes(s));
}

void fragment::text(point at, std::string_view content, const text_style& s) {
  std::string attributes;
  if (!s.css_class.empty()) attributes += fmt::format(" class=\"{}\"", escape(s.css_class));
  attributes += fmt::format(" font-size=\"{}\" fill=\"{}\"", coordinate(s.size), paint(s.fill));
  if (s.anchor != "start") attributes += fmt::format(" text-anchor=\"{}\"", escape(s.anchor));
  if (s.bold) attributes += " font-weight=\"bold\"";
  if (s.rotate != 0)
    attributes += fmt::format(" transform=\"rotate({} {} {})\"", coordinate(s.rotate),
                              coordinate(at.x), coordinate(at.y));
  body_ += fmt::format("<text x=\"{}\" y=\"{}\"{}>{}</text>\n", coordinate(at.x), coordinate(at.y),
                       attributes, escape(content));
}

void fragment::open_group(std::string_view css_class, std::string_view transform,
                          std::string_view clip_path) {
  body_ += "<g";
  if (!css_class.empty()) body_ += fmt::format(" class=\"{}\"", escape(css_class));
  if (!transform.empty()) body_ += fmt::format(" transform=\"{}\"", escape(transform));
  if (!clip_path.empty()) body_ += fmt::format(" clip-path=\"{}\"", escape(clip_path));
  body_ += ">\n";
  ++depth_;
}

void fragment::close_group() {
  assert(depth_ > 0);
  body_ += "</g>\n";
  --depth_;
}

void fragment::comment(std::string_view text) {
  std::string safe(text);
  for (std::size_t at; (at = safe.find("--")) != std::string::npos;) safe.replace(at, 2, "- -");
  body_ += fmt::format("<!-- {} -->\n", safe);
}

void fragment::append(const fragment& other) {
  assert(other.depth_ == 0);
  body_ += other.body_;
}

std::string document(double width, double height, const fragment& body, std::string_view defs) {
  assert(body.open_groups() == 0);
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} "
      "{1}\" "
      "font-family=\"{2}\">\n",
      coordinate(width), coordinate(height), font_family);
  if (!defs.empty()) out += fmt::format("<defs>\n{}</defs>\n", defs);
  out += fmt::format(
      "<rect class=\"background\" x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"#ffffff\"/>\n",
      coordinate(width), coordinate(height));
  out += body.str();
  out += "</svg>\n";
  return out;
}

double linear_scale::operator()(double value) const {
  return pixel_from + (value - data_from) * (pixel_to - pixel_from) / (data_to - data_from);
}

double linear_scale::inverse(double pixel) const {
  return data_from + (pixel - pixel_from) * (data_to - data_from) / (pixel_to - pixel_from);
}

double nice_step(double from, double to, int target) {
  assert(from < to && target >= 2);
  double raw = (to - from) / target;
  double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  // Among 1, 2, 5 and 10 times the magnitude, the step whose tick count is closest to target.
  double chosen = magnitude, chosen_error = std::abs((to - from) / magnitude - target);
  for (double factor : {2.0, 5.0, 10.0}) {
    double candidate = factor * magnitude;
    double error = std::abs((to - from) / candidate - target);
    if (error < chosen_error) chosen = candidate, chosen_error = error;
  }
  return chosen;
}

std::vector<double> nice_ticks(double from, double to, int target) {
  double step = nice_step(from, to, target);
  std::vector<double> ticks;
  double first = std::ceil(from / step - 1e-9);
  for (double k = first;; k += 1) {
    double value = k * step;
    if (value > to + step * 1e-9) break;
    ticks.push_back(std::abs(value) < step * 1e-9 ? 0.0 : value);
    if (ticks.size() > 1000) break;
  }
  return ticks;
}

std::string tick_label(double value, double step) {
  int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  double magnitude = std::abs(value);
  if (magnitude != 0 && (magnitude >= 1e7 || decimals > 7)) return fmt::format("{:.3g}", value);
  std::string text = fmt::format("{:.{}f}", value, decimals);
  if (text.find_first_not_of("-0.") == std::string::npos) text = "0";
  return text;
}

chart::chart(layout frame, double x_from, double x_to, double y_from, double y_to) : frame_(frame) {
  assert(x_from < x_to && y_from < y_to);
  x_ = {x_from, x_to, frame.margin_left, frame.width - frame.margin_right};
  y_ = {y_from, y_to, frame.height - frame.margin_bottom, frame.margin_top};
}

void chart::set_title(std::string title, std::string subtitle) {
  title_ = std::move(title);
  subtitle_ = std::move(subtitle);
}

void chart::set_axis_labels(std::string x_label, std::string y_label) {
  x_label_ = std::move(x_label);
  y_label_ = std::move(y_label);
}

void chart::set_tick_targets(int x_target, int y_target) {
  x_target_ = std::max(2, x_target);
  y_target_ = std::max(2, y_target);
}

void chart::add_band(double from, double to, std::string_view label, const style& look) {
  double x0 = std::clamp(x_(from), left(), right()), x1 = std::clamp(x_(to), left(), right());
  if (x1 <= x0) return;
  bands_.rect(x0, top(), x1 - x0, bottom() - top(), look);
  if (!label.empty() && x1 - x0 >= 7.0 * static_cast<double>(label.size()) + 2)
    band_labels_.text({(x0 + x1) / 2, bottom() - 8}, label,
                      {.size = 12,
                       .anchor = "middle",
                       .fill = "#444444",
                       .bold = true,
                       .css_class = "band-label"});
}

void chart::set_right_axis(double from, double to, std::string label) {
  assert(from < to);
  y_right_ = linear_scale{from, to, y_.pixel_from, y_.pixel_to};
  y_right_label_ = std::move(label);
}

namespace {

/// The runs of finite points of `data` through `x` and `y`, one polyline each.
void broken_polyline(fragment& out, std::span<const point> data, const linear_scale& x,
                     const linear_scale& y, const style& look) {
  std::vector<point> run;
  for (const point& p : data) {
    if (std::isfinite(p.x) && std::isfinite(p.y)) {
      run.push_back({x(p.x), y(p.y)});
      continue;
    }
    out.polyline(run, look);
    run.clear();
  }
  out.polyline(run, look);
}

}  // namespace

void chart::add_polyline(std::span<const point> data, const style& look) {
  broken_polyline(data_, data, x_, y_, look);
}

void chart::add_polyline_right(std::span<const point> data, const style& look) {
  assert(y_right_);
  broken_polyline(data_, data, x_, *y_right_, look);
}

void chart::add_line(point from, point to, const style& look) {
  data_.line({x_(from.x), y_(from.y)}, {x_(to.x), y_(to.y)}, look);
}

void chart::add_markers(std::span<const point> data, double radius, const style& look) {
  for (const point& p : data) data_.circle({x_(p.x), y_(p.y)}, radius, look);
}

void chart::add_label(point at, double dx, double dy, std::string_view content,
                      const text_style& look) {
  overlay_.text({x_(at.x) + dx, y_(at.y) + dy}, content, look);
}

void chart::add_legend(legend_entry entry) {
  legend_.push_back(std::move(entry));
}

void chart::add_note(std::string note) {
  notes_.push_back(std::move(note));
}

std::string chart::render() const {
  fragment out;
  // Long titles shrink to fit the width (about 0.6 em per character in bold sans-serif).
  const double room = frame_.width - left() - 10;
  auto fitting = [&](const std::string& text, double size, double em) {
    return std::min(size,
                    room / (em * std::max<double>(1.0, static_cast<double>(characters(text)))));
  };
  if (!title_.empty())
    out.text({left(), 28}, title_,
             {.size = fitting(title_, 17, 0.62), .bold = true, .css_class = "title"});
  if (!subtitle_.empty())
    out.text({left(), 49}, subtitle_,
             {.size = fitting(subtitle_, 12.5, 0.56), .fill = "#444444", .css_class = "subtitle"});

  out.open_group("bands", {}, "url(#plot-area)");
  out.append(bands_);
  out.close_group();

  // Grid and ticks.
  const style grid{.stroke = "#d0d0d0", .stroke_width = 0.6, .css_class = "grid"};
  const style tick_mark{.stroke = "#333333", .stroke_width = 1};
  const text_style tick_text{.size = 11.5, .anchor = "middle", .fill = "#333333"};
  const int x_target = fitting_target(x_.data_from, x_.data_to, x_target_, right() - left(), true,
                                      tick_text.size);
  double x_step = nice_step(x_.data_from, x_.data_to, x_target);
  out.open_group("x-axis");
  for (double v : nice_ticks(x_.data_from, x_.data_to, x_target)) {
    double px = x_(v);
    out.line({px, top()}, {px, bottom()}, grid);
    out.open_group("x-tick", fmt::format("translate({},0)", coordinate(px)));
    out.line({0, bottom()}, {0, bottom() + 5}, tick_mark);
    out.text({0, bottom() + 19}, tick_label(v, x_step), tick_text);
    out.close_group();
  }
  if (!x_label_.empty())
    out.text({(left() + right()) / 2, bottom() + 44}, x_label_,
             {.size = 13.5, .anchor = "middle", .css_class = "x-label"});
  out.close_group();

  const int y_target = fitting_target(y_.data_from, y_.data_to, y_target_, bottom() - top(), false,
                                      tick_text.size);
  double y_step = nice_step(y_.data_from, y_.data_to, y_target);
  out.open_group("y-axis");
  text_style y_tick_text = tick_text;
  y_tick_text.anchor = "end";
  double y_widest = 0;
  for (double v : nice_ticks(y_.data_from, y_.data_to, y_target)) {
    double py = y_(v);
    out.line({left(), py}, {right(), py}, grid);
    out.open_group("y-tick", fmt::format("translate(0,{})", coordinate(py)));
    out.line({left() - 5, 0}, {left(), 0}, tick_mark);
    const std::string label = tick_label(v, y_step);
    y_widest = std::max(y_widest, text_width(label, y_tick_text.size));
    out.text({left() - 8, 4}, label, y_tick_text);
    out.close_group();
  }
  // The rotated label's baseline sits left of the widest tick label (its glyphs rise to the
  // left of the baseline, about 0.75 em).
  const double y_label_x = std::max(14.0, std::min(18.0, left() - 8 - y_widest - 6));
  if (!y_label_.empty())
    out.text({y_label_x, (top() + bottom()) / 2}, y_label_,
             {.size = 13.5, .anchor = "middle", .rotate = -90, .css_class = "y-label"});
  out.close_group();

  // The right axis: ticks and labels right of the plot area, no grid of its own.
  double right_room = 0;
  if (y_right_) {
    const linear_scale& r = *y_right_;
    const int target =
        fitting_target(r.data_from, r.data_to, y_target_, bottom() - top(), false, tick_text.size);
    const double step = nice_step(r.data_from, r.data_to, target);
    text_style right_text = tick_text;
    right_text.anchor = "start";
    double widest = 0;
    out.open_group("y2-axis");
    for (double v : nice_ticks(r.data_from, r.data_to, target)) {
      const std::string label = tick_label(v, step);
      widest = std::max(widest, text_width(label, tick_text.size));
      out.open_group("y2-tick", fmt::format("translate(0,{})", coordinate(r(v))));
      out.line({right(), 0}, {right() + 5, 0}, tick_mark);
      out.text({right() + 8, 4}, label, right_text);
      out.close_group();
    }
    const double label_x = right() + 8 + widest + 16;
    if (!y_right_label_.empty())
      out.text({label_x, (top() + bottom()) / 2}, y_right_label_,
               {.size = 13.5, .anchor = "middle", .rotate = 90, .css_class = "y2-label"});
    out.close_group();
    right_room = widest + 36;
  }

  out.open_group("band-labels");
  out.append(band_labels_);
  out.close_group();

  out.open_group("data", {}, "url(#plot-area)");
  out.append(data_);
  out.close_group();

  out.rect(left(), top(), right() - left(), bottom() - top(),
           {.stroke = "#333333", .stroke_width = 1, .css_class = "frame"});

  out.open_group("annotations");
  out.append(overlay_);
  out.close_group();

  // Legend and notes, right of the plot area.
  out.open_group("legend");
  double lx = right() + 18 + right_room, ly = top() + 8;
  // Text shrinks (down to 7 px) so that it ends inside the canvas.
  auto inside = [&](const std::string& text, double x, double size) {
    const double space = frame_.width - x - 4;
    const double wide = text_width(text, size);
    return wide <= space ? size : std::max(7.0, size * space / wide);
  };
  for (const legend_entry& e : legend_) {
    point a{lx, ly}, b{lx + 30, ly};
    switch (e.kind) {
      case legend_entry::sample::line:
        out.line(a, b, e.look);
        break;
      case legend_entry::sample::marker:
        out.circle({lx + 15, ly}, 4, e.look);
        break;
      case legend_entry::sample::swatch:
        out.rect(lx, ly - 7, 30, 14, e.look);
        break;
      case legend_entry::sample::none:
        break;
    }
    out.text({lx + 38, ly + 4}, e.label,
             {.size = inside(e.label, lx + 38, 12), .css_class = "legend-label"});
    ly += 21;
  }
  ly += 6;
  for (const std::string& note : notes_) {
    out.text({lx, ly + 4}, note,
             {.size = inside(note, lx, 11), .fill = "#555555", .css_class = "note"});
    ly += 16;
  }
  out.close_group();

  std::string defs = fmt::format(
      "<clipPath id=\"plot-area\"><rect x=\"{}\" y=\"{}\" width=\"{}\" "
      "height=\"{}\"/></clipPath>\n",
      coordinate(left()), coordinate(top()), coordinate(right() - left()),
      coordinate(bottom() - top()));
  return document(frame_.width, frame_.height, out, defs);
}

}  // namespace beams::svg
