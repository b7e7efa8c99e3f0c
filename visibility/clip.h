#pragma once

#include <optional>
#include <span>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

namespace sightline::visibility {

// Clipping at the near plane, in view coordinates (the eye at the origin
// looking down -z, so the distance along the view axis is -z). Geometry in
// front of the near plane, or behind the eye, is cut away, never wrapped
// around through infinity.

// The parameter range [t0, t1] of the segment a + t (b - a), t in [0, 1],
// whose points lie at distance >= near; nothing when none does.
std::optional<std::pair<double, double>> clip_segment_near(const glm::dvec3& a, const glm::dvec3& b,
                                                           double near);

// One vertex of a clipped polygon: its view-space position, the index of the
// input edge that starts here and runs to the next vertex (edge i joins input
// vertices i and i+1) or -1 where the edge lies on the near plane, and the
// input vertex it is (-1 for a point made on the near plane).
struct ClippedVertex {
  glm::dvec3 point;
  int edge = -1;
  int corner = -1;
};

// The part of a planar polygon at distance >= near (Sutherland-Hodgman against
// one plane): a convex polygon stays convex; the result is empty when the
// polygon lies wholly in front of the near plane.
// The result goes to `out`, which is cleared first.
void clip_polygon_near(std::span<const glm::dvec3> polygon, double near,
                       std::vector<ClippedVertex>& out);

}  // namespace sightline::visibility
