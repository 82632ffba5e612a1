// Pictures of identification as SVG: P_id(W) and sigma^2_id(W) over sigma^2(W), per code.
#pragma once

#include <string>
#include <vector>

#include "beams/curve.hpp"
#include "beams/identification.hpp"

namespace beams {

/// One code's panel: its name, identification curve and plain curve over the same range.
struct identification_panel {
  std::string code_name;
  identification_curve identified;
  variance_curve plain;
  std::optional<rational> w_id;  ///< drawn as a vertical line when known
};

/// An SVG document with one panel per code, stacked: sigma^2(W) (grey), sigma^2_id(W)
/// (blue, where P_id > 0) on the left axis in ticks^2, P_id(W) (orange, dashed) on a 0..1
/// scale drawn over the same plot area, and W_id marked. Curves are sampled densely from the
/// exact pieces (every piece end included). REQUIRES: at least one panel; each panel's two
/// curves cover the same range.
std::string plot_identification_svg(const std::vector<identification_panel>& panels);

}  // namespace beams
