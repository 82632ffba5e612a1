// The field (docs/field.md): where on the playing field each beacon is identified, where
// beacons collide, and how well the robot is located (the pose covariance).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "beams/code.hpp"
#include "beams/identification.hpp"
#include "beams/rational.hpp"
#include "beams/run_control.hpp"
#include "beams/units.hpp"

namespace beams {

/// A position on the field, in mm. Geometry is floating point (atan2, square roots): every
/// output derived from it says so.
struct field_point {
  double x = 0, y = 0;
};

/// The playing field: a simple polygon in mm (a rectangle is its four corners).
class field_shape {
 public:
  /// The rectangle [0, width] x [0, height]. Throws input_error naming param("width_mm") or
  /// param("height_mm") unless both are finite and > 0.
  static field_shape rectangle(double width_mm, double height_mm);
  /// A polygon given by its corners in order (either orientation). Throws input_error naming
  /// param("polygon_mm") for fewer than 3 corners, a coordinate that is not finite, or zero area.
  static field_shape polygon(std::vector<field_point> corners);

  const std::vector<field_point>& corners() const { return corners_; }
  bool is_rectangle() const { return rectangle_; }
  /// Whether p lies inside (even-odd rule; points on an edge may fall either way).
  bool contains(field_point p) const;
  double min_x() const { return min_x_; }
  double max_x() const { return max_x_; }
  double min_y() const { return min_y_; }
  double max_y() const { return max_y_; }
  /// Area in mm^2 (shoelace formula, positive).
  double area() const;

 private:
  std::vector<field_point> corners_;
  bool rectangle_ = false;
  double min_x_ = 0, max_x_ = 0, min_y_ = 0, max_y_ = 0;
};

/// The window law W(d): the angular window (deg) over which the receiver sees a beacon at
/// distance d (mm).
class window_law {
 public:
  struct calibration_point {
    double distance_mm = 0, window_deg = 0;
  };
  /// A calibration table interpolated piecewise linearly: distances strictly increasing and
  /// > 0, windows > 0 and non-increasing. Below the first distance the first window holds
  /// (clamped); beyond the last distance the beacon is not seen (W = 0). Throws input_error
  /// naming param("window_table") otherwise (at least 2 rows).
  static window_law table(std::vector<calibration_point> rows);
  /// The threshold of a Gaussian receiver gain with an inverse square law,
  /// W(d) = w_ref sqrt(ln(d_max / d) / ln(d_max / d_ref)) for d < d_max, else 0 (not seen).
  /// REQUIRES 0 < d_ref < d_max and w_ref > 0, all finite (input_error naming param("w_ref_deg"),
  /// param("d_ref_mm") or param("d_max_mm")).
  static window_law gaussian(double w_ref_deg, double d_ref_mm, double d_max_mm);

  /// W(d) in degrees, capped at 360 (the whole turn); 0 when the beacon is not seen.
  double window_deg(double distance_mm) const;
  bool is_table() const { return !rows_.empty(); }
  const std::vector<calibration_point>& rows() const { return rows_; }
  double w_ref_deg() const { return w_ref_; }
  double d_ref_mm() const { return d_ref_; }
  double d_max_mm() const { return d_max_; }

