// Surfaces of revolution as NURBS (Piegl and Tiller, The NURBS Book, sec. 8.5,
// A8.1, with the full circle of Example 7.2). Steps: 1. for each profile
// control point, its foot on the axis and its radius vector; 2. the nine
// points of the square about that circle (corners at radius * sqrt(2)) with
// the circle's weights times the profile weight; 3. the circle's knots in u,
// the profile's in v.
#include "curves/revolution.h"

#include <cmath>

#include "core/input_error.h"

namespace sightline::curves {

BSplineSurface revolve(const BSplineCurve3& profile, const glm::dvec3& origin,
                       const glm::dvec3& axis) {
  const double length = glm::length(axis);
  if (!(length > 0.0) || !std::isfinite(length) || !std::isfinite(glm::length(origin))) {
    throw core::InputError("axis: the axis of revolution must be a finite non-zero vector");
  }
  const glm::dvec3 z = axis / length;
  const double s = std::sqrt(0.5);
  // The circle's corners and edge midpoints in the plane (x, y) of the frame,
  // counter-clockwise about z.
  const double cx[9] = {1, 1, 0, -1, -1, -1, 0, 1, 1};
  const double cy[9] = {0, 1, 1, 1, 0, -1, -1, -1, 0};
  const double cw[9] = {1, s, 1, s, 1, s, 1, s, 1};
  const int count_v = static_cast<int>(profile.points().size());
  std::vector<glm::dvec3> points(9 * count_v);
  std::vector<double> weights(9 * count_v);
  // A frame perpendicular to the axis, shared by every profile point, so that
  // u = 0 is one meridian.
  glm::dvec3 reference(1, 0, 0);
  if (std::abs(glm::dot(reference, z)) > 0.9) reference = glm::dvec3(0, 1, 0);
  for (int j = 0; j < count_v; ++j) {
    const glm::dvec3 p = profile.points()[j];
    const double w = profile.is_rational() ? profile.weights()[j] : 1.0;
    // Step 1.
    const glm::dvec3 foot = origin + glm::dot(p - origin, z) * z;
    glm::dvec3 x = p - foot;
    const double radius = glm::length(x);
    if (radius > 0.0) {
      x /= radius;
    } else {
      x = glm::normalize(reference - glm::dot(reference, z) * z);
    }
    const glm::dvec3 y = glm::cross(z, x);
    // Step 2.
    for (int i = 0; i < 9; ++i) {
      points[i * count_v + j] = foot + radius * (cx[i] * x + cy[i] * y);
      weights[i * count_v + j] = cw[i] * w;
    }
  }
  // Step 3.
  auto circle = KnotVector::nonuniform({0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1}, 9, 3);
  return BSplineSurface(std::move(circle), profile.knots(), std::move(points), std::move(weights));
}

}  // namespace sightline::curves
