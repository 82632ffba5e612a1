// The field map as SVG: a heatmap of position sigma with a colour scale and contours, no-fix and
// collision regions, the beacons, and a panel of identified-beacon counts.
#pragma once

#include <string>

#include "beams/field.hpp"

namespace beams {

struct field_plot_options {
  std::string title = "field map";
  std::vector<std::string> beacon_labels;  ///< one per beacon (default: the beacon names)
};

/// An SVG document of two panels drawn to scale (mm, y up): left, position sigma on a
/// logarithmic colour scale (viridis, saturating at the top of the scale, which is the larger
/// of the 95th percentile and 1.5 times the median, at most the worst) with contours at the
/// scale's 1-2-5 levels; points without a fix grey, points with a collision hatched red; the
/// beacons as labelled markers. Right, the number of identified beacons per point (P_id >= the
/// model's minimum), one colour per count. Floats (geometry) are stated in a note.
std::string plot_field_svg(const field_model& model, const field_evaluation& map,
                           const field_plot_options& options = {});

}  // namespace beams