 private:
  std::vector<calibration_point> rows_;
  double w_ref_ = 0, d_ref_ = 0, d_max_ = 0;
};

/// One beacon on the field: where it stands and which code of the family it sends.
struct field_beacon {
  std::string name;
  field_point at;
  std::size_t code = 0;  ///< index into field_model::family
};

/// Everything the field evaluation needs. The exact parts (P_id, sigma_id^2) are computed by
/// the identification engine (identification.hpp) within `family`, which is what the receiver
/// decodes against (every code of the family file, on a beacon or not).
struct field_model {
  field_shape shape = field_shape::rectangle(1, 1);
  std::vector<field_beacon> beacons;
  std::vector<code> family;
  std::vector<int> family_ids;  ///< the family file's beacon IDs, one per code (for outputs)
  window_law law = window_law::gaussian(1, 1, 2);
  unit_system units;  ///< symbol timing and the turret speed (REQUIRED: has_degrees())
  /// The receiver's timing model (timing_model.hpp), under which P_id and sigma_id^2 are
  /// computed and the Monte Carlo keeps identified windows.
  timing_model timing;
  double sigma_extra_deg = 0;  ///< the other angle errors (one sigma, deg), >= 0
  /// A beacon counts as identified at a point when P_id(b, W_b | F) >= this (default 1: on
  /// every turn). In (0, 1].
  rational min_p_identify = 1;
  /// W_b (a double from the geometry) is rounded to the nearest multiple of this many ticks,
  /// and P_id and sigma_id^2 are computed exactly at that rational window.
  rational window_resolution_ticks = rational(1, 1000);
  /// Ideal codes: every seen beacon is identified and its code adds no angle error (only
  /// sigma_extra remains): the geometry alone, for comparison.
  bool ideal_codes = false;
};

/// Checks a model: >= 1 beacon, codes in range and distinct, finite coordinates, a turret
/// speed, sigma_extra >= 0, 0 < min_p_identify <= 1, resolution > 0. Throws input_error
/// naming the member (param("beacons"), param("sigma_extra_deg"), ...).
void validate(const field_model& model);

/// The evaluation grid: cell centres x0 + i step, y0 + j step over the shape's bounding box,
/// `inside` marking those in the shape. Row j is y0 + j step (y grows upward).
struct field_grid {
  double step_mm = 10;
  double x0 = 0, y0 = 0;
  std::size_t columns = 0, rows = 0;
  std::vector<char> inside;  ///< rows * columns, row-major
  field_point at(std::size_t column, std::size_t row) const {
    return {x0 + static_cast<double>(column) * step_mm, y0 + static_cast<double>(row) * step_mm};
  }
  std::size_t size() const { return columns * rows; }
};

/// Most grid points evaluated in one call.
inline constexpr std::size_t max_field_points = 4'000'000;

/// The grid of cell centres of side `step_mm` covering the shape's bounding box. Throws
/// input_error naming param("grid_mm") unless step > 0, finite, and the grid has at most
/// max_field_points points.
field_grid make_field_grid(const field_shape& shape, double step_mm);

/// Exact identification of every code of the family at the windows the field needs: the
/// identification curve of each code over [lo, hi] (identification.hpp), evaluated exactly at
/// rational windows.
class field_identification {
 public:
  /// REQUIRES: 0 <= lo <= hi (ticks). Throws what compute_identification_curve throws.
  /// Computes the curves of the codes on the model's beacons, or of every code when `all`.
  field_identification(const field_model& model, const rational& lo, const rational& hi,
                       const run_control& control = {}, bool all = false);
  struct value {
    rational p_identify;
    std::optional<rational> variance;  ///< sigma_id^2 in ticks^2, nullopt when P_id = 0
    std::optional<rational> bias;      ///< ticks
  };
  /// Exact P_id(code, W | F) and sigma_id^2(W) at W in [lo, hi]. Above W_id(code | F) and the
  /// code's longest gap every phase identifies and a window one period P longer sees the same
  /// first and last ON instants (er depends on tau mod P, ef on tau + W mod P), so the curve is
  /// computed over one period there (checked: P_id = 1 on it) and longer windows reduced by
  /// whole periods, exactly.
  value at(std::size_t code_index, const rational& window) const;
  const identification_curve& curve(std::size_t code_index) const { return curves_[code_index]; }

  /// The same at W = key * window_resolution_ticks, fast: each piece's polynomials are held
  /// over integers in the key, so P_id >= min_p_identify is decided exactly and sigma_id^2 is
  /// the exact integer fraction rounded to double (numerator and denominator rounded once
  /// each: within 4 ulps). REQUIRES: the window within [lo, hi].
  struct fast_value {
    bool identified = false;  ///< P_id > 0 and P_id >= min_p_identify, exactly
    double p_identify = 0, variance = 0;  ///< variance in ticks^2, 0 when P_id = 0
  };
  fast_value at_key(std::size_t code_index, std::int64_t key) const;

