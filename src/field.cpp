// The field (docs/field.md): windows, exact identification, collisions and the pose covariance
// at every point of a grid.
//
// Per point p and beacon b: d_b, theta_b = atan2(y_b - y, x_b - x), W_b = W(d_b) (doubles: the
// geometry), rounded to a multiple of the model's window resolution to give an exact rational
// window, at which P_id(b, W_b | F) and sigma_id^2(W_b) are exact (the identification curve of
// the code, identification.hpp). Two seen beacons collide when |theta_b - theta_c| <
// (W_b + W_c) / 2 (mod 360). The pose covariance is Sigma = (H^T R^-1 H)^-1 with rows
// h_b = [(y_b - y)/d^2, -(x_b - x)/d^2, -1] and R = diag(sigma_id^2 + sigma_extra^2), by the
// closed-form inverse of a symmetric 3x3 matrix.
#include "beams/field.hpp"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <utility>

#include "beams/error.hpp"
#include "parallel.hpp"

namespace beams {

namespace {

bool finite(double v) { return std::isfinite(v); }

std::string number(double v) { return fmt::format("{}", v); }

// The symmetric 3x3 matrix (a b c; b d e; c e f) as {a, b, c, d, e, f}.
using sym3 = std::array<double, 6>;

void add_outer(sym3& m, const std::array<double, 3>& h, double w) {
  m[0] += w * h[0] * h[0];
  m[1] += w * h[0] * h[1];
  m[2] += w * h[0] * h[2];
  m[3] += w * h[1] * h[1];
  m[4] += w * h[1] * h[2];
  m[5] += w * h[2] * h[2];
}

// The inverse, or nullopt when the determinant is below 1e-12 of the diagonal's product.
std::optional<sym3> inverse(const sym3& m) {
  const double a = m[0], b = m[1], c = m[2], d = m[3], e = m[4], f = m[5];
  const double A = d * f - e * e, B = c * e - b * f, C = b * e - c * d;
  const double det = a * A + b * B + c * C;
  const double scale = std::fabs(a * d * f);
  if (!(det > 1e-12 * scale) || !finite(det)) return std::nullopt;
  const double D = a * f - c * c, E = b * c - a * e, F = a * d - b * b;
  return sym3{A / det, B / det, C / det, D / det, E / det, F / det};
}

// S M S for symmetric S and M.
sym3 sandwich(const sym3& s, const sym3& m) {
  auto full = [](const sym3& x) {
    return std::array<std::array<double, 3>, 3>{
        {{x[0], x[1], x[2]}, {x[1], x[3], x[4]}, {x[2], x[4], x[5]}}};
  };
  const auto S = full(s), M = full(m);
  std::array<std::array<double, 3>, 3> t{}, r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) t[i][j] += S[i][k] * M[k][j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[i][j] += t[i][k] * S[k][j];
  return sym3{r[0][0], r[0][1], r[0][2], r[1][1], r[1][2], r[2][2]};
}

std::array<double, 3> bearing_row(field_point at, field_point beacon) {
  const double dx = beacon.x - at.x, dy = beacon.y - at.y;
  const double d2 = dx * dx + dy * dy;
  return {dy / d2, -dx / d2, -1.0};
}

// The angular distance between two bearings, in [0, 180].
double angle_apart(double a, double b) {
  double d = std::fmod(std::fabs(a - b), 360.0);
  return d > 180 ? 360 - d : d;
}

double percentile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const double pos = q * static_cast<double>(values.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

// Runs `body(row)` for every row, in parallel within the control's thread limit.
template <class Body>
void for_each_row(std::size_t rows, const run_control& control, const Body& body) {
  auto loop = [&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rows),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t j = r.begin(); j < r.end(); ++j) body(j);
                      });
  };
  detail::with_worker_limit(control, loop);
}

}  // namespace

// ---- shape -------------------------------------------------------------------------------

field_shape field_shape::rectangle(double width, double height) {
  if (!finite(width) || width <= 0)
    throw input_error(fmt::format("invalid {} '{}': must be > 0 mm", param("width_mm"), number(width)));
  if (!finite(height) || height <= 0)
    throw input_error(
        fmt::format("invalid {} '{}': must be > 0 mm", param("height_mm"), number(height)));
  field_shape s = polygon({{0, 0}, {width, 0}, {width, height}, {0, height}});
  s.rectangle_ = true;
  return s;
}

field_shape field_shape::polygon(std::vector<field_point> corners) {
  if (corners.size() < 3)
    throw input_error(fmt::format("invalid {}: {} corners, a polygon needs at least 3",
                                  param("polygon_mm"), corners.size()));
  for (const field_point& p : corners)
    if (!finite(p.x) || !finite(p.y) || std::fabs(p.x) > 1e9 || std::fabs(p.y) > 1e9)
      throw input_error(fmt::format("invalid {}: corner ({}, {}) is not a finite mm coordinate "
                                    "within 1e9",
                                    param("polygon_mm"), number(p.x), number(p.y)));
  field_shape s;
  s.corners_ = std::move(corners);
  s.min_x_ = s.max_x_ = s.corners_[0].x;
  s.min_y_ = s.max_y_ = s.corners_[0].y;
  for (const field_point& p : s.corners_) {
    s.min_x_ = std::min(s.min_x_, p.x);
    s.max_x_ = std::max(s.max_x_, p.x);
    s.min_y_ = std::min(s.min_y_, p.y);
    s.max_y_ = std::max(s.max_y_, p.y);
  }
  if (!(s.area() > 0))
    throw input_error(fmt::format("invalid {}: the polygon has zero area", param("polygon_mm")));
  return s;
}

