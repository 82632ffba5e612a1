// A small SVG writer: shapes and text, and a chart with axes, ticks, bands and a legend.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace beams::svg {

/// A position in pixels (y grows downwards) or in data units, depending on the call.
struct point {
  double x = 0, y = 0;
};

/// How a shape is painted. Empty colours write "none"; an empty dash draws a solid stroke.
struct style {
  std::string stroke;
  std::string fill;
  double stroke_width = 1;
  double opacity = 1;     ///< stroke and fill opacity
  std::string dash;       ///< stroke-dasharray, such as "6 4"
  std::string css_class;  ///< written as class="...": names the shape's role for readers and tests
};

struct text_style {
  double size = 12;
  std::string anchor = "start";  ///< start | middle | end
  std::string fill = "#222222";
  bool bold = false;
  double rotate = 0;  ///< degrees, about the anchor point
  std::string css_class;
};

/// The one font family of every picture (set on each document's root element).
inline constexpr const char* font_family = "DejaVu Sans, Helvetica, Arial, sans-serif";

/// The estimated width in pixels of `text` at font `size`: 0.62 em per character, a little
/// above DejaVu Sans's widest digits and lower-case letters, so boxes laid out with it do not
/// touch when drawn.
double text_width(std::string_view text, double size);

/// `text` with &, <, >, " and ' replaced by entities: safe as element text and attribute value.
std::string escape(std::string_view text);

/// A number as SVG coordinate text: at most two decimals, no trailing zeros, never "-0".
std::string coordinate(double value);

/// Shapes appended in drawing order (later shapes paint over earlier ones). Pixels, y down.
class fragment {
 public:
  void rect(double x, double y, double width, double height, const style& s);
  void line(point from, point to, const style& s);
  /// REQUIRES: at least two points (fewer draw nothing).
  void polyline(std::span<const point> points, const style& s);
  void circle(point center, double radius, const style& s);
  void text(point at, std::string_view content, const text_style& s);
  /// Opens <g> with the given class and optional transform / clip-path attribute values.
  void open_group(std::string_view css_class, std::string_view transform = {},
                  std::string_view clip_path = {});
  /// REQUIRES: a group is open.
  void close_group();
  void comment(std::string_view text);
  void append(const fragment& other);

  const std::string& str() const { return body_; }
  int open_groups() const { return depth_; }

 private:
  std::string body_;
  int depth_ = 0;
};

/// A complete SVG file: XML declaration, <svg> root with a white background, and `body`.
/// `defs` is written verbatim inside <defs> (clip paths). REQUIRES: body has no open group.
std::string document(double width, double height, const fragment& body, std::string_view defs = {});

/// The affine map from the data interval [data_from, data_to] onto [pixel_from, pixel_to].
/// REQUIRES: data_from != data_to.
struct linear_scale {
  double data_from = 0, data_to = 1, pixel_from = 0, pixel_to = 1;
  double operator()(double value) const;
  double inverse(double pixel) const;
};

/// Tick positions at multiples of 1, 2 or 5 times a power of ten inside [from, to], the step
/// chosen so that there are about `target` of them. REQUIRES: from < to, target >= 2.
std::vector<double> nice_ticks(double from, double to, int target);

/// The step nice_ticks() uses, and the tick text for `value` at that step (as many decimals as
/// the step needs, so labels read back to the tick value).
double nice_step(double from, double to, int target);
std::string tick_label(double value, double step);

/// One row of a chart's legend: a stroke sample, a marker sample, or a filled swatch.
struct legend_entry {
  enum class sample { line, marker, swatch, none };
  sample kind = sample::line;
  style look;
  std::string label;
};

/// A chart: title and subtitle, a rectangular plot area with x and y axes (ticks, grid,
/// labels), vertical shaded bands with labels along the bottom of the plot area, data drawn
/// in data units and clipped to the plot area, and a legend to the right of the plot area.
class chart {
 public:
  struct layout {
    double width = 960, height = 560;
    double margin_left = 80, margin_right = 290, margin_top = 70, margin_bottom = 64;
  };

  /// REQUIRES: x_from < x_to and y_from < y_to.
  chart(layout frame, double x_from, double x_to, double y_from, double y_to);

  void set_title(std::string title, std::string subtitle = {});
  void set_axis_labels(std::string x_label, std::string y_label);
  /// Ticks on each axis, about this many (default 10 and 6); fewer are drawn when their labels
  /// would overlap (every tick keeps its label).
  void set_tick_targets(int x_target, int y_target);

  /// A second y axis on the right over [from, to] (e.g. a probability, 0..1), with its label;
  /// add_polyline_right draws on it. The legend moves right of its tick labels.
  /// REQUIRES: from < to.
  void set_right_axis(double from, double to, std::string label);

  const linear_scale& x() const { return x_; }
  const linear_scale& y() const { return y_; }
  /// The plot area in pixels.
  double left() const { return x_.pixel_from; }
  double right() const { return x_.pixel_to; }
  double top() const { return y_.pixel_to; }
  double bottom() const { return y_.pixel_from; }

  /// A band over x in [from, to] across the whole plot area, `label` centred near its bottom
  /// (omitted when the band is too narrow to hold it). Bands paint under grid and data.
  void add_band(double from, double to, std::string_view label, const style& look);
  /// Data shapes, in data units, clipped to the plot area. A polyline breaks at every point
  /// whose coordinates are not finite (NaN: undefined there), so a gap stays a gap.
  void add_polyline(std::span<const point> data, const style& look);
  /// A polyline on the right axis (set_right_axis), breaking like add_polyline.
  void add_polyline_right(std::span<const point> data, const style& look);
  void add_line(point from, point to, const style& look);
  void add_markers(std::span<const point> data, double radius, const style& look);
  /// Text at a data position shifted by (dx, dy) pixels; not clipped.
  void add_label(point at, double dx, double dy, std::string_view content, const text_style& look);
  /// Shapes in pixels drawn above the data (not clipped), for annotations the caller places.
  fragment& overlay() { return overlay_; }
  void add_legend(legend_entry entry);
  /// A line of small text under the legend (wrapped by the caller). Legend and note text
  /// shrinks to stay inside the canvas.
  void add_note(std::string note);

  /// The SVG file.
  std::string render() const;

 private:
  layout frame_;
  linear_scale x_, y_;
  std::optional<linear_scale> y_right_;
  std::string title_, subtitle_, x_label_, y_label_, y_right_label_;
  int x_target_ = 10, y_target_ = 6;
  fragment bands_, band_labels_, data_, overlay_;
  std::vector<legend_entry> legend_;
  std::vector<std::string> notes_;
};

}  // namespace beams::svg
