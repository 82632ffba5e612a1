// Exact shift enumeration for one window width (docs/model.md section 3).
//
// The phase tau runs over [0, P). Cutting it at tau = edge and tau = edge - W (mod P) leaves
// pieces on which both window ends stay inside fixed runs, so er and ef are affine in tau
// with slope 0 (that end is on ON time, the error is 0) or -1 (that end is in a gap). Each
// piece is an atom, an axis segment or a slanted segment of the joint support, and every
// moment is the exact integral of products of affine functions over the pieces.
#include "beams/analysis.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <tuple>

#include "beams/error.hpp"
#include "shift_enumeration.hpp"

namespace beams {

namespace {

/// The run holding time x, located absolutely (its copy in the period that contains x).
struct located_run {
  std::size_t index;
  bool on;
  rational start, end;
};

class run_locator {
 public:
  explicit run_locator(const code& c) : code_(c) {
    ticks t = 0;
    for (const run& r : c.runs()) {
      starts_.push_back(t);
      t += r.duration;
    }
  }

  located_run locate(const rational& x) const {
    const rational period(code_.period());
    rational relative = x - code_.origin();
    rational copy_start = rational(floor(relative / period)) * period;
    rational phase = relative - copy_start;
    // Last run whose start is <= phase.
    auto it = std::upper_bound(starts_.begin(), starts_.end(), phase,
                               [](const rational& p, ticks s) { return p < s; });
    assert(it != starts_.begin());
    std::size_t index = static_cast<std::size_t>(it - starts_.begin()) - 1;
    const run& r = code_.runs()[index];
    rational start = copy_start + code_.origin() + starts_[index];
    return {index, r.on, start, start + r.duration};
  }