 private:
  struct integer_piece {
    std::int64_t key_to = 0;  // the first key at or beyond the piece's end
    big_int a0, a1, dl;                // L = (a0 + a1 k) / dl
    big_int f0, f1, f2, df;            // S1 = (f0 + f1 k + f2 k^2) / df
    big_int g0, g1, g2, g3, dg;        // S2 = (g0 + ... + g3 k^3) / dg
  };
  std::vector<identification_curve> curves_;
  std::vector<std::vector<integer_piece>> integer_;
  // Windows from `periodic_from_` on (where P_id = 1: at or above W_id(i | F) and the longest
  // gap) have the sums of the window one period shorter, so a curve is computed over one
  // period there and longer windows are reduced into it; period_keys_ = P / resolution
  // (0: no reduction, the curve covers [lo, hi]).
  std::vector<rational> periodic_from_;
  std::vector<std::int64_t> periodic_key_, period_keys_;
  big_int min_num_, min_den_;
};

/// What one beacon contributes at one point.
struct beacon_view {
  double distance_mm = 0;
  double bearing_deg = 0;  ///< atan2(y_b - y, x_b - x), in [0, 360)
  double window_deg = 0;   ///< W(d_b); 0 when not seen
  std::int64_t window_key = 0;  ///< W_b = window_key * window_resolution_ticks, exactly
  double p_identify = 0;   ///< exact P_id rounded once to double
  double variance_rad2 = 0;  ///< exact sigma_id^2 in rad^2 rounded once (0 when P_id = 0)
  bool seen = false;       ///< W_b > 0
  bool identified = false; ///< seen and P_id >= min_p_identify
  bool collides = false;   ///< its window overlaps another seen beacon's
  bool usable() const { return identified && !collides; }
};

/// The 3x3 symmetric pose covariance (x mm, y mm, heading rad): xx, xy, xh, yy, yh, hh.
using pose_covariance = std::array<double, 6>;

/// Sigma = (H^T R^-1 H)^-1 for bearings from `at` to `beacons` with variances `variances`
/// (rad^2, each > 0). nullopt when fewer than 3 beacons or H^T R^-1 H is singular (relative
/// determinant below 1e-12: the point is on a circle through the beacons, or they coincide).
std::optional<pose_covariance> bearing_covariance(field_point at,
                                                  const std::vector<field_point>& beacons,
                                                  const std::vector<double>& variances);

/// Position sigma sqrt(Sxx + Syy) (mm) and heading sigma (deg) of a covariance.
double position_sigma(const pose_covariance& s);
double heading_sigma_deg(const pose_covariance& s);

/// One grid point.
struct field_point_result {
  bool inside = false;
  std::vector<beacon_view> beacons;
  int seen = 0, identified = 0, usable = 0;
  bool collision = false;  ///< some pair of seen beacons collides
  bool fix = false;        ///< >= 3 usable beacons with a non-singular H^T R^-1 H
  pose_covariance covariance{};
  double position_sigma_mm = 0, heading_sigma_deg = 0;  ///< when fix
  /// The error budget: position sigma of the same estimator from the codes' errors alone and
  /// from sigma_extra alone (their variances add up to the total).
  double code_sigma_mm = 0, extra_sigma_mm = 0;
};

/// Percentiles of a map quantity over the points with a fix.
struct field_statistic {
  double worst = 0, median = 0, p95 = 0;
  field_point worst_at;
};

struct field_summary {
  std::size_t points = 0;  ///< grid points inside the field
  std::size_t fix = 0, fewer_than_three = 0, collision = 0;
  double fix_fraction = 0, fewer_than_three_fraction = 0, collision_fraction = 0;
  std::optional<field_statistic> position_sigma_mm, heading_sigma_deg;
  std::optional<field_statistic> code_sigma_mm, extra_sigma_mm;
  double code_share_median = 0;  ///< median over fix points of code variance / total variance
  double code_share_at_worst = 0;
  /// The narrowest and widest W_b over points and seen beacons (deg and exact ticks).
  double window_min_deg = 0, window_max_deg = 0;
  rational window_min_ticks, window_max_ticks;
};

/// The field evaluated on a grid.
struct field_evaluation {
  field_grid grid;
  std::vector<field_point_result> points;  ///< row-major, as grid
  field_summary summary;
  /// The exact identification the map was computed with (the beacons' codes over
  /// [window_min_ticks, window_max_ticks]); empty when no beacon is seen or codes are ideal.
  std::shared_ptr<const field_identification> identification;
  /// Stopped early (run_control::stop): rows not reached count as outside the field, so the
  /// summary covers only the points evaluated.
  bool partial = false;
};

/// The narrowest and the widest W_b over the grid points inside the field and the beacons that
/// see them (W_b > 0 after rounding), as the map computes them: degrees (double) and the exact
/// rounded window in ticks (key * window_resolution_ticks).
struct field_window_span {
  double min_deg = 0, max_deg = 0;
  std::int64_t min_key = 0, max_key = 0;
  rational min_ticks, max_ticks;
};
/// The span of the windows the field needs (geometry only: no identification). nullopt when no
/// beacon is seen anywhere. Throws input_error on a bad model.
std::optional<field_window_span> field_window_range(const field_model& model,
                                                    const field_grid& grid);

/// Evaluates the model on the grid: windows, exact P_id and sigma_id^2, collisions, fix and
/// the pose covariance at every point. Rows run in parallel (oneTBB, control.threads); the
/// result does not depend on the number of threads. Reports progress by rows and stops early
/// on control.stop (the result then says `partial`). Throws input_error on a bad model.
field_evaluation evaluate_field(const field_model& model, const field_grid& grid,
                                const run_control& control = {});

/// The window W(d) in ticks (double) and its exact rounding key, for outputs and tests.
double window_ticks(const field_model& model, double window_deg);
std::int64_t window_key(const field_model& model, double window_deg);
rational window_of_key(const field_model& model, std::int64_t key);

// ---- the Monte Carlo check of the first-order model ---------------------------------------

/// The pose from bearings by ToTal (Pierlot and Van Droogenbroeck 2014): the robot's position
/// from three beacons and the bearings measured from its heading (rad), and the heading.
/// nullopt when the three bearings do not fix a point (the robot on their circle).
std::optional<std::array<double, 3>> total_pose(const std::array<field_point, 3>& beacons,
                                                const std::array<double, 3>& bearings_rad);

/// The pose by Gauss-Newton least squares on the bearings weighted by 1 / variances, from
/// `start` (x, y, heading rad). nullopt when the normal equations become singular or it does
/// not converge in 50 iterations.
std::optional<std::array<double, 3>> least_squares_pose(const std::vector<field_point>& beacons,
                                                        const std::vector<double>& bearings_rad,
                                                        const std::vector<double>& variances,
                                                        std::array<double, 3> start);

/// The angle error e = (er + ef) / 2 (ticks) of the window [tau, tau + window] of `c`, exactly
/// from its runs: er the first ON instant in the window minus tau, ef the last ON instant minus
/// (tau + window). nullopt when the window sees no ON time.
std::optional<rational> window_angle_error(const code& c, const rational& tau,
                                           const rational& window);

/// One point of the Monte Carlo run.
struct monte_carlo_point {
  std::size_t kept = 0;  ///< draws where every usable beacon's window identified it
  pose_covariance covariance{};  ///< sample covariance of the solved poses (mm, rad)
  double position_sigma_mm = 0, heading_sigma_deg = 0;
  /// Whether the trace of the sample position covariance lies within 1.96 of its standard
  /// errors (estimated from the draws) of Sigma's.
  bool within_interval = false;
};

struct field_monte_carlo {
  std::size_t draws = 0;
  std::uint64_t seed = 0;
  std::vector<monte_carlo_point> points;  ///< as the grid; filled where the map has a fix
  std::size_t compared = 0;  ///< fix points with at least 10 kept draws
  /// Over the compared points: the ratio of the sample position sigma to Sigma's, its median
  /// and extremes, and the fraction of points where the sample variance lies within the 95%
  /// interval (monte_carlo_point::within_interval).
  double ratio_median = 0, ratio_min = 0, ratio_max = 0, within_interval = 0;
  bool partial = false;  ///< stopped early (run_control::stop): some fix points not drawn
};

/// Throws input_error naming param("monte_carlo") unless 2 <= draws <= 10^8: what
/// monte_carlo_field takes, checkable before the map is computed.
void check_monte_carlo_draws(std::size_t draws);

/// Per fix point of `map`, `draws` times: each usable beacon's phase uniform in [0, P) (a
/// 53-bit rational fraction of the period, from a generator seeded by (seed, point index)),
/// its window decoded exactly (decode(observe_window)) and the exact angle error of that
/// phase taken; draws where each of those beacons is identified are kept, the pose solved
/// (ToTal for three beacons, Gauss-Newton for more, sigma_extra added as Gaussian noise from
/// the same generator) and the sample covariance formed. Deterministic for a seed and any
/// thread count. REQUIRES: draws >= 2 (input_error naming param("monte_carlo")).
field_monte_carlo monte_carlo_field(const field_model& model, const field_evaluation& map,
                                    std::size_t draws, std::uint64_t seed,
                                    const run_control& control = {});

// ---- assignment of codes to beacons ------------------------------------------------------

/// Most beacons `assign_field_codes` takes (branch and bound over permutations).
inline constexpr std::size_t max_assign_beacons = 8;

struct field_assignment {
  std::vector<std::size_t> codes;  ///< the best: code index per beacon
  std::size_t covered = 0;         ///< grid points with a fix
  double worst_sigma_mm = 0;       ///< worst position sigma over them
  std::vector<std::size_t> file_codes;  ///< the model's own assignment, and its scores
  std::size_t file_covered = 0;
  double file_worst_sigma_mm = 0;
  std::size_t points = 0;  ///< grid points inside the field
  std::uint64_t nodes = 0, leaves = 0, pruned = 0, assignments = 0;  ///< assignments: n!/(n-k)!
  /// Stopped early (run_control::stop): `codes` is the best complete assignment scored so
  /// far (the file's own when none was), not proven optimal.
  bool partial = false;
};

/// The assignment of distinct codes of the family to the beacons that maximises the number of
/// grid points with a fix, then minimises the worst position sigma over them (ties: the first
/// in lexicographic order of code indices). Exact over all assignments: depth-first branch and
/// bound, pruning a partial assignment when an upper bound on its coverage (every unassigned
/// beacon identified wherever some unused code would be, with the least variance of those
/// codes) is below the best, or equal to it with a lower bound on the worst sigma (the least
/// sigma of that optimistic bound, over the points every completion covers) not below the
/// best. Reports progress by leaves scored and stops early on control.stop (`partial`).
/// REQUIRES: at most max_assign_beacons beacons and no more beacons than codes
/// (input_error naming param("beacons")).
field_assignment assign_field_codes(const field_model& model, const field_grid& grid,
                                    const run_control& control = {});

}  // namespace beams
