#pragma once

#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace sightline::curves {

// The convex hull of a planar point set: its vertices in counter-clockwise
// order (y up), starting from the lowest-leftmost one, without collinear
// points. Exact orientation predicates (CGAL's filtered kernel), so points that
// are nearly collinear are classified correctly. Degenerate sets give 0, 1 or
// 2 vertices.
std::vector<glm::dvec2> convex_hull(std::span<const glm::dvec2> points);

// True when p lies in the closed convex polygon `hull` (counter-clockwise, as
// convex_hull returns it), decided exactly; a hull of 1 or 2 vertices is a
// point or a segment.
bool hull_contains(std::span<const glm::dvec2> hull, const glm::dvec2& p);

}  // namespace sightline::curves
