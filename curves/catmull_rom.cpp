// Catmull-Rom splines (Catmull and Rom 1974), written as cubic Bezier segments
// joined into one B-spline. Steps: 1. tangents by central differences;
// 2. Bezier points of each Hermite segment; 3. knots 0,0,0,0,1,1,1,...,m,m,m,m.
#include "curves/catmull_rom.h"

#include <vector>

#include "curves/control_points.h"

namespace sightline::curves {

template <glm::length_t N>
BSplineCurve<N> catmull_rom(std::span<const glm::vec<N, double>> q) {
  check_control_points<N>(q, {}, 2);
  const int m = static_cast<int>(q.size()) - 1;
  // Step 1.
  std::vector<glm::vec<N, double>> tangent(m + 1);
  tangent[0] = q[1] - q[0];
  tangent[m] = q[m] - q[m - 1];
  for (int i = 1; i < m; ++i) tangent[i] = 0.5 * (q[i + 1] - q[i - 1]);
  // Step 2.
  std::vector<glm::vec<N, double>> points;
  points.reserve(3 * m + 1);
  points.push_back(q[0]);
  for (int i = 0; i < m; ++i) {
    points.push_back(q[i] + tangent[i] / 3.0);
    points.push_back(q[i + 1] - tangent[i + 1] / 3.0);
    points.push_back(q[i + 1]);
  }
  // Step 3.
  std::vector<double> knots(4, 0.0);
  for (int i = 1; i < m; ++i) knots.insert(knots.end(), 3, static_cast<double>(i));
  knots.insert(knots.end(), 4, static_cast<double>(m));
  const int count = static_cast<int>(points.size());
  return BSplineCurve<N>(std::move(points), KnotVector::nonuniform(std::move(knots), count, 4));
}

template BSplineCurve<2> catmull_rom<2>(std::span<const glm::dvec2>);
template BSplineCurve<3> catmull_rom<3>(std::span<const glm::dvec3>);

}  // namespace sightline::curves
