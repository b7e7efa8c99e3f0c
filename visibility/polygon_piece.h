#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "visibility/image_grid.h"
#include "visibility/projected_scene.h"
#include "visibility/scan_convert.h"
#include "visibility/visibility_buffer.h"

namespace sightline::visibility {

// A convex piece of a scene triangle, cut by the object-space solvers (depth
// sort, Weiler-Atherton) in the perspective-normalized space: corners (px, py,
// depth), in the triangle's plane, which still gives its depths.
struct PolygonPiece {
  std::vector<glm::dvec3> p;
  std::uint32_t triangle = 0;
  Box2 box;
  double z_min = 0.0, z_max = 0.0;

  // Recomputes the box and depth range from the corners.
  void update();
};

// The piece that is a whole scene triangle.
PolygonPiece whole_triangle(const ProjectedScene& scene, std::uint32_t k);

// A depth plane depth = a px + b py + c as (a, b, c), and the signed depth
// of a point relative to it (negative: nearer the eye than the plane).
inline double depth_offset(const glm::dvec3& plane, const glm::dvec3& p) {
  return p.z - (plane.x * p.x + plane.y * p.y + plane.z);
}

// The tolerance of depth_offset at p, from the rounding of its terms.
inline double depth_tolerance(const glm::dvec3& plane, const glm::dvec3& p) {
  return 1e-9 *
         (std::abs(p.z) + std::abs(plane.x * p.x) + std::abs(plane.y * p.y) + std::abs(plane.z));
}

// Which side of a depth plane a piece lies on, within the tolerance.
enum class PlaneSide { front, back, on, both };
PlaneSide plane_side(const PolygonPiece& piece, const glm::dvec3& plane);

// Cuts a convex piece by a depth plane into the part in front (nearer the
// eye) and the part behind; either may come out empty (fewer than 3 corners).
void split_by_plane(const PolygonPiece& piece, const glm::dvec3& plane, PolygonPiece& front,
                    PolygonPiece& back);

// Whether the projections of two convex pieces do not overlap (touching
// allowed): an edge line of one with the other wholly on its outer side, by
// the separating axis theorem.
bool projections_disjoint(const PolygonPiece& a, const PolygonPiece& b);

// Paints a piece into the buffer with the shared fill rule, its depths from
// its triangle's plane, over whatever was there (the painter's algorithm).
// Returns the pixels written.
std::uint64_t paint_piece(const ProjectedScene& scene, const PolygonPiece& piece,
                          VisibilityBuffer& buffer);

}  // namespace sightline::visibility
