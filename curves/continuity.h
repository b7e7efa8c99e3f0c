#pragma once

#include <span>
#include <vector>

#include <glm/glm.hpp>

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

}  // namespace sightline::curves
