#pragma once

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "curves/bspline_curve.h"
#include "curves/knot_vector.h"

namespace sightline::curves {

// The continuity of a joint between two curve sections: the highest k <= 2 for
// which it is C^k (the derivatives 0..k at the joint are equal) and the
// highest k <= 2 for which it is G^k (positions equal; unit tangents equal; and
// curvature vectors equal). -1 means not even C0 / G0.
struct JointContinuity {
  int parametric = -1;
  int geometric = -1;
};

// Classifies the joint where a section with derivatives `left` (C, C', C'' at
// its end) meets one with `right` (at its start). Values are compared with the
// tolerance relative to their size: |a - b| <= tolerance * max(1, |a|, |b|).
// Spans of at least 3 values; fewer limit the result to C^(size-1).
template <glm::length_t N>
JointContinuity classify_joint(std::span<const glm::vec<N, double>> left,
                               std::span<const glm::vec<N, double>> right, double tolerance = 1e-9);

// The continuity that a B-spline has at each distinct knot of its domain's
// interior, from the knot's multiplicity m alone: C^(d-1-m) (-1: discontinuous).
struct KnotContinuity {
  double u;
  int multiplicity;
  int parametric;
};
std::vector<KnotContinuity> knot_continuity(const KnotVector& knots);

// A joint of a curve: its parameter, its point and the continuity there.
template <glm::length_t N>
struct CurveJoint {
  double u;
  glm::vec<N, double> point;
  JointContinuity continuity;
};

// The continuity of a B-spline at each distinct knot inside its domain,
// measured by classify_joint from the derivatives of the pieces on either side
// (its Bezier pieces, so the left side is the left piece's limit). Unlike
// knot_continuity this sees what the control points add: a cubic's triple
// knot is C0 by multiplicity, and G1 when the control points on either side of
// the point it passes through are collinear with it.
template <glm::length_t N>
std::vector<CurveJoint<N>> knot_joints(const BSplineCurve<N>& curve, double tolerance = 1e-9);

// The joint where curve `a` ends (C, C', C'' at the end of its domain) and
// curve `b` starts (at the start of its domain).
template <glm::length_t N>
JointContinuity classify_joint(const BSplineCurve<N>& a, const BSplineCurve<N>& b,
                               double tolerance = 1e-9);

}  // namespace sightline::curves
