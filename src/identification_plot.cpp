// Pictures of identification as SVG: P_id(W) and sigma^2_id(W) over sigma^2(W), per code.
#include "beams/identification_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "beams/error.hpp"
#include "beams/svg.hpp"

namespace beams {

namespace {

/// Sample positions: every piece end, and 40 points inside each piece.
std::vector<rational> samples(const identification_curve& curve) {
  std::vector<rational> out;
  for (const identification_piece& p : curve.pieces)
    for (int k = 0; k <= 40; ++k) out.push_back(p.from + (p.to - p.from) * k / 40);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::string panel_svg(const identification_panel& panel, double width, double height,
                      const plot_units& units) {
  const std::vector<rational> ws = samples(panel.identified);
  const double per_tick = units.window_per_tick, per_tick2 = units.variance_per_tick2();
  const double undefined = std::numeric_limits<double>::quiet_NaN();
  std::vector<svg::point> plain, identified, p_id;
  double top = 0;
  for (const rational& w : ws) {
    const double x = to_double(w) * per_tick;
    const identification_value v = identification_value_at(panel.identified, w);
    p_id.push_back({x, to_double(v.p_identify)});
    // sigma^2_id is undefined where nothing is identified: NaN breaks the line there.
    identified.push_back({x, v.variance ? to_double(*v.variance) * per_tick2 : undefined});
    if (v.variance) top = std::max(top, identified.back().y);
    if (w <= 0) continue;  // W = 0 detects nothing
    const double s2 = to_double(curve_value(panel.plain, w)) * per_tick2;
    plain.push_back({x, s2});
    top = std::max(top, s2);
  }
  if (top <= 0) top = 1;
  top *= 1.1;
  svg::chart::layout frame;
  frame.width = width;
  frame.height = height;
  svg::chart chart(frame, to_double(panel.identified.from) * per_tick,
                   to_double(panel.identified.to) * per_tick, 0, top);
  chart.set_right_axis(0, 1.1, "P_id(W)");
  chart.set_title(fmt::format("Identification of {}", panel.code_name),
                  panel.w_id ? fmt::format("W_id = {} ticks{}", to_string(*panel.w_id),
                                           units.window == "ticks"
                                               ? std::string()
                                               : fmt::format(" = {:.4g} {}",
                                                             to_double(*panel.w_id) * per_tick,
                                                             units.window))
                             : std::string("never identified at every phase"));
  chart.set_axis_labels(fmt::format("window W ({})", units.window),
                        fmt::format("variance ({})", units.variance));
  svg::style grey{"#888888", "", 2, 1, "", "plain-variance"};
  svg::style blue{"#1f5fbf", "", 2, 1, "", "identified-variance"};
  svg::style orange{"#e07b00", "", 2, 1, "6 4", "p-identify"};
  chart.add_polyline(plain, grey);
  chart.add_polyline(identified, blue);
  chart.add_polyline_right(p_id, orange);
  if (panel.w_id && *panel.w_id <= panel.identified.to) {
    const double x = to_double(*panel.w_id) * per_tick;
    chart.add_line({x, 0}, {x, top}, svg::style{"#222222", "", 1, 1, "3 3", "w-id"});
  }
  chart.add_legend({svg::legend_entry::sample::line, grey, "σ²(W), all detected windows"});
  chart.add_legend({svg::legend_entry::sample::line, blue, "σ²_id(W), identified windows"});
  chart.add_legend({svg::legend_entry::sample::line, orange, "P_id(W), right axis"});
  chart.add_note("Exact pieces sampled for drawing.");
  chart.add_note("σ²_id has a break where");
  chart.add_note("no window is identified.");
  return chart.render();
}

}  // namespace

std::string plot_identification_svg(const std::vector<identification_panel>& panels,
                                    const plot_units& units) {
  if (panels.empty()) throw input_error("plot identify: no code to draw");
  const double width = 960, height = 460;
  std::string body;
  for (std::size_t k = 0; k < panels.size(); ++k) {
    std::string one = panel_svg(panels[k], width, height, units);
    // Nest each panel's document as an <svg> element at its offset.
    const auto root = one.find("<svg");
    one = one.substr(root);
    const auto open_end = one.find('>');
    one =
        fmt::format("<svg x=\"0\" y=\"{}\" width=\"{}\" height=\"{}\"", k * height, width, height) +
        one.substr(open_end);
    body += one;
    if (body.back() != '\n') body += '\n';
  }
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
      "width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\" font-family=\"{}\">\n{}</svg>\n",
      width, panels.size() * height, width, panels.size() * height, svg::font_family, body);
}

}  // namespace beams
