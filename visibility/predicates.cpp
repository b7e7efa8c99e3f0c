#include "visibility/predicates.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

namespace sightline::visibility {

int orient2d_exact(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  const auto o = CGAL::orientation(Kernel::Point_2(a.x, a.y), Kernel::Point_2(b.x, b.y),
                                   Kernel::Point_2(c.x, c.y));
  return o == CGAL::LEFT_TURN ? 1 : o == CGAL::RIGHT_TURN ? -1 : 0;
}

bool triangles_intersect(const std::array<glm::dvec3, 3>& a, const std::array<glm::dvec3, 3>& b) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  auto point = [](const glm::dvec3& p) { return Kernel::Point_3(p.x, p.y, p.z); };
  const Kernel::Triangle_3 ta(point(a[0]), point(a[1]), point(a[2]));
  const Kernel::Triangle_3 tb(point(b[0]), point(b[1]), point(b[2]));
  if (ta.is_degenerate() || tb.is_degenerate()) return false;
  return CGAL::do_intersect(ta, tb);
}

std::optional<std::array<glm::dvec3, 2>> triangle_crossing(const std::array<glm::dvec3, 3>& a,
                                                           unsigned a_edges,
                                                           const std::array<glm::dvec3, 3>& b,
                                                           unsigned b_edges) {
  using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
  using Point = Kernel::Point_3;
  auto corners = [](const std::array<glm::dvec3, 3>& t) {
    return std::array<Point, 3>{Point(t[0].x, t[0].y, t[0].z), Point(t[1].x, t[1].y, t[1].z),
                                Point(t[2].x, t[2].y, t[2].z)};
  };
  const auto pa = corners(a), pb = corners(b);
  const Kernel::Triangle_3 ta(pa[0], pa[1], pa[2]), tb(pb[0], pb[1], pb[2]);
  if (ta.is_degenerate() || tb.is_degenerate()) return std::nullopt;
  if (CGAL::coplanar(pa[0], pa[1], pa[2], pb[0]) && CGAL::coplanar(pa[0], pa[1], pa[2], pb[1]) &&
      CGAL::coplanar(pa[0], pa[1], pa[2], pb[2]))
    return std::nullopt;
  const auto meet = CGAL::intersection(ta, tb);
  if (!meet) return std::nullopt;
  const auto* segment = boost::get<Kernel::Segment_3>(&*meet);
  if (!segment) return std::nullopt;
  // Along a masked edge: both ends on that edge's line.
  auto on_edge = [&](const std::array<Point, 3>& t, unsigned mask) {
    for (int k = 0; k < 3; ++k) {
      if (!(mask >> k & 1u)) continue;
      const Point &p = t[k], &q = t[(k + 1) % 3];
      if (CGAL::collinear(p, q, segment->source()) && CGAL::collinear(p, q, segment->target()))
        return true;
    }
    return false;
  };
  if (on_edge(pa, a_edges) || on_edge(pb, b_edges)) return std::nullopt;
  // From the exact values (not the lazy kernel's intervals), so that one
  // point rounds to the same doubles whichever construction made it.
  auto rounded = [](const Point& p) {
    return glm::dvec3(CGAL::to_double(CGAL::exact(p.x())), CGAL::to_double(CGAL::exact(p.y())),
                      CGAL::to_double(CGAL::exact(p.z())));
  };
  return std::array<glm::dvec3, 2>{rounded(segment->source()), rounded(segment->target())};
}

}  // namespace sightline::visibility