bool field_shape::contains(field_point p) const {
  bool in = false;
  for (std::size_t i = 0, j = corners_.size() - 1; i < corners_.size(); j = i++) {
    const field_point a = corners_[i], b = corners_[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
      in = !in;
  }
  return in;
}

double field_shape::area() const {
  double twice = 0;
  for (std::size_t i = 0, j = corners_.size() - 1; i < corners_.size(); j = i++)
    twice += corners_[j].x * corners_[i].y - corners_[i].x * corners_[j].y;
  return std::fabs(twice) / 2;
}

// ---- window law --------------------------------------------------------------------------

window_law window_law::table(std::vector<calibration_point> rows) {
  if (rows.size() < 2)
    throw input_error(fmt::format("invalid {}: {} rows, at least 2 (distance mm, window deg) needed",
                                  param("window_table"), rows.size()));
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const calibration_point& r = rows[k];
    if (!finite(r.distance_mm) || r.distance_mm <= 0 || !finite(r.window_deg) ||
        r.window_deg <= 0 || r.window_deg > 360)
      throw input_error(fmt::format(
          "invalid {} row {}: ({}, {}): distance must be > 0 mm, window in (0, 360] deg",
          param("window_table"), k + 1, number(r.distance_mm), number(r.window_deg)));
    if (k > 0 && !(r.distance_mm > rows[k - 1].distance_mm))
      throw input_error(fmt::format("invalid {} row {}: distance {} mm is not above the previous {}",
                                    param("window_table"), k + 1, number(r.distance_mm),
                                    number(rows[k - 1].distance_mm)));
    if (k > 0 && r.window_deg > rows[k - 1].window_deg)
      throw input_error(fmt::format(
          "invalid {} row {}: window {} deg is above the previous {} (windows must not grow "
          "with distance)",
          param("window_table"), k + 1, number(r.window_deg), number(rows[k - 1].window_deg)));
  }
  window_law law;
  law.rows_ = std::move(rows);
  return law;
}

window_law window_law::gaussian(double w_ref, double d_ref, double d_max) {
  if (!finite(w_ref) || w_ref <= 0 || w_ref > 360)
    throw input_error(
        fmt::format("invalid {} '{}': must be in (0, 360] deg", param("w_ref_deg"), number(w_ref)));
  if (!finite(d_ref) || d_ref <= 0)
    throw input_error(
        fmt::format("invalid {} '{}': must be > 0 mm", param("d_ref_mm"), number(d_ref)));
  if (!finite(d_max) || d_max <= d_ref)
    throw input_error(fmt::format("invalid {} '{}': must be above {} = {} mm", param("d_max_mm"),
                                  number(d_max), param("d_ref_mm"), number(d_ref)));
  window_law law;
  law.w_ref_ = w_ref;
  law.d_ref_ = d_ref;
  law.d_max_ = d_max;
  return law;
}

double window_law::window_deg(double d) const {
  if (!(d > 0)) return 360;
  if (!rows_.empty()) {
    if (d <= rows_.front().distance_mm) return rows_.front().window_deg;
    if (d > rows_.back().distance_mm) return 0;
    auto it = std::lower_bound(rows_.begin(), rows_.end(), d,
                               [](const calibration_point& r, double v) { return r.distance_mm < v; });
    const calibration_point& b = *it;
    const calibration_point& a = *(it - 1);
    const double t = (d - a.distance_mm) / (b.distance_mm - a.distance_mm);
    return a.window_deg + t * (b.window_deg - a.window_deg);
  }
  if (d >= d_max_) return 0;
  const double w = w_ref_ * std::sqrt(std::log(d_max_ / d) / std::log(d_max_ / d_ref_));
  return std::min(w, 360.0);
}

// ---- model -------------------------------------------------------------------------------

void validate(const field_model& m) {
  if (m.beacons.empty()) throw input_error(fmt::format("invalid {}: no beacon", param("beacons")));
  if (m.family.empty()) throw input_error(fmt::format("invalid {}: no code", param("family")));
  std::set<std::size_t> used;
  for (std::size_t k = 0; k < m.beacons.size(); ++k) {
    const field_beacon& b = m.beacons[k];
    if (!finite(b.at.x) || !finite(b.at.y) || std::fabs(b.at.x) > 1e9 || std::fabs(b.at.y) > 1e9)
      throw input_error(fmt::format("invalid {} '{}': position ({}, {}) is not a finite mm "
                                    "coordinate within 1e9",
                                    param("beacons"), b.name, number(b.at.x), number(b.at.y)));
    if (b.code >= m.family.size())
      throw input_error(fmt::format("invalid {} '{}': code {} is not in the family of {}",
                                    param("beacons"), b.name, b.code, m.family.size()));
    if (!used.insert(b.code).second)
      throw input_error(fmt::format("invalid {} '{}': its code is already on another beacon (the "
                                    "receiver could not tell them apart)",
                                    param("beacons"), b.name));
  }
  if (!m.units.has_degrees())
    throw input_error(fmt::format("invalid {}: the field needs a turret speed (windows are in "
                                  "degrees)",
                                  param("turret")));
  if (!finite(m.sigma_extra_deg) || m.sigma_extra_deg < 0)
    throw input_error(fmt::format("invalid {} '{}': must be >= 0 deg", param("sigma_extra_deg"),
                                  number(m.sigma_extra_deg)));
  if (m.min_p_identify <= 0 || m.min_p_identify > 1)
    throw input_error(fmt::format("invalid {} '{}': must be in (0, 1]", param("min_p_identify"),
                                  to_string(m.min_p_identify)));
  if (m.window_resolution_ticks <= 0)
    throw input_error(fmt::format("invalid {} '{}': must be > 0 ticks",
                                  param("window_resolution_ticks"),
                                  to_string(m.window_resolution_ticks)));
}

field_grid make_field_grid(const field_shape& shape, double step) {
  if (!finite(step) || step <= 0)
    throw input_error(fmt::format("invalid {} '{}': must be > 0 mm", param("grid_mm"), number(step)));
  const double w = shape.max_x() - shape.min_x(), h = shape.max_y() - shape.min_y();
  const double columns = std::ceil(w / step), rows = std::ceil(h / step);
  if (columns * rows > static_cast<double>(max_field_points))
    throw input_error(fmt::format("invalid {} '{}': the grid would have {:.0f} x {:.0f} points, "
                                  "more than {}",
                                  param("grid_mm"), number(step), columns, rows, max_field_points));
  field_grid g;
  g.step_mm = step;
  g.columns = std::max<std::size_t>(1, static_cast<std::size_t>(columns));
  g.rows = std::max<std::size_t>(1, static_cast<std::size_t>(rows));
  // Centre the cells on the bounding box (a 3000 mm side at 10 mm: 5, 15, ..., 2995).
  g.x0 = shape.min_x() + (w - static_cast<double>(g.columns - 1) * step) / 2;
  g.y0 = shape.min_y() + (h - static_cast<double>(g.rows - 1) * step) / 2;
  g.inside.resize(g.size());
  for (std::size_t j = 0; j < g.rows; ++j)
    for (std::size_t i = 0; i < g.columns; ++i)
      g.inside[j * g.columns + i] = shape.is_rectangle() || shape.contains(g.at(i, j));
  return g;
}

