#pragma once

#include <span>

#include <glm/glm.hpp>

namespace sightline::meshing {

// The plane A x + B y + C z + D = 0 of a polygon.
struct Plane {
  double a = 0.0, b = 0.0, c = 0.0, d = 0.0;
  glm::dvec3 normal() const { return {a, b, c}; }
  // A x + B y + C z + D: positive on the side the normal points to.
  double evaluate(const glm::dvec3& p) const { return a * p.x + b * p.y + c * p.z + d; }
};

// The plane of a polygon by Newell's method: A = sum (y_i - y_j)(z_i + z_j),
// B = sum (z_i - z_j)(x_i + x_j), C = sum (x_i - x_j)(y_i + y_j) over the edges
// (i, j = i+1), which is twice the projected areas and so robust for
// non-planar and nearly degenerate polygons; D from the centroid. (A, B, C)
// points to the side from which the vertices run counter-clockwise. Not
// normalized: |(A, B, C)| is twice the polygon's area.
Plane newell_plane(std::span<const glm::dvec3> polygon);

enum class Side { inside, on, outside };

// Which side of the plane p lies on: `outside` where the plane equation is
// positive (the side its normal points to), `inside` where negative, `on`
// within `tolerance` (a distance in model units) of the plane.
Side classify(const Plane& plane, const glm::dvec3& p, double tolerance = 1e-9);

}  // namespace sightline::meshing
