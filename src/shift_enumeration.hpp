// Internal: the shift enumeration of analysis.cpp, restricted to the phases a caller keeps.
#pragma once

#include <functional>
#include <vector>

#include "beams/analysis.hpp"

namespace beams::detail {

/// analyze_window(c, window) over the phases whose piece passes `keep`. The phase circle is
/// cut at the usual edges and edges - W, and also at `extra_cuts` (any rationals, taken mod
/// P), so a caller whose verdict only changes at its own cuts gets exact pieces; `keep` is
/// asked once per piece, at its midpoint tau. In the result, detected_length and p_detect
/// measure the kept phases, support and moments are conditional on being kept (and
/// detected); case_label is that of the unrestricted window ("none" when nothing is kept).
/// An empty `keep` keeps all.
window_analysis analyze_window_where(const code& c, const rational& window,
                                     const std::vector<rational>& extra_cuts,
                                     const std::function<bool(const rational& tau)>& keep);

}  // namespace beams::detail
