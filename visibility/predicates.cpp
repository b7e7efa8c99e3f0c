#include "visibility/predicates.h"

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

}  // namespace sightline::visibility