double window_ticks(const field_model& m, double deg) {
  return deg / to_double(m.units.degrees_per_tick("the field's windows"));
}

namespace {

// The model's conversion factors as doubles, taken once per map (the same operations as
// window_ticks and window_key, so the keys are the same bits).
struct key_scale {
  double degrees_per_tick, resolution;
  explicit key_scale(const field_model& m)
      : degrees_per_tick(to_double(m.units.degrees_per_tick("the field's windows"))),
        resolution(to_double(m.window_resolution_ticks)) {}
};

std::int64_t scaled_key(const key_scale& scale, double deg) {
  const double t = deg / scale.degrees_per_tick / scale.resolution;
  if (!(t < 9e15))
    throw input_error(fmt::format("invalid {}: window {} deg is {} resolution steps, too many",
                                  param("window_resolution_ticks"), number(deg), number(t)));
  return std::llround(t);
}

}  // namespace

std::int64_t window_key(const field_model& m, double deg) {
  return scaled_key(key_scale(m), deg);
}

rational window_of_key(const field_model& m, std::int64_t key) {
  return rational(key) * m.window_resolution_ticks;
}

// ---- exact identification ----------------------------------------------------------------

field_identification::field_identification(const field_model& m, const rational& lo,
                                           const rational& hi, const run_control& control,
                                           bool all) {
  curves_.resize(m.family.size());
  std::vector<char> needed(m.family.size(), all ? 1 : 0);
  for (const field_beacon& b : m.beacons) needed[b.code] = 1;
  integer_.resize(m.family.size());
  min_num_ = numerator(m.min_p_identify);
  min_den_ = denominator(m.min_p_identify);
  const rational r = m.window_resolution_ticks;
  periodic_from_.resize(m.family.size());
  periodic_key_.assign(m.family.size(), 0);
  period_keys_.assign(m.family.size(), 0);
  for_each_row(m.family.size(), control, [&](std::size_t c) {
    // A stopped map skips the curves not started (evaluate_field then skips every row); the
    // assignment's curves of every code are always completed.
    if (!needed[c] || (!all && control.stopped())) return;
    // Above W_id(c | F) and the longest gap, the sums repeat with the period: compute one
    // period there when the range is longer, and check P_id = 1 on it (else the whole range).
    const rational period(m.family[c].period());
    const rational keys_per_period = period / r;
    bool periodic = false;
    if (denominator(keys_per_period) == 1 && hi - lo > period) {
      if (const std::optional<rational> w_id = identification_window(m.family, c, m.timing)) {
        rational start = std::max(lo, std::max(*w_id, rational(m.family[c].longest_gap())));
        big_int first_key = floor(start / r);
        if (rational(first_key) * r < start) first_key += 1;
        start = rational(first_key) * r;
        if (start + period < hi) {
          curves_[c] = compute_identification_curve(m.family, c, lo, start + period, m.timing);
          periodic = std::all_of(curves_[c].pieces.begin(), curves_[c].pieces.end(),
                                 [&](const identification_piece& p) {
                                   return p.to <= start ||
                                          (p.length[1] == 0 && p.length[0] == period);
                                 });
          if (periodic) {
            periodic_from_[c] = start;
            periodic_key_[c] = static_cast<std::int64_t>(first_key);
            period_keys_[c] = static_cast<std::int64_t>(numerator(keys_per_period));
          }
        }
      }
    }
    if (!periodic) curves_[c] = compute_identification_curve(m.family, c, lo, hi, m.timing);
    // Each piece in the key k (W = k r): a polynomial with rational coefficients c_i r^i, put
    // over one integer denominator.
    for (const identification_piece& p : curves_[c].pieces) {
      integer_piece q;
      const rational end = p.to / r;
      big_int e = floor(end);
      if (rational(e) < end) e += 1;
      q.key_to = e > big_int(std::numeric_limits<std::int64_t>::max())
                     ? std::numeric_limits<std::int64_t>::max()
                     : static_cast<std::int64_t>(e);
      auto over = [&](std::vector<rational> coefficients, big_int& d) {
        rational power = 1;
        for (rational& x : coefficients) x *= power, power *= r;
        d = 1;
        for (const rational& x : coefficients) d = boost::multiprecision::lcm(d, denominator(x));
        std::vector<big_int> out;
        for (const rational& x : coefficients) out.push_back(numerator(x) * (d / denominator(x)));
        return out;
      };
      const auto l = over({p.length[0], p.length[1]}, q.dl);
      q.a0 = l[0], q.a1 = l[1];
      const auto f = over({p.first[0], p.first[1], p.first[2]}, q.df);
      q.f0 = f[0], q.f1 = f[1], q.f2 = f[2];
      const auto g = over({p.second[0], p.second[1], p.second[2], p.second[3]}, q.dg);
      q.g0 = g[0], q.g1 = g[1], q.g2 = g[2], q.g3 = g[3];
      // The period joins L's denominator: P_id = (a0 + a1 k) / (dl P).
      integer_[c].push_back(std::move(q));
    }
  });
}

field_identification::fast_value field_identification::at_key(std::size_t c,
                                                              std::int64_t key) const {
  if (period_keys_[c] > 0 && key >= periodic_key_[c] + period_keys_[c])
    key = periodic_key_[c] + (key - periodic_key_[c]) % period_keys_[c];
  const std::vector<integer_piece>& pieces = integer_[c];
  auto it = std::upper_bound(pieces.begin(), pieces.end(), key,
                             [](std::int64_t k, const integer_piece& p) { return k < p.key_to; });
  if (it == pieces.end()) --it;
  const integer_piece& p = *it;
  const big_int k(key);
  const big_int a = p.a0 + p.a1 * k;
  fast_value v;
  if (a <= 0) return v;
  const big_int dlp = p.dl * big_int(curves_[c].period);
  v.p_identify = a.convert_to<double>() / dlp.convert_to<double>();
  v.identified = a * min_den_ >= min_num_ * dlp;
  const big_int f = p.f0 + k * (p.f1 + k * p.f2);
  const big_int g = p.g0 + k * (p.g1 + k * (p.g2 + k * p.g3));
  // sigma^2 = S2/L - (S1/L)^2 = (g dl df^2 a - f^2 dl^2 dg) / (dg df^2 a^2).
  const big_int df2 = p.df * p.df;
  const big_int num = g * p.dl * df2 * a - f * f * p.dl * p.dl * p.dg;
  const big_int den = p.dg * df2 * a * a;
  v.variance = num.convert_to<double>() / den.convert_to<double>();
  return v;
}

