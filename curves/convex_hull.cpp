// Convex hull of control points with CGAL's 2D hull (Akl-Toussaint heuristic
// then Graham-Andrew scan, CGAL::convex_hull_2) on exact predicates.
#include "curves/convex_hull.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>

namespace sightline::curves {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point2 = Kernel::Point_2;
}  // namespace

std::vector<glm::dvec2> convex_hull(std::span<const glm::dvec2> points) {
  std::vector<Point2> input;
  input.reserve(points.size());
  for (const auto& p : points) input.emplace_back(p.x, p.y);
  std::vector<Point2> hull;
  CGAL::convex_hull_2(input.begin(), input.end(), std::back_inserter(hull));
  std::vector<glm::dvec2> result;
  result.reserve(hull.size());
  for (const auto& p : hull) result.emplace_back(p.x(), p.y());
  return result;
}

bool hull_contains(std::span<const glm::dvec2> hull, const glm::dvec2& p) {
  const Point2 q(p.x, p.y);
  if (hull.empty()) return false;
  if (hull.size() == 1) return hull[0] == p;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const glm::dvec2 a = hull[i];
    const glm::dvec2 b = hull[(i + 1) % hull.size()];
    const auto side = CGAL::orientation(Point2(a.x, a.y), Point2(b.x, b.y), q);
    if (side == CGAL::RIGHT_TURN) return false;
    if (hull.size() == 2 && side != CGAL::COLLINEAR) return false;
  }
  if (hull.size() == 2) {
    return CGAL::collinear_are_ordered_along_line(Point2(hull[0].x, hull[0].y), q,
                                                  Point2(hull[1].x, hull[1].y));
  }
  return true;
}

}  // namespace sightline::curves
