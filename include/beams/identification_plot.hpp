// Pictures of identification as SVG: P_id(W) and sigma^2_id(W) over sigma^2(W), per code.
#pragma once

#include <string>
#include <vector>

#include "beams/curve.hpp"
#include "beams/identification.hpp"
#include "beams/plot.hpp"

namespace beams {

/// One code's panel: its name, identification curve and plain curve over the same range.
struct identification_panel {
  std::string code_name;
  identification_curve identified;
  variance_curve plain;
  std::optional<rational> w_id;  ///< drawn as a vertical line when known
};

/// An SVG document with one panel per code, stacked: sigma^2(W) (grey) and sigma^2_id(W)
/// (blue; undefined, so a break in the line, where nothing is identified) on the left axis,
/// P_id(W) (orange, dashed) on its own 0..1 axis on the right, and W_id marked. W and the
/// variances in `units`. Curves are sampled densely from the exact pieces (every piece end
/// included). REQUIRES: at least one panel; each panel's two curves cover the same range.
std::string plot_identification_svg(const std::vector<identification_panel>& panels,
                                    const plot_units& units = {});

}  // namespace beams
