#pragma once

#include <glm/glm.hpp>

#include "curves/bspline_curve.h"
#include "curves/bspline_surface.h"

namespace sightline::curves {

// The surface swept by a profile curve turning a full circle about the axis
// through `origin` along `axis` (any length > 0), exactly: the tensor product
// of the profile with the rational quadratic circle of 9 control points and
// weights 1, sqrt(2)/2 (Piegl and Tiller, The NURBS Book, A8.1). u runs around
// the axis (counter-clockwise seen from the tip of `axis`) over [0, 1], v
// along the profile over its domain; a profile that rises along the axis on
// the positive side has outward normals. Throws core::InputError if the axis is zero
// or not finite.
BSplineSurface revolve(const BSplineCurve3& profile, const glm::dvec3& origin,
                       const glm::dvec3& axis);

}  // namespace sightline::curves
