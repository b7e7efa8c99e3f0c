#pragma once

#include <array>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace sightline::meshing {

// Triangles covering a simple polygon in space, as index triples into
// `polygon`, counter-clockwise like the polygon: a fan from vertex 0 when the
// polygon is convex (seen along its Newell normal), ear clipping otherwise,
// so that a concave face is covered exactly and nowhere outside. A polygon
// whose outline self-intersects falls back to the fan. `out` is cleared first.
void triangulate_polygon(std::span<const glm::dvec3> polygon, std::vector<std::array<int, 3>>& out);

}  // namespace sightline::meshing
