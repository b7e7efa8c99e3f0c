// Tensor-product B-spline and NURBS surfaces (Piegl and Tiller, The NURBS
// Book, A3.5, A4.3, A4.4): the non-zero blending functions of both directions
// and their first derivatives, summed in homogeneous space.
#include "curves/bspline_surface.h"

#include <algorithm>
#include <string>

#include "core/input_error.h"
#include "curves/control_points.h"
#include "curves/cox_de_boor.h"
#include "curves/homogeneous.h"

namespace sightline::curves {

BSplineSurface::BSplineSurface(KnotVector knots_u, KnotVector knots_v,
                               std::vector<glm::dvec3> points, std::vector<double> weights)
    : knots_u_(std::move(knots_u)),
      knots_v_(std::move(knots_v)),
      points_(std::move(points)),
      weights_(std::move(weights)) {
  const std::size_t expected = static_cast<std::size_t>(count_u()) * count_v();
  if (points_.size() != expected) {
    throw core::InputError("points: " + std::to_string(points_.size()) +
                           " control points given; the knot vectors need " +
                           std::to_string(count_u()) + " x " + std::to_string(count_v()) + " = " +
                           std::to_string(expected));
  }
  check_control_points<3>(points_, weights_, expected);
}

SurfacePoint BSplineSurface::derivatives(double u, double v) const {
  const int pu = knots_u_.degree(), pv = knots_v_.degree();
  const int su = knots_u_.find_span(u), sv = knots_v_.find_span(v);
  std::vector<double> bu(2 * (pu + 1)), bv(2 * (pv + 1));
  nonzero_basis_derivatives(knots_u_, su, u, 1, bu);
  nonzero_basis_derivatives(knots_v_, sv, v, 1, bv);
  glm::dvec4 h(0.0), hu(0.0), hv(0.0);
  for (int a = 0; a <= pu; ++a) {
    for (int b = 0; b <= pv; ++b) {
      const int index = (su - pu + a) * count_v() + (sv - pv + b);
      const glm::dvec4 p = to_homogeneous<3>(points_[index], is_rational() ? weights_[index] : 1.0);
      h += bu[a] * bv[b] * p;
      hu += bu[pu + 1 + a] * bv[b] * p;
      hv += bu[a] * bv[pv + 1 + b] * p;
    }
  }
  // The quotient rule: S = A / w, S_u = (A_u - w_u S) / w.
  const glm::dvec3 s = glm::dvec3(h) / h.w;
  return {s, (glm::dvec3(hu) - hu.w * s) / h.w, (glm::dvec3(hv) - hv.w * s) / h.w};
}

glm::dvec3 BSplineSurface::evaluate(double u, double v) const {
  const int pu = knots_u_.degree(), pv = knots_v_.degree();
  const int su = knots_u_.find_span(u), sv = knots_v_.find_span(v);
  std::vector<double> bu(pu + 1), bv(pv + 1);
  nonzero_basis(knots_u_, su, u, bu);
  nonzero_basis(knots_v_, sv, v, bv);
  glm::dvec4 h(0.0);
  for (int a = 0; a <= pu; ++a) {
    for (int b = 0; b <= pv; ++b) {
      const int index = (su - pu + a) * count_v() + (sv - pv + b);
      h += bu[a] * bv[b] * to_homogeneous<3>(points_[index], is_rational() ? weights_[index] : 1.0);
    }
  }
  return glm::dvec3(h) / h.w;
}

glm::dvec3 BSplineSurface::normal(double u, double v) const {
  glm::dvec3 n = unit_normal(derivatives(u, v));
  const auto [u0, u1] = domain_u();
  const auto [v0, v1] = domain_v();
  const double cu = 0.5 * (u0 + u1), cv = 0.5 * (v0 + v1);
  for (double step = 1e-7; n == glm::dvec3(0.0) && step < 0.5; step *= 10.0) {
    n = unit_normal(derivatives(u + (cu - u) * step * 2.0, v + (cv - v) * step * 2.0));
  }
  return n;
}

BSplineCurve3 BSplineSurface::iso_u(double u) const {
  const int pu = knots_u_.degree();
  const int su = knots_u_.find_span(u);
  std::vector<double> bu(pu + 1);
  nonzero_basis(knots_u_, su, u, bu);
  std::vector<glm::dvec3> points(count_v());
  std::vector<double> weights;
  if (is_rational()) weights.resize(count_v());
  for (int j = 0; j < count_v(); ++j) {
    glm::dvec4 h(0.0);
    for (int a = 0; a <= pu; ++a) {
      const int index = (su - pu + a) * count_v() + j;
      h += bu[a] * to_homogeneous<3>(points_[index], is_rational() ? weights_[index] : 1.0);
    }
    points[j] = glm::dvec3(h) / h.w;
    if (is_rational()) weights[j] = h.w;
  }
  return BSplineCurve3(std::move(points), knots_v_, std::move(weights));
}

BSplineCurve3 BSplineSurface::iso_v(double v) const {
  const int pv = knots_v_.degree();
  const int sv = knots_v_.find_span(v);
  std::vector<double> bv(pv + 1);
  nonzero_basis(knots_v_, sv, v, bv);
  std::vector<glm::dvec3> points(count_u());
  std::vector<double> weights;
  if (is_rational()) weights.resize(count_u());
  for (int i = 0; i < count_u(); ++i) {
    glm::dvec4 h(0.0);
    for (int b = 0; b <= pv; ++b) {
      const int index = i * count_v() + (sv - pv + b);
      h += bv[b] * to_homogeneous<3>(points_[index], is_rational() ? weights_[index] : 1.0);
    }
    points[i] = glm::dvec3(h) / h.w;
    if (is_rational()) weights[i] = h.w;
  }
  return BSplineCurve3(std::move(points), knots_u_, std::move(weights));
}

}  // namespace sightline::curves
