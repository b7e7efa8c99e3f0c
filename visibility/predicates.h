#pragma once

#include <array>
#include <cmath>
#include <optional>

#include <glm/glm.hpp>

namespace sightline::visibility {

// The sign of the orientation of the triangle (a, b, c) in the plane: +1 when
// c lies to the left of the directed line a -> b (counter-clockwise in a
// y-up frame), -1 to the right, 0 when the three are collinear. Exact for
// every double input: a floating-point filter (Shewchuk's error bound) with
// CGAL's exact predicate behind it, so that the decisions of the
// visible-line algorithms (which side of an edge a point lies on) never
// contradict each other at shared edges and vertices.
inline int orient2d(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c);

// Whether two triangles in space share a point (exact: CGAL's do_intersect
// with filtered predicates).
bool triangles_intersect(const std::array<glm::dvec3, 3>& a, const std::array<glm::dvec3, 3>& b);

// The segment along which two triangles in space cross: constructed exactly
// (CGAL's exact kernel) and then rounded to doubles, so that the crossing of
// one edge with one plane is the same point in every pair that meets it.
// None when they do not meet, meet in a point, lie in one plane, or meet
// along an edge of either whose bit is set in its mask (bit k: the edge from
// corner k to corner k + 1), which touches the other triangle without
// crossing it.
std::optional<std::array<glm::dvec3, 2>> triangle_crossing(const std::array<glm::dvec3, 3>& a,
                                                           unsigned a_edges,
                                                           const std::array<glm::dvec3, 3>& b,
                                                           unsigned b_edges);

// The exact sign where the filter cannot decide (CGAL's filtered predicate).
int orient2d_exact(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c);

inline int orient2d(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  // Shewchuk's orient2dfast with the error bound of his adaptive orient2d:
  // when |det| exceeds it the sign of the rounded determinant is certain.
  const double left = (a.x - c.x) * (b.y - c.y);
  const double right = (a.y - c.y) * (b.x - c.x);
  const double det = left - right;
  const double bound = 3.3306690738754716e-16 * (std::abs(left) + std::abs(right));
  if (det > bound) return 1;
  if (-det > bound) return -1;
  return orient2d_exact(a, b, c);
}

}  // namespace sightline::visibility
