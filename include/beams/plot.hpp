// Pictures of the exact results as SVG text: the variance curve and the joint support.
#pragma once

#include <string>
#include <vector>

#include "beams/analysis.hpp"
#include "beams/code.hpp"
#include "beams/curve.hpp"
#include "beams/units.hpp"

namespace beams {

/// Extra points drawn on a curve plot as unconnected markers (a simulation's sigma^2 at
/// sampled windows, for instance). W in ticks, sigma^2 in ticks^2, like the curve.
struct point_series {
  struct point {
    double window = 0;
    double variance = 0;
  };
  std::string label;
  std::vector<point> points;
  std::string colour;  ///< an SVG colour; empty picks one from a fixed palette
};

/// The units the axes are drawn in: durations (the window W, the errors er and ef) in `window`
/// (value = ticks * window_per_tick) and variances in `variance` (value = ticks^2 *
/// window_per_tick^2). Default: ticks. Every picture takes one; the CLI draws in the unit
/// the user gave the window (or range) in (plot_units_in).
struct plot_units {
  std::string window = "ticks";
  std::string variance = "ticks²";
  double window_per_tick = 1;
  double variance_per_tick2() const { return window_per_tick * window_per_tick; }
  bool in_ticks() const { return window == "ticks"; }
};

/// The axes in unit `u` of `units`: ticks, µs (tick_us per tick) or deg (degrees_per_tick,
/// which needs a turret speed: input_error otherwise, as unit_system says).
plot_units plot_units_in(unit u, const unit_system& units);

struct curve_plot_options {
  std::string code_name;  ///< how the code is called in the title (default: its bits)
  std::string title;      ///< replaces the generated title when not empty
  double width = 1000, height = 580;
  std::vector<point_series> series;
  plot_units units;
};

/// sigma^2(W) of `c` over the curve's range as an SVG document: the exact curve sampled
/// densely from its pieces (every piece end included), the bound sum(g^3)/(6P) dashed, the
/// report's case bands shaded and lettered along the bottom (adjacent pieces with the same
/// label form one band), the worst point marked, and any extra point series. W and sigma^2
/// drawn in options.units (the series are given in ticks and converted like the curve).
/// REQUIRES: `curve` was computed for `c`.
std::string plot_curve_svg(const code& c, const variance_curve& curve,
                           const curve_plot_options& options = {});

/// One code of a family curve plot.
struct family_curve {
  std::string name;
  code c;
  variance_curve curve;
};

/// sigma^2(W) of every code of a family in one figure: one colour per code (legend by name),
/// each code's worst point marked; no case bands (they differ per code). W and sigma^2 in
/// options.units; options.code_name names the family in the title.
/// REQUIRES: at least one code; each curve computed for its code.
std::string plot_family_curves_svg(const std::vector<family_curve>& codes,
                                   const curve_plot_options& options = {});

struct support_plot_options {
  std::string code_name;  ///< how the code is called in the title (default: its bits)
  std::string title;      ///< replaces the generated title when not empty
  double size = 560;      ///< side of the square plot area's frame, pixels (about)
  plot_units units;       ///< er, ef and the window in units.window, sigma^2 in units.variance
};

/// The joint support of (er, ef) as an SVG document, like the report's Tables 2 and 4: er
/// horizontal on [0, G], ef vertical on [-G, 0] (G the longest gap); the atom as a dot whose
/// area grows with its probability; axis and slanted segments as lines whose width and
/// opacity grow with their probability density (weight per tick of er or ef); every part
/// annotated with its exact weight. Parts lying on the same line and overlapping are drawn
/// as parallel strokes, as the report draws cases B and C. er, ef and W in options.units.
/// REQUIRES: `analysis` is of `c`.
std::string plot_support_svg(const code& c, const window_analysis& analysis,
                             const support_plot_options& options = {});

}  // namespace beams
