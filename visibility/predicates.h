#pragma once

#include <glm/glm.hpp>

namespace sightline::visibility {

// The sign of the orientation of the triangle (a, b, c) in the plane: +1 when
// c lies to the left of the directed line a -> b (counter-clockwise in a
// y-up frame), -1 to the right, 0 when the three are collinear. Exact for
// every double input: a floating-point filter (Shewchuk's error bound) with
// CGAL's exact predicate behind it, so that the decisions of the
// visible-line algorithms (which side of an edge a point lies on) never
// contradict each other at shared edges and vertices.
int orient2d(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c);

}  // namespace sightline::visibility
