#include "visibility/predicates.h"

#include <cmath>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace sightline::visibility {

int orient2d(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  // Shewchuk's orient2dfast with the error bound of his adaptive orient2d:
  // when |det| exceeds it the sign of the rounded determinant is certain.
  const double left = (a.x - c.x) * (b.y - c.y);
  const double right = (a.y - c.y) * (b.x - c.x);
  const double det = left - right;
  const double bound = 3.3306690738754716e-16 * (std::abs(left) + std::abs(right));
  if (det > bound) return 1;
  if (-det > bound) return -1;
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  const auto o = CGAL::orientation(Kernel::Point_2(a.x, a.y), Kernel::Point_2(b.x, b.y),
                                   Kernel::Point_2(c.x, c.y));
  return o == CGAL::LEFT_TURN ? 1 : o == CGAL::RIGHT_TURN ? -1 : 0;
}

}  // namespace sightline::visibility
