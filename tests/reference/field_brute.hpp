// An independent reference for the field: bearings, windows, arc overlaps, the pose covariance
// by Gauss-Jordan elimination, the textbook bearing-only covariance, and brute-force assignment.
//
// It shares nothing with src/field.cpp: angles are compared as arcs on the circle, matrices
// are inverted by elimination with partial pivoting (not cofactors), the position covariance
// with an unknown heading comes from the Schur complement in closed form, and assignments are
// scored from the engine's one-window analysis (analyze_identification), not from curves.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

namespace beams_test::reference {

using matrix3 = std::array<std::array<double, 3>, 3>;

/// The inverse by Gauss-Jordan elimination with partial pivoting; nullopt when singular.
inline std::optional<matrix3> invert(matrix3 a) {
  matrix3 inv{};
  for (int i = 0; i < 3; ++i) inv[i][i] = 1;
  for (int col = 0; col < 3; ++col) {
    int pivot = col;
    for (int r = col + 1; r < 3; ++r)
      if (std::fabs(a[r][col]) > std::fabs(a[pivot][col])) pivot = r;
    if (std::fabs(a[pivot][col]) < 1e-300) return std::nullopt;
    std::swap(a[col], a[pivot]);
    std::swap(inv[col], inv[pivot]);
    const double p = a[col][col];
    for (int k = 0; k < 3; ++k) a[col][k] /= p, inv[col][k] /= p;
    for (int r = 0; r < 3; ++r) {
      if (r == col) continue;
      const double f = a[r][col];
      for (int k = 0; k < 3; ++k) a[r][k] -= f * a[col][k], inv[r][k] -= f * inv[col][k];
    }
  }
  return inv;
}

inline matrix3 multiply(const matrix3& a, const matrix3& b) {
  matrix3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}

inline matrix3 transpose(const matrix3& a) {
  matrix3 t{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t[i][j] = a[j][i];
  return t;
}

/// The Jacobian of the bearings alpha_b = atan2(y_b - y, x_b - x) - heading with respect to
/// (x, y, heading), by central differences of atan2 itself (no closed form shared with the
/// program).
inline std::array<double, 3> bearing_gradient(double x, double y, double bx, double by) {
  const double h = 1e-4;
  auto alpha = [&](double px, double py) { return std::atan2(by - py, bx - px); };
  return {(alpha(x + h, y) - alpha(x - h, y)) / (2 * h), (alpha(x, y + h) - alpha(x, y - h)) / (2 * h),
          -1.0};
}

/// For three beacons: Sigma = H^-1 R H^-T.
inline std::optional<matrix3> three_beacon_covariance(double x, double y,
                                                      const std::array<std::array<double, 2>, 3>& b,
                                                      const std::array<double, 3>& variances) {
  matrix3 h{};
  for (int k = 0; k < 3; ++k) h[k] = bearing_gradient(x, y, b[k][0], b[k][1]);
  const auto hi = invert(h);
  if (!hi) return std::nullopt;
  matrix3 r{};
  for (int k = 0; k < 3; ++k) r[k][k] = variances[k];
  return multiply(multiply(*hi, r), transpose(*hi));
}

/// The textbook position covariance from bearings with an unknown heading (the nuisance
/// eliminated by the Schur complement): with u_b = (sin t_b, -cos t_b) / d_b and weights
/// w_b = 1 / s_b^2, J = sum w u u^T - (sum w u)(sum w u)^T / sum w, Sigma_pos = J^-1 (2x2,
/// closed form). Returns {Sxx, Sxy, Syy}.
inline std::optional<std::array<double, 3>> bearing_only_position_covariance(
    double x, double y, const std::vector<std::array<double, 2>>& beacons,
    const std::vector<double>& variances) {
  double a = 0, b = 0, c = 0, sx = 0, sy = 0, sw = 0;
  for (std::size_t k = 0; k < beacons.size(); ++k) {
    const double dx = beacons[k][0] - x, dy = beacons[k][1] - y;
    const double d = std::sqrt(dx * dx + dy * dy), t = std::atan2(dy, dx);
    const double ux = std::sin(t) / d, uy = -std::cos(t) / d, w = 1 / variances[k];
    a += w * ux * ux, b += w * ux * uy, c += w * uy * uy;
    sx += w * ux, sy += w * uy, sw += w;
  }
  a -= sx * sx / sw, b -= sx * sy / sw, c -= sy * sy / sw;
  const double det = a * c - b * b;
  if (!(det > 0)) return std::nullopt;
  return std::array<double, 3>{c / det, -b / det, a / det};
}

/// Whether the arcs [t1 - w1/2, t1 + w1/2] and [t2 - w2/2, t2 + w2/2] (deg) share an interior
/// point on the circle: one arc's start lies strictly inside the other, or they start together.
inline bool arcs_overlap(double t1, double w1, double t2, double w2) {
  if (w1 + w2 >= 720) return true;
  auto norm = [](double a) {
    a = std::fmod(a, 360.0);
    return a < 0 ? a + 360 : a;
  };
  const double s1 = norm(t1 - w1 / 2), s2 = norm(t2 - w2 / 2);
  auto inside = [&](double start, double width, double p) {
    const double off = norm(p - start);
    return off > 0 && off < width;
  };
  return s1 == s2 || inside(s1, w1, s2) || inside(s2, w2, s1);
}

}  // namespace beams_test::reference