field_identification::value field_identification::at(std::size_t c, const rational& given) const {
  const identification_curve& curve = curves_[c];
  rational w = given;
  if (period_keys_[c] > 0 && w > curve.to) {
    const rational period = curve.period;
    w -= rational(floor((w - periodic_from_[c]) / period)) * period;
  }
  if (curve.pieces.empty() || w < curve.from || w > curve.to)
    throw std::logic_error("field_identification: window outside the computed range");
  // The piece [from, to) holding w (the last piece also holds its end), by bisection.
  auto it = std::upper_bound(curve.pieces.begin(), curve.pieces.end(), w,
                             [](const rational& v, const identification_piece& p) { return v < p.to; });
  if (it == curve.pieces.end()) --it;
  const identification_piece& p = *it;
  value v;
  const rational len = p.length[0] + p.length[1] * w;
  v.p_identify = len / curve.period;
  if (len > 0) {
    const rational s1 = p.first[0] + w * (p.first[1] + w * p.first[2]);
    const rational s2 = p.second[0] + w * (p.second[1] + w * (p.second[2] + w * p.second[3]));
    const rational mean = s1 / len;
    v.bias = mean;
    v.variance = s2 / len - mean * mean;
  }
  return v;
}

// ---- pose covariance ---------------------------------------------------------------------

std::optional<pose_covariance> bearing_covariance(field_point at,
                                                  const std::vector<field_point>& beacons,
                                                  const std::vector<double>& variances) {
  if (beacons.size() < 3) return std::nullopt;
  sym3 info{};
  for (std::size_t k = 0; k < beacons.size(); ++k)
    add_outer(info, bearing_row(at, beacons[k]), 1 / variances[k]);
  return inverse(info);
}

double position_sigma(const pose_covariance& s) { return std::sqrt(std::max(0.0, s[0] + s[3])); }

double heading_sigma_deg(const pose_covariance& s) {
  return std::sqrt(std::max(0.0, s[5])) * 180 / std::numbers::pi;
}

// ---- the map -----------------------------------------------------------------------------

namespace {

// The geometry of one beacon from one point: distance, bearing, W(d) and its rounding key.
beacon_view view_of(const field_model& m, const key_scale& scale, field_point p,
                    field_point beacon) {
  beacon_view v;
  const double dx = beacon.x - p.x, dy = beacon.y - p.y;
  v.distance_mm = std::hypot(dx, dy);
  double theta = std::atan2(dy, dx) * 180 / std::numbers::pi;
  if (theta < 0) theta += 360;
  v.bearing_deg = theta >= 360 ? 0 : theta;
  if (v.distance_mm > 0) {
    v.window_deg = m.law.window_deg(v.distance_mm);
    v.window_key = v.window_deg > 0 ? scaled_key(scale, v.window_deg) : 0;
  }
  v.seen = v.window_key > 0;
  return v;
}

}  // namespace

std::optional<field_window_span> field_window_range(const field_model& m, const field_grid& grid) {
  validate(m);
  const key_scale scale(m);
  std::optional<field_window_span> span;
  for (std::size_t j = 0; j < grid.rows; ++j)
    for (std::size_t i = 0; i < grid.columns; ++i) {
      if (!grid.inside[j * grid.columns + i]) continue;
      for (const field_beacon& b : m.beacons) {
        const beacon_view v = view_of(m, scale, grid.at(i, j), b.at);
        if (!v.seen) continue;
        if (!span) {  // the exact ends are set from the keys below
          span.emplace();
          span->min_deg = span->max_deg = v.window_deg;
          span->min_key = span->max_key = v.window_key;
        }
        if (v.window_key < span->min_key) span->min_key = v.window_key, span->min_deg = v.window_deg;
        if (v.window_key > span->max_key) span->max_key = v.window_key, span->max_deg = v.window_deg;
      }
    }
  if (span) {
    span->min_ticks = window_of_key(m, span->min_key);
    span->max_ticks = window_of_key(m, span->max_key);
  }
  return span;
}

