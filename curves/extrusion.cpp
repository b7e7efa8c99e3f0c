// Extruded (general cylindrical) surfaces as B-splines (Piegl and Tiller, The
// NURBS Book, sec. 8.3): the curve's control polygon and its translate form a
// control net of two rows in v.
#include "curves/extrusion.h"

#include <cmath>

#include "core/input_error.h"

namespace sightline::curves {

BSplineSurface extrude(const BSplineCurve3& curve, const glm::dvec3& direction) {
  const double length = glm::length(direction);
  if (!(length > 0.0) || !std::isfinite(length)) {
    throw core::InputError("direction: the extrusion direction must be a finite non-zero vector");
  }
  const int count_u = static_cast<int>(curve.points().size());
  std::vector<glm::dvec3> points(2 * count_u);
  std::vector<double> weights;
  if (curve.is_rational()) weights.resize(2 * count_u);
  for (int i = 0; i < count_u; ++i) {
    points[2 * i] = curve.points()[i];
    points[2 * i + 1] = curve.points()[i] + direction;
    if (curve.is_rational()) weights[2 * i] = weights[2 * i + 1] = curve.weights()[i];
  }
  return BSplineSurface(curve.knots(), KnotVector::open(2, 2), std::move(points),
                        std::move(weights));
}

}  // namespace sightline::curves
