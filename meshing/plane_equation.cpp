// Plane equations of polygons by Newell's method (Sutherland, Sproull and
// Schumacker, "A characterization of ten hidden-surface algorithms", 1974,
// appendix; Newell, Newell and Sancha 1972) and point classification.
#include "meshing/plane_equation.h"

#include <cmath>

namespace sightline::meshing {

Plane newell_plane(std::span<const glm::dvec3> polygon) {
  Plane plane;
  glm::dvec3 centroid(0.0);
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const glm::dvec3& p = polygon[i];
    const glm::dvec3& q = polygon[(i + 1) % polygon.size()];
    plane.a += (p.y - q.y) * (p.z + q.z);
    plane.b += (p.z - q.z) * (p.x + q.x);
    plane.c += (p.x - q.x) * (p.y + q.y);
    centroid += p;
  }
  if (!polygon.empty()) centroid /= static_cast<double>(polygon.size());
  plane.d = -(plane.a * centroid.x + plane.b * centroid.y + plane.c * centroid.z);
  return plane;
}

Side classify(const Plane& plane, const glm::dvec3& p, double tolerance) {
  const double length = glm::length(plane.normal());
  const double distance = length > 0.0 ? plane.evaluate(p) / length : 0.0;
  if (std::abs(distance) <= tolerance) return Side::on;
  return distance > 0.0 ? Side::outside : Side::inside;
}

}  // namespace sightline::meshing