field_evaluation evaluate_field(const field_model& m, const field_grid& grid,
                                const run_control& control) {
  validate(m);
  field_evaluation out;
  out.grid = grid;
  out.points.resize(grid.size());
  const std::size_t nb = m.beacons.size();
  const double rad_per_tick =
      to_double(m.units.degrees_per_tick("the field's windows")) * std::numbers::pi / 180;
  const double extra_rad = m.sigma_extra_deg * std::numbers::pi / 180;
  const double extra2 = extra_rad * extra_rad;

  // Pass 1: geometry and windows.
  progress_meter meter(control, "field map rows", 2 * grid.rows);
  const key_scale scale(m);
  std::atomic<bool> stopped{false};
  for_each_row(grid.rows, control, [&](std::size_t j) {
    if (control.stopped()) {
      stopped.store(true);
      return;  // the row's points stay outside: the summary covers the points done
    }
    for (std::size_t i = 0; i < grid.columns; ++i) {
      field_point_result& r = out.points[j * grid.columns + i];
      r.inside = grid.inside[j * grid.columns + i] != 0;
      if (!r.inside) continue;
      const field_point p = grid.at(i, j);
      r.beacons.resize(nb);
      for (std::size_t b = 0; b < nb; ++b) r.beacons[b] = view_of(m, scale, p, m.beacons[b].at);
    }
    meter.add();
  });

  // The window range the field needs, and the exact identification over it.
  std::int64_t lo = std::numeric_limits<std::int64_t>::max(), hi = 0;
  double lo_deg = 0, hi_deg = 0;
  for (const field_point_result& r : out.points)
    for (const beacon_view& v : r.beacons)
      if (v.seen) {
        if (v.window_key < lo) lo = v.window_key, lo_deg = v.window_deg;
        if (v.window_key > hi) hi = v.window_key, hi_deg = v.window_deg;
      }
  std::shared_ptr<const field_identification> ident;
  if (hi > 0) {
    if (!m.ideal_codes)
      ident = std::make_shared<const field_identification>(m, window_of_key(m, lo),
                                                           window_of_key(m, hi), control);
    out.identification = ident;
    out.summary.window_min_deg = lo_deg;
    out.summary.window_max_deg = hi_deg;
    out.summary.window_min_ticks = window_of_key(m, lo);
    out.summary.window_max_ticks = window_of_key(m, hi);
  }

  // Pass 2: identification, collisions, fix and covariance.
  for_each_row(grid.rows, control, [&](std::size_t j) {
    std::vector<field_point> at;
    std::vector<double> var, code_var;
    const bool skip = control.stopped();
    if (skip) stopped.store(true);
    for (std::size_t i = 0; i < grid.columns; ++i) {
      field_point_result& r = out.points[j * grid.columns + i];
      if (skip) r.inside = false;  // not evaluated
      if (!r.inside) continue;
      const field_point p = grid.at(i, j);
      for (std::size_t b = 0; b < nb; ++b) {
        beacon_view& v = r.beacons[b];
        if (!v.seen) continue;
        ++r.seen;
        if (m.ideal_codes) {
          v.p_identify = 1;
          v.identified = true;
          ++r.identified;
          continue;
        }
        const field_identification::fast_value e = ident->at_key(m.beacons[b].code, v.window_key);
        v.p_identify = e.p_identify;
        v.variance_rad2 = e.variance * rad_per_tick * rad_per_tick;
        v.identified = e.identified;
        if (v.identified) ++r.identified;
      }
      for (std::size_t b = 0; b < nb; ++b)
        for (std::size_t c = b + 1; c < nb; ++c) {
          beacon_view &u = r.beacons[b], &v = r.beacons[c];
          if (!u.seen || !v.seen) continue;
          if (angle_apart(u.bearing_deg, v.bearing_deg) < (u.window_deg + v.window_deg) / 2) {
            u.collides = v.collides = true;
            r.collision = true;
          }
        }
      at.clear();
      var.clear();
      code_var.clear();
      for (std::size_t b = 0; b < nb; ++b) {
        const beacon_view& v = r.beacons[b];
        if (!v.usable()) continue;
        ++r.usable;
        at.push_back(m.beacons[b].at);
        var.push_back(v.variance_rad2 + extra2);
        code_var.push_back(v.variance_rad2);
      }
      if (r.usable < 3) continue;
      // A zero total variance (ideal code, no extra noise) makes the bearing exact: the
      // covariance is then taken in the limit of a tiny variance, 1e-30 rad^2.
      for (double& s : var) s = std::max(s, 1e-30);
      const std::optional<pose_covariance> s = bearing_covariance(p, at, var);
      if (!s) continue;
      r.fix = true;
      r.covariance = *s;
      r.position_sigma_mm = position_sigma(*s);
      r.heading_sigma_deg = heading_sigma_deg(*s);
      // The budget: the estimator's gain K = Sigma H^T R^-1 applied to each source,
      // K R_code K^T = Sigma (sum c_b / s_b^4 h h^T) Sigma.
      sym3 mc{}, me{};
      for (std::size_t k = 0; k < at.size(); ++k) {
        const auto h = bearing_row(p, at[k]);
        add_outer(mc, h, code_var[k] / (var[k] * var[k]));
        add_outer(me, h, extra2 / (var[k] * var[k]));
      }
      const sym3 sc = sandwich(*s, mc), se = sandwich(*s, me);
      r.code_sigma_mm = std::sqrt(std::max(0.0, sc[0] + sc[3]));
      r.extra_sigma_mm = std::sqrt(std::max(0.0, se[0] + se[3]));
    }
    if (!skip) meter.add();
  });
  out.partial = stopped.load();

  // Summary.
  field_summary& s = out.summary;
  std::vector<double> pos, head, code_s, extra_s, share;
  auto stat = [&](const std::vector<double>& values,
                  auto member) -> std::optional<field_statistic> {
    if (values.empty()) return std::nullopt;
    field_statistic st;
    st.median = percentile(values, 0.5);
    st.p95 = percentile(values, 0.95);
    st.worst = -1;
    for (std::size_t k = 0; k < out.points.size(); ++k) {
      const field_point_result& r = out.points[k];
      if (r.fix && r.*member > st.worst) {
        st.worst = r.*member;
        st.worst_at = grid.at(k % grid.columns, k / grid.columns);
      }
    }
    return st;
  };
  std::size_t worst_index = 0;
  double worst = -1;
  for (std::size_t k = 0; k < out.points.size(); ++k) {
    const field_point_result& r = out.points[k];
    if (!r.inside) continue;
    ++s.points;
    if (r.identified < 3) ++s.fewer_than_three;
    if (r.collision) ++s.collision;
    if (!r.fix) continue;
    ++s.fix;
    pos.push_back(r.position_sigma_mm);
    head.push_back(r.heading_sigma_deg);
    code_s.push_back(r.code_sigma_mm);
    extra_s.push_back(r.extra_sigma_mm);
    const double total = r.position_sigma_mm * r.position_sigma_mm;
    share.push_back(total > 0 ? r.code_sigma_mm * r.code_sigma_mm / total : 0);
    if (r.position_sigma_mm > worst) worst = r.position_sigma_mm, worst_index = share.size() - 1;
  }
  if (s.points > 0) {
    const double n = static_cast<double>(s.points);
    s.fix_fraction = static_cast<double>(s.fix) / n;
    s.fewer_than_three_fraction = static_cast<double>(s.fewer_than_three) / n;
    s.collision_fraction = static_cast<double>(s.collision) / n;
  }
  s.position_sigma_mm = stat(pos, &field_point_result::position_sigma_mm);
  s.heading_sigma_deg = stat(head, &field_point_result::heading_sigma_deg);
  s.code_sigma_mm = stat(code_s, &field_point_result::code_sigma_mm);
  s.extra_sigma_mm = stat(extra_s, &field_point_result::extra_sigma_mm);
  if (!share.empty()) {
    s.code_share_median = percentile(share, 0.5);
    s.code_share_at_worst = share[worst_index];
  }
  return out;
}

// ---- Monte Carlo -------------------------------------------------------------------------

namespace {

// SplitMix64 (Steele, Lea and Flood 2014): a small generator whose output is the same on every
// platform, seeded per point so that the result does not depend on the thread schedule.
struct splitmix {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double gaussian() {  // Box-Muller
    const double u = 1 - uniform(), v = uniform();
    return std::sqrt(-2 * std::log(u)) * std::cos(2 * std::numbers::pi * v);
  }
};

double wrap_pi(double a) {
  a = std::fmod(a + std::numbers::pi, 2 * std::numbers::pi);
  if (a < 0) a += 2 * std::numbers::pi;
  return a - std::numbers::pi;
}

}  // namespace

