#pragma once

#include <glm/glm.hpp>

#include "curves/bezier_curve.h"
#include "curves/bspline_curve.h"

namespace sightline::curves {

template <glm::length_t N>
struct ClosestPoint {
  double u;                   // the curve parameter of the closest point
  glm::vec<N, double> point;  // C(u)
  double distance;            // |C(u) - q|
};

// The point of the curve (over its whole domain) nearest to q: the global
// minimum, never a local one. On each Bezier piece the stationary points of
// |C(u) - q|^2 are the roots of the polynomial (A'w - A w') . (A - q w) in
// Bernstein form (A/w the homogeneous curve; C' . (C - q) when polynomial),
// found by subdivision with convex-hull pruning and Newton (bernstein_roots);
// they and the ends are the candidates. Pieces whose control points' bounding
// box lies farther than the best candidate so far are skipped. Ties go to the
// smallest u. For degrees up to 300 (the rational polynomial has degree 3n-1,
// and its Bernstein products need C(3n-1, k) finite in doubles).
template <glm::length_t N>
ClosestPoint<N> closest_point(const BezierCurve<N>& curve, const glm::vec<N, double>& q);
template <glm::length_t N>
ClosestPoint<N> closest_point(const BSplineCurve<N>& curve, const glm::vec<N, double>& q);

}  // namespace sightline::curves
