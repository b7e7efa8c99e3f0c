#pragma once

#include <glm/glm.hpp>

#include "curves/bspline_curve.h"
#include "curves/bspline_surface.h"

namespace sightline::curves {

// The surface swept by a curve translated along `direction`:
// S(u, v) = C(u) + v direction, u over the curve's domain, v over [0, 1]; order
// 2 in v with knots {0, 0, 1, 1}. The normal is C'(u) x direction, normalized.
// Throws core::InputError if the direction is zero or not finite.
BSplineSurface extrude(const BSplineCurve3& curve, const glm::dvec3& direction);

}  // namespace sightline::curves