std::optional<rational> window_angle_error(const code& c, const rational& tau,
                                           const rational& window) {
  // ON intervals of one period, relative to the code's origin.
  std::vector<std::pair<ticks, ticks>> on;
  ticks t = 0;
  for (const run& r : c.runs()) {
    if (r.on) on.push_back({t, t + r.duration});
    t += r.duration;
  }
  const rational period(c.period());
  auto split = [&](const rational& x, rational& base, rational& in) {
    const rational rel = x - c.origin();
    base = rational(floor(rel / period)) * period + c.origin();
    in = x - base;
  };
  rational base, in;
  // The first ON instant at or after tau.
  split(tau, base, in);
  std::optional<rational> first;
  for (const auto& [s, e] : on)
    if (rational(e) > in) {
      first = base + (in > s ? in : rational(s));
      break;
    }
  if (!first) first = base + period + on.front().first;
  const rational end = tau + window;
  if (!(*first < end)) return std::nullopt;
  // The last ON instant at or before tau + W.
  split(end, base, in);
  std::optional<rational> last;
  for (auto it = on.rbegin(); it != on.rend(); ++it)
    if (rational(it->first) < in) {
      last = base + (in < it->second ? in : rational(it->second));
      break;
    }
  if (!last) last = base - period + on.back().second;
  return ((*first - tau) + (*last - end)) / 2;
}

std::optional<std::array<double, 3>> total_pose(const std::array<field_point, 3>& b,
                                                const std::array<double, 3>& alpha) {
  // ToTal (Pierlot and Van Droogenbroeck, IEEE T-RO 30(1), 2014), with beacon 2 as origin.
  const double x1 = b[0].x - b[1].x, y1 = b[0].y - b[1].y;
  const double x3 = b[2].x - b[1].x, y3 = b[2].y - b[1].y;
  const double s12 = std::sin(alpha[1] - alpha[0]), s23 = std::sin(alpha[2] - alpha[1]);
  if (std::fabs(s12) < 1e-15 || std::fabs(s23) < 1e-15) return std::nullopt;
  const double t12 = std::cos(alpha[1] - alpha[0]) / s12;
  const double t23 = std::cos(alpha[2] - alpha[1]) / s23;
  const double denom = t12 + t23;
  if (std::fabs(denom) < 1e-15) return std::nullopt;
  const double t31 = (1 - t12 * t23) / denom;
  const double x12 = x1 + t12 * y1, y12 = y1 - t12 * x1;
  const double x23 = x3 - t23 * y3, y23 = y3 + t23 * x3;
  const double x31 = (x3 + x1) + t31 * (y3 - y1), y31 = (y3 + y1) - t31 * (x3 - x1);
  const double k31 = x1 * x3 + y1 * y3 + t31 * (x1 * y3 - x3 * y1);
  const double d = (x12 - x23) * (y23 - y31) - (y12 - y23) * (x23 - x31);
  if (d == 0 || !finite(d)) return std::nullopt;
  const double xr = b[1].x + k31 * (y12 - y23) / d;
  const double yr = b[1].y + k31 * (x23 - x12) / d;
  // The heading: the mean of the three implied ones.
  double sx = 0, sy = 0;
  for (int k = 0; k < 3; ++k) {
    const double h = std::atan2(b[k].y - yr, b[k].x - xr) - alpha[k];
    sx += std::cos(h), sy += std::sin(h);
  }
  if (!finite(xr) || !finite(yr)) return std::nullopt;
  return std::array<double, 3>{xr, yr, std::atan2(sy, sx)};
}

std::optional<std::array<double, 3>> least_squares_pose(const std::vector<field_point>& beacons,
                                                        const std::vector<double>& alpha,
                                                        const std::vector<double>& variances,
                                                        std::array<double, 3> pose) {
  for (int iteration = 0; iteration < 50; ++iteration) {
    sym3 info{};
    std::array<double, 3> g{};
    for (std::size_t k = 0; k < beacons.size(); ++k) {
      const field_point at{pose[0], pose[1]};
      const auto h = bearing_row(at, beacons[k]);
      const double predicted =
          std::atan2(beacons[k].y - pose[1], beacons[k].x - pose[0]) - pose[2];
      const double r = wrap_pi(alpha[k] - predicted);
      const double w = 1 / variances[k];
      add_outer(info, h, w);
      for (int i = 0; i < 3; ++i) g[i] += w * h[i] * r;
    }
    const std::optional<sym3> inv = inverse(info);
    if (!inv) return std::nullopt;
    const sym3& s = *inv;
    const std::array<double, 3> step{s[0] * g[0] + s[1] * g[1] + s[2] * g[2],
                                     s[1] * g[0] + s[3] * g[1] + s[4] * g[2],
                                     s[2] * g[0] + s[4] * g[1] + s[5] * g[2]};
    for (int i = 0; i < 3; ++i) pose[i] += step[i];
    if (std::fabs(step[0]) + std::fabs(step[1]) < 1e-9 && std::fabs(step[2]) < 1e-12) return pose;
  }
  return std::nullopt;
}

void check_monte_carlo_draws(std::size_t draws) {
  if (draws < 2)
    throw input_error(fmt::format("invalid {} '{}': needs at least 2 draws", param("monte_carlo"),
                                  draws));
  if (draws > 100'000'000)
    throw input_error(fmt::format("invalid {} '{}': at most 100000000 draws", param("monte_carlo"),
                                  draws));
}

