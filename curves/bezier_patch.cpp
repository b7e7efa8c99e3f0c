// Tensor-product Bezier patches (Bezier 1972; Farin, Curves and Surfaces for
// CAGD, ch. 14): evaluation by de Casteljau in both directions, partial
// derivatives from the iso-parameter curves, normals with the limit at
// degenerate edges.
#include "curves/bezier_patch.h"

#include <algorithm>
#include <string>

#include "core/input_error.h"
#include "curves/control_points.h"
#include "curves/homogeneous.h"

namespace sightline::curves {

BezierPatch::BezierPatch(int degree_u, int degree_v, std::vector<glm::dvec3> points,
                         std::vector<double> weights)
    : degree_u_(degree_u),
      degree_v_(degree_v),
      points_(std::move(points)),
      weights_(std::move(weights)) {
  if (degree_u < 1 || degree_v < 1) {
    throw core::InputError("degrees " + std::to_string(degree_u) + " x " +
                           std::to_string(degree_v) +
                           ": a Bezier patch has degree at least 1 in u and in v");
  }
  const std::size_t expected = static_cast<std::size_t>(degree_u + 1) * (degree_v + 1);
  if (points_.size() != expected) {
    throw core::InputError("points: " + std::to_string(points_.size()) +
                           " control points given; a patch of degrees " + std::to_string(degree_u) +
                           " x " + std::to_string(degree_v) +
                           " needs (m+1)(n+1) = " + std::to_string(expected));
  }
  check_control_points<3>(points_, weights_, expected);
}

BezierCurve3 BezierPatch::iso_u(double u) const {
  // Column j (fixed j, i along u) collapses to one point of the curve in v.
  const int m = degree_u_, n = degree_v_;
  std::vector<glm::dvec4> column(m + 1), curve(n + 1);
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= m; ++i) {
      column[i] = to_homogeneous<3>(point(i, j), is_rational() ? weights_[i * (n + 1) + j] : 1.0);
    }
    curve[j] = de_casteljau<glm::dvec4>(column, u);
  }
  return BezierCurve3::from_homogeneous_points(curve, is_rational());
}

BezierCurve3 BezierPatch::iso_v(double v) const {
  const int m = degree_u_, n = degree_v_;
  std::vector<glm::dvec4> row(n + 1), curve(m + 1);
  for (int i = 0; i <= m; ++i) {
    for (int j = 0; j <= n; ++j) {
      row[j] = to_homogeneous<3>(point(i, j), is_rational() ? weights_[i * (n + 1) + j] : 1.0);
    }
    curve[i] = de_casteljau<glm::dvec4>(row, v);
  }
  return BezierCurve3::from_homogeneous_points(curve, is_rational());
}

glm::dvec3 BezierPatch::evaluate(double u, double v) const {
  return iso_u(u).evaluate(v);
}

namespace {

// De Casteljau on `count` homogeneous points in place, keeping the last two
// points of the pyramid: the value at t and the first derivative
// (count-1) (b1 - b0).
void value_and_derivative(glm::dvec4* work, int count, double t, glm::dvec4& value,
                          glm::dvec4& derivative) {
  for (int level = count - 1; level > 1; --level) {
    for (int i = 0; i < level; ++i) work[i] = (1.0 - t) * work[i] + t * work[i + 1];
  }
  derivative = static_cast<double>(count - 1) * (work[1] - work[0]);
  value = (1.0 - t) * work[0] + t * work[1];
}

}  // namespace

SurfacePoint BezierPatch::derivatives(double u, double v) const {
  constexpr int kStack = 16;
  const int m = degree_u_, n = degree_v_;
  if (m + 1 > kStack || n + 1 > kStack) {
    const auto along_v = iso_u(u).derivatives(v, 1);
    const auto along_u = iso_v(v).derivatives(u, 1);
    return {along_v[0], along_u[1], along_v[1]};
  }
  // Step 1: each column collapses, at u, to a point C_j and its u-derivative D_j.
  glm::dvec4 column[kStack], c[kStack], d[kStack];
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= m; ++i) {
      column[i] = to_homogeneous<3>(point(i, j), is_rational() ? weights_[i * (n + 1) + j] : 1.0);
    }
    value_and_derivative(column, m + 1, u, c[j], d[j]);
  }
  // Step 2: the curve C(v) gives S and S_v; the curve D(v) gives S_u.
  glm::dvec4 h, hv;
  value_and_derivative(c, n + 1, v, h, hv);
  const glm::dvec4 hu = de_casteljau<glm::dvec4>(std::span<const glm::dvec4>(d, n + 1), v);
  // Step 3: the quotient rule.
  const glm::dvec3 s = glm::dvec3(h) / h.w;
  return {s, (glm::dvec3(hu) - hu.w * s) / h.w, (glm::dvec3(hv) - hv.w * s) / h.w};
}

glm::dvec3 unit_normal(const SurfacePoint& s) {
  const glm::dvec3 n = glm::cross(s.du, s.dv);
  const double length = glm::length(n);
  const double scale = glm::length(s.du) * glm::length(s.dv);
  if (!(length > 1e-12 * scale) || length == 0.0) return glm::dvec3(0.0);
  return n / length;
}

glm::dvec3 BezierPatch::normal(double u, double v) const {
  glm::dvec3 n = unit_normal(derivatives(u, v));
  // At a degenerate point, step toward the patch centre until the normal is
  // defined: the limit of the normal from inside.
  for (double step = 1e-7; n == glm::dvec3(0.0) && step < 0.5; step *= 10.0) {
    const double uu = u + (0.5 - u) * step * 2.0;
    const double vv = v + (0.5 - v) * step * 2.0;
    n = unit_normal(derivatives(uu, vv));
  }
  return n;
}

}  // namespace sightline::curves