 private:
  const code& code_;
  std::vector<ticks> starts_;
};

/// Integral over t in [0, len] of (f0 + fs t)(g0 + gs t).
rational integral_of_product(const rational& f0, int fs, const rational& g0, int gs,
                             const rational& len) {
  rational len2 = len * len;
  return f0 * g0 * len + (f0 * gs + g0 * fs) * len2 / 2 + rational(fs * gs) * len2 * len / 3;
}

/// Which report case a slanted piece belongs to (see the header for the rule).
char slanted_case(const code& c, const located_run& start, const located_run& end,
                  const rational& window) {
  if (end.end - end.start != start.end - start.start) return '?';
  // The same gap of the signal: equal run index modulo the shortest repeating block.
  bool same_gap = start.index % c.primitive_runs() == end.index % c.primitive_runs();
  // Offset of the window end into the second gap minus the start's offset into the first.
  rational offset = window - (end.start - start.start);
  if (same_gap) return offset < 0 ? 'D' : 'E';
  return offset < 0 ? 'B' : 'C';
}

auto piece_key(const support_piece& p) {
  return std::tie(p.kind, p.er_from, p.ef_from, p.er_to, p.ef_to);
}

}  // namespace

const char* to_string(support_kind kind) {
  switch (kind) {
    case support_kind::atom:
      return "atom";
    case support_kind::entering:
      return "entering";
    case support_kind::leaving:
      return "leaving";
    case support_kind::slanted:
      return "slanted";
  }
  return "?";
}

rational variance_bound(const code& c) {
  rational cubes = 0;
  for (const gap& g : c.gaps()) cubes += rational(g.length) * g.length * g.length;
  return cubes / (6 * rational(c.period()));
}

rational cauchy_schwarz_bound(const code& c) {
  rational squares = 0, cubes = 0;
  for (const gap& g : c.gaps()) {
    squares += rational(g.length) * g.length;
    cubes += rational(g.length) * g.length * g.length;
  }
  const rational period(c.period());
  rational mean = squares / (2 * period);
  return cubes / (3 * period) - mean * mean;
}

namespace {

/// One phase piece [lo, lo + length): where the window's two ends are, constant inside.
struct phase_piece {
  rational lo, length;
  located_run start, end;
  bool detected;
};

/// Enumerates the phase pieces of `c` at window width `window` > 0, in increasing tau.
/// `extra_cuts` are further cut points (any rationals, taken mod P).
template <class Visit>
void for_each_phase_piece(const code& c, const rational& window, Visit&& visit,
                          const std::vector<rational>& extra_cuts = {}) {
  const rational period(c.period());
  auto wrap = [&](const rational& x) { return x - rational(floor(x / period)) * period; };
  std::vector<rational> cuts{rational(0), period};
  for (const rational& x : extra_cuts) cuts.push_back(wrap(x));
  ticks edge = c.origin();
  for (const run& r : c.runs()) {
    cuts.push_back(wrap(rational(edge)));
    cuts.push_back(wrap(rational(edge) - window));
    edge += r.duration;
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  run_locator locator(c);
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    rational length = cuts[k + 1] - cuts[k];
    rational mid = cuts[k] + length / 2;
    located_run start = locator.locate(mid), end = locator.locate(mid + window);
    bool inside_one_gap = !start.on && mid + window < start.end;
    visit(phase_piece{cuts[k], length, start, end, !inside_one_gap});
  }
}

/// The case label of the support at `window` (see the header for the rule).
std::string support_case(const code& c, const rational& window) {
  bool undetected_somewhere = false;
  std::string slanted_labels;
  for_each_phase_piece(c, window, [&](const phase_piece& p) {
    if (!p.detected) {
      undetected_somewhere = true;
    } else if (!p.start.on && !p.end.on) {
      char label = slanted_case(c, p.start, p.end, window);
      if (slanted_labels.find(label) == std::string::npos) slanted_labels += label;
    }
  });
  return case_label(slanted_labels, undetected_somewhere);
}

}  // namespace

std::string case_label(std::string_view slanted_kinds, bool undetected_somewhere) {
  if (slanted_kinds.empty()) return undetected_somewhere ? "0" : "A";
  if (slanted_kinds.size() == 1 && slanted_kinds != "?" && !undetected_somewhere)
    return std::string(slanted_kinds);
  return "mixed";
}

window_analysis analyze_window(const code& c, const rational& window) {
  return detail::analyze_window_where(c, window, {}, {});
}

window_analysis detail::analyze_window_where(const code& c, const rational& window,
                                             const std::vector<rational>& extra_cuts,
                                             const std::function<bool(const rational& tau)>& keep) {
  if (window < 0)
    throw input_error(fmt::format("invalid window '{}': must be >= 0", to_string(window)));
  window_analysis result;
  result.window = window;
  result.period = c.period();
  result.bound = variance_bound(c);
  result.case_label = "none";
  if (window == 0) return result;  // a window of zero width contains no ON time

  rational detected = 0, sum_er = 0, sum_ef = 0, sum_er2 = 0, sum_ef2 = 0, sum_cross = 0;
  std::vector<support_piece> pieces;
  for_each_phase_piece(
      c, window,
      [&](const phase_piece& p) {
        if (!p.detected) return;
        if (keep && !keep(p.lo + p.length / 2)) return;
        const rational& lo = p.lo;
        const rational& len = p.length;
        // Errors at tau = lo and their slopes in tau.
        rational er0 = p.start.on ? rational(0) : rational(p.start.end - lo);
        rational ef0 = p.end.on ? rational(0) : rational(p.end.start - (lo + window));
        int er_slope = p.start.on ? 0 : -1, ef_slope = p.end.on ? 0 : -1;

        detected += len;
        sum_er += integral_of_product(er0, er_slope, 1, 0, len);
        sum_ef += integral_of_product(ef0, ef_slope, 1, 0, len);
        sum_er2 += integral_of_product(er0, er_slope, er0, er_slope, len);
        sum_ef2 += integral_of_product(ef0, ef_slope, ef0, ef_slope, len);
        sum_cross += integral_of_product(er0, er_slope, ef0, ef_slope, len);

        support_piece piece;
        piece.weight = len;
        piece.er_to = er0;
        piece.ef_to = ef0;
        piece.er_from = er0 + er_slope * len;
        piece.ef_from = ef0 + ef_slope * len;
        if (p.start.on && p.end.on)
          piece.kind = support_kind::atom;
        else if (p.end.on)
          piece.kind = support_kind::entering;
        else if (p.start.on)
          piece.kind = support_kind::leaving;
        else
          piece.kind = support_kind::slanted;
        pieces.push_back(piece);
      },
      extra_cuts);
  result.detected_length = detected;
  result.p_detect = detected / rational(c.period());
  if (detected == 0) return result;

  // Merge identical parts and normalise weights to probabilities given detection.
  std::sort(pieces.begin(), pieces.end(), [](const support_piece& a, const support_piece& b) {
    return piece_key(a) < piece_key(b);
  });
  for (support_piece& p : pieces) {
    if (!result.support.empty() && piece_key(result.support.back()) == piece_key(p))
      result.support.back().weight += p.weight;
    else
      result.support.push_back(p);
  }
  for (support_piece& p : result.support) p.weight /= detected;

  error_moments& m = result.moments;
  m.mean_entering = sum_er / detected;
  m.mean_leaving = sum_ef / detected;
  m.mean_error = (m.mean_entering + m.mean_leaving) / 2;
  m.var_entering = sum_er2 / detected - m.mean_entering * m.mean_entering;
  m.var_leaving = sum_ef2 / detected - m.mean_leaving * m.mean_leaving;
  m.covariance = sum_cross / detected - m.mean_entering * m.mean_leaving;
  m.var_error = (m.var_entering + m.var_leaving + 2 * m.covariance) / 4;

  // Run durations are integers, so the support's shape only changes at integer W. At an
  // integer W a part may have zero length; the label is then that of the unit interval
  // starting there, the report's half-open case intervals [start, end).
  result.case_label =
      support_case(c, denominator(window) == 1 ? rational(window + rational(1, 2)) : window);
  return result;
}

}  // namespace beams