field_monte_carlo monte_carlo_field(const field_model& m, const field_evaluation& map,
                                    std::size_t draws, std::uint64_t seed,
                                    const run_control& control) {
  check_monte_carlo_draws(draws);
  validate(m);
  field_monte_carlo out;
  out.draws = draws;
  out.seed = seed;
  out.points.resize(map.points.size());
  const field_grid& grid = map.grid;
  const double rad_per_tick =
      to_double(m.units.degrees_per_tick("the field's windows")) * std::numbers::pi / 180;
  const double extra = m.sigma_extra_deg * std::numbers::pi / 180;
  std::atomic<bool> stopped{false};
  for_each_row(grid.rows, control, [&](std::size_t j) {
    for (std::size_t i = 0; i < grid.columns; ++i) {
      const std::size_t index = j * grid.columns + i;
      const field_point_result& r = map.points[index];
      if (!r.fix) continue;
      if (control.stopped()) {
        stopped.store(true);
        continue;
      }
      const field_point p = grid.at(i, j);
      std::vector<std::size_t> used;
      for (std::size_t b = 0; b < r.beacons.size(); ++b)
        if (r.beacons[b].usable()) used.push_back(b);
      std::vector<field_point> at;
      std::vector<double> var, truth;
      std::vector<rational> windows;
      for (std::size_t b : used) {
        at.push_back(m.beacons[b].at);
        var.push_back(std::max(r.beacons[b].variance_rad2 + extra * extra, 1e-30));
        truth.push_back(std::atan2(m.beacons[b].at.y - p.y, m.beacons[b].at.x - p.x));
        windows.push_back(window_of_key(m, r.beacons[b].window_key));
      }
      splitmix rng{seed ^ (0xD1B54A32D192ED03ull * (index + 1))};
      std::vector<std::array<double, 3>> poses;
      std::vector<double> alpha(used.size());
      for (std::size_t d = 0; d < draws; ++d) {
        bool all = true;
        for (std::size_t k = 0; k < used.size(); ++k) {
          const code& c = m.family[m.beacons[used[k]].code];
          // tau = u / 2^32 periods, exactly.
          const rational tau = rational(big_int(rng.next() >> 32) * c.period(), big_int(1) << 32);
          if (m.ideal_codes) {
            alpha[k] = truth[k] + (extra > 0 ? extra * rng.gaussian() : 0);
            continue;
          }
          // Kept when every measurement the timing model allows decodes to the beacon's code.
          const bool kept = identifies(m.family, m.beacons[used[k]].code,
                                       observe_window(c, tau, windows[k]), m.timing);
          const std::optional<rational> e = window_angle_error(c, tau, windows[k]);
          const double noise = extra > 0 ? extra * rng.gaussian() : 0;
          if (!kept || !e) {
            all = false;
            continue;
          }
          alpha[k] = truth[k] + to_double(*e) * rad_per_tick + noise;
        }
        if (!all) continue;
        std::optional<std::array<double, 3>> pose;
        if (used.size() == 3)
          pose = total_pose({at[0], at[1], at[2]}, {alpha[0], alpha[1], alpha[2]});
        else
          pose = least_squares_pose(at, alpha, var, {p.x, p.y, 0});
        if (pose) poses.push_back(*pose);
      }
      monte_carlo_point& q = out.points[index];
      q.kept = poses.size();
      if (q.kept < 2) continue;
      std::array<double, 3> mean{};
      for (const auto& x : poses)
        for (int k = 0; k < 3; ++k) mean[k] += x[k] / static_cast<double>(q.kept);
      sym3 cov{};
      for (const auto& x : poses) {
        std::array<double, 3> d{x[0] - mean[0], x[1] - mean[1], wrap_pi(x[2] - mean[2])};
        add_outer(cov, d, 1 / static_cast<double>(q.kept - 1));
      }
      q.covariance = cov;
      // The standard error of the trace of the sample covariance, from the squared deviations.
      double sq = 0, sq2 = 0;
      for (const auto& x : poses) {
        const double d2 = (x[0] - mean[0]) * (x[0] - mean[0]) + (x[1] - mean[1]) * (x[1] - mean[1]);
        sq += d2, sq2 += d2 * d2;
      }
      const double n = static_cast<double>(q.kept);
      const double sd = std::sqrt(std::max(0.0, (sq2 - sq * sq / n) / (n - 1)));
      q.within_interval =
          std::fabs(cov[0] + cov[3] - (r.covariance[0] + r.covariance[3])) <= 1.96 * sd / std::sqrt(n);
      q.position_sigma_mm = position_sigma(cov);
      q.heading_sigma_deg = heading_sigma_deg(cov);
    }
  });
  out.partial = stopped.load();
  // The comparison with Sigma: the ratio of sigmas, and whether the sample's trace variance is
  // within 1.96 standard errors of Sigma's (the standard error from the sample itself).
  std::vector<double> ratios;
  std::size_t within = 0;
  for (std::size_t k = 0; k < map.points.size(); ++k) {
    const field_point_result& r = map.points[k];
    const monte_carlo_point& q = out.points[k];
    if (!r.fix || q.kept < 10 || r.position_sigma_mm <= 0) continue;
    ratios.push_back(q.position_sigma_mm / r.position_sigma_mm);
    within += q.within_interval;
  }
  out.compared = ratios.size();
  if (!ratios.empty()) {
    out.ratio_median = percentile(ratios, 0.5);
    out.ratio_min = *std::min_element(ratios.begin(), ratios.end());
    out.ratio_max = *std::max_element(ratios.begin(), ratios.end());
    out.within_interval = static_cast<double>(within) / static_cast<double>(ratios.size());
  }
  return out;
}

// ---- assignment --------------------------------------------------------------------------

namespace {

// What the assignment search knows of one grid point inside the field.
struct assign_point {
  std::vector<std::array<double, 3>> rows;  // h_b per beacon
  std::vector<char> available;              // seen and not colliding, per beacon
  std::vector<char> identified;             // [b * codes + c]
  std::vector<double> variance;             // [b * codes + c], rad^2 with sigma_extra
};

struct score {
  std::size_t covered = 0;
  double worst = 0;
};

// The position sigma from the beacons with variances var[b] (< 0: not used), or nullopt.
std::optional<double> point_sigma(const assign_point& p, const std::vector<double>& var) {
  sym3 info{};
  int n = 0;
  for (std::size_t b = 0; b < var.size(); ++b)
    if (var[b] >= 0) add_outer(info, p.rows[b], 1 / std::max(var[b], 1e-30)), ++n;
  if (n < 3) return std::nullopt;
  const std::optional<sym3> s = inverse(info);
  if (!s) return std::nullopt;
  return std::sqrt(std::max(0.0, (*s)[0] + (*s)[3]));
}

}  // namespace

