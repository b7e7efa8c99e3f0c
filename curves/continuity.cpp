// Parametric (C^k) and geometric (G^k) continuity of joints between curve
// sections (Barsky and DeRose 1989; Farin, Curves and Surfaces for CAGD, ch. 10):
// G1 asks only for equal unit tangents, G2 also for equal curvature vectors.
#include "curves/continuity.h"

#include <algorithm>
#include <cmath>

namespace sightline::curves {

namespace {

template <glm::length_t N>
bool close(const glm::vec<N, double>& a, const glm::vec<N, double>& b, double tolerance) {
  const double scale = std::max({1.0, glm::length(a), glm::length(b)});
  return glm::length(a - b) <= tolerance * scale;
}

// The curvature vector (C'' - (C''.T) T) / |C'|^2 with T = C'/|C'|, which is
// kappa times the principal normal in any dimension.
template <glm::length_t N>
glm::vec<N, double> curvature_vector(const glm::vec<N, double>& d1, const glm::vec<N, double>& d2) {
  const double speed2 = glm::dot(d1, d1);
  const glm::vec<N, double> t = d1 / std::sqrt(speed2);
  return (d2 - glm::dot(d2, t) * t) / speed2;
}

}  // namespace

template <glm::length_t N>
JointContinuity classify_joint(std::span<const glm::vec<N, double>> left,
                               std::span<const glm::vec<N, double>> right, double tolerance) {
  JointContinuity result;
  const std::size_t count = std::min({left.size(), right.size(), std::size_t{3}});
  if (count == 0 || !close<N>(left[0], right[0], tolerance)) return result;
  result.parametric = result.geometric = 0;
  for (std::size_t k = 1; k < count && close<N>(left[k], right[k], tolerance); ++k) {
    result.parametric = static_cast<int>(k);
  }
  if (count < 2) return result;
  const double a = glm::length(left[1]);
  const double b = glm::length(right[1]);
  if (a == 0.0 || b == 0.0) return result;  // no tangent direction: G0 at most
  if (!close<N>(left[1] / a, right[1] / b, tolerance)) return result;
  result.geometric = 1;
  if (count < 3) return result;
  if (close<N>(curvature_vector<N>(left[1], left[2]), curvature_vector<N>(right[1], right[2]),
               tolerance)) {
    result.geometric = 2;
  }
  result.geometric = std::max(result.geometric, result.parametric);
  return result;
}

std::vector<KnotContinuity> knot_continuity(const KnotVector& knots) {
  const auto [start, end] = knots.domain();
  std::vector<KnotContinuity> result;
  for (int j = 0; j < knots.size(); ++j) {
    const double u = knots[j];
    if (!(u > start && u < end) || (!result.empty() && result.back().u == u)) continue;
    const int m = knots.multiplicity(u);
    result.push_back({u, m, knots.order() - 1 - m});
  }
  return result;
}

template <glm::length_t N>
std::vector<CurveJoint<N>> knot_joints(const BSplineCurve<N>& curve, double tolerance) {
  // The derivatives of a piece with respect to u: those of its Bezier curve
  // (t in [0, 1]) divided by (end - start)^k.
  const auto derivatives = [](const BezierPiece<N>& piece, double t) {
    auto d = piece.curve.derivatives(t, 2);
    const double scale = 1.0 / (piece.end - piece.start);
    d[1] *= scale;
    d[2] *= scale * scale;
    return d;
  };
  const auto pieces = curve.to_bezier();
  std::vector<CurveJoint<N>> joints;
  for (std::size_t i = 1; i < pieces.size(); ++i) {
    const auto left = derivatives(pieces[i - 1], 1.0);
    const auto right = derivatives(pieces[i], 0.0);
    joints.push_back({pieces[i].start, right[0],
                      classify_joint<N>(std::span(left), std::span(right), tolerance)});
  }
  return joints;
}

template <glm::length_t N>
JointContinuity classify_joint(const BSplineCurve<N>& a, const BSplineCurve<N>& b,
                               double tolerance) {
  const auto left = a.derivatives(a.domain().second, 2);
  const auto right = b.derivatives(b.domain().first, 2);
  return classify_joint<N>(std::span(left), std::span(right), tolerance);
}

template std::vector<CurveJoint<2>> knot_joints(const BSplineCurve<2>&, double);
template std::vector<CurveJoint<3>> knot_joints(const BSplineCurve<3>&, double);
template JointContinuity classify_joint(const BSplineCurve<2>&, const BSplineCurve<2>&, double);
template JointContinuity classify_joint(const BSplineCurve<3>&, const BSplineCurve<3>&, double);
template JointContinuity classify_joint<2>(std::span<const glm::dvec2>, std::span<const glm::dvec2>,
                                           double);
template JointContinuity classify_joint<3>(std::span<const glm::dvec3>, std::span<const glm::dvec3>,
                                           double);

}  // namespace sightline::curves