field_assignment assign_field_codes(const field_model& m, const field_grid& grid,
                                    const run_control& control) {
  validate(m);
  const std::size_t nb = m.beacons.size(), nc = m.family.size();
  if (nb > max_assign_beacons)
    throw input_error(fmt::format("invalid {}: {} beacons, assign takes at most {}",
                                  param("beacons"), nb, max_assign_beacons));
  if (nb > nc)
    throw input_error(fmt::format("invalid {}: {} beacons but the family has only {} codes",
                                  param("beacons"), nb, nc));
  // The map of the file's assignment gives the geometry; identification per code comes from
  // every code's curve over the field's window range.
  const field_evaluation map = evaluate_field(m, grid, control);
  field_assignment out;
  out.partial = map.partial;
  out.points = map.summary.points;
  for (const field_beacon& b : m.beacons) out.file_codes.push_back(b.code);
  std::vector<assign_point> points;
  if (map.summary.window_max_ticks > 0) {
    const field_identification ident(m, map.summary.window_min_ticks, map.summary.window_max_ticks,
                                     control, true);
    const double rad_per_tick =
        to_double(m.units.degrees_per_tick("the field's windows")) * std::numbers::pi / 180;
    const double extra = m.sigma_extra_deg * std::numbers::pi / 180;
    for (std::size_t k = 0; k < map.points.size(); ++k) {
      const field_point_result& r = map.points[k];
      if (!r.inside) continue;
      const field_point at = grid.at(k % grid.columns, k / grid.columns);
      assign_point p;
      p.rows.resize(nb);
      p.available.assign(nb, 0);
      p.identified.assign(nb * nc, 0);
      p.variance.assign(nb * nc, 0);
      for (std::size_t b = 0; b < nb; ++b) {
        const beacon_view& v = r.beacons[b];
        p.rows[b] = bearing_row(at, m.beacons[b].at);
        p.available[b] = v.seen && !v.collides && v.distance_mm > 0;
        if (!p.available[b]) continue;
        for (std::size_t c = 0; c < nc; ++c) {
          const field_identification::fast_value e = ident.at_key(c, v.window_key);
          p.identified[b * nc + c] = e.identified;
          p.variance[b * nc + c] = e.variance * rad_per_tick * rad_per_tick + extra * extra;
        }
      }
      points.push_back(std::move(p));
    }
  }
  // Coverage and worst sigma of a complete assignment.
  auto evaluate = [&](const std::vector<std::size_t>& codes) {
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, points.size()), score{},
        [&](const tbb::blocked_range<std::size_t>& range, score s) {
          std::vector<double> var(nb);
          for (std::size_t k = range.begin(); k < range.end(); ++k) {
            const assign_point& p = points[k];
            for (std::size_t b = 0; b < nb; ++b)
              var[b] = p.available[b] && p.identified[b * nc + codes[b]] ? p.variance[b * nc + codes[b]]
                                                                        : -1;
            if (const auto sigma = point_sigma(p, var)) ++s.covered, s.worst = std::max(s.worst, *sigma);
          }
          return s;
        },
        [](score a, const score& b) {
          a.covered += b.covered;
          a.worst = std::max(a.worst, b.worst);
          return a;
        });
  };
  // The bound of a partial assignment (codes[0..depth)), unused codes `free`.
  auto bound = [&](const std::vector<std::size_t>& codes, std::size_t depth,
                   const std::vector<char>& used) {
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, points.size()), score{},
        [&](const tbb::blocked_range<std::size_t>& range, score s) {
          std::vector<double> opt(nb), pess(nb);
          for (std::size_t k = range.begin(); k < range.end(); ++k) {
            const assign_point& p = points[k];
            for (std::size_t b = 0; b < nb; ++b) {
              opt[b] = pess[b] = -1;
              if (!p.available[b]) continue;
              if (b < depth) {
                if (p.identified[b * nc + codes[b]]) opt[b] = pess[b] = p.variance[b * nc + codes[b]];
                continue;
              }
              bool every = true;
              double least = -1;
              for (std::size_t c = 0; c < nc; ++c) {
                if (used[c]) continue;
                if (!p.identified[b * nc + c]) {
                  every = false;
                  continue;
                }
                const double v = p.variance[b * nc + c];
                if (least < 0 || v < least) least = v;
              }
              opt[b] = least;
              if (every && least >= 0) pess[b] = least;
            }
            const auto sigma = point_sigma(p, opt);
            if (!sigma) continue;
            ++s.covered;  // an upper bound on the coverage
            // Every completion covers the point when the pessimistic set fixes it.
            int n = 0;
            for (std::size_t b = 0; b < nb; ++b) n += pess[b] >= 0;
            if (n >= 3 && point_sigma(p, pess)) s.worst = std::max(s.worst, *sigma);
          }
          return s;
        },
        [](score a, const score& b) {
          a.covered += b.covered;
          a.worst = std::max(a.worst, b.worst);
          return a;
        });
  };
  const score file = evaluate(out.file_codes);
  out.file_covered = file.covered;
  out.file_worst_sigma_mm = file.worst;
  double assignments = 1;
  for (std::size_t k = 0; k < nb; ++k) assignments *= static_cast<double>(nc - k);
  out.assignments = static_cast<std::uint64_t>(assignments);

  bool have = false;
  score best;
  std::vector<std::size_t> codes(nb), best_codes;
  std::vector<char> used(nc, 0);
  auto better = [&](const score& s) {
    return !have || s.covered > best.covered || (s.covered == best.covered && s.worst < best.worst);
  };
  progress_meter meter(control, "assignment search nodes", 0);
  auto explore = [&](auto&& self, std::size_t depth) -> void {
    if (control.stopped()) {
      out.partial = true;
      return;
    }
    ++out.nodes;
    meter.add();
    if (depth == nb) {
      ++out.leaves;
      const score s = evaluate(codes);
      if (better(s)) have = true, best = s, best_codes = codes;
      return;
    }
    if (have && depth > 0) {
      const score b = bound(codes, depth, used);
      if (b.covered < best.covered ||
          (b.covered == best.covered && b.worst > best.worst * (1 + 1e-9))) {
        ++out.pruned;
        return;
      }
    }
    for (std::size_t c = 0; c < nc; ++c) {
      if (used[c]) continue;
      used[c] = 1;
      codes[depth] = c;
      self(self, depth + 1);
      used[c] = 0;
    }
  };
  if (!out.partial) explore(explore, 0);
  if (!have) best = file, best_codes = out.file_codes;  // stopped before any leaf
  out.codes = best_codes;
  out.covered = best.covered;
  out.worst_sigma_mm = best.worst;
  return out;
}

}  // namespace beams
