// Polygon triangulation by ear clipping (Meisters 1975), in the plane of the
// polygon's Newell normal:
//  1. Project onto the coordinate plane most nearly parallel to the polygon.
//  2. A convex outline (every turn the same way) is fanned from vertex 0.
//  3. Otherwise repeatedly cut off an ear: a convex vertex whose triangle with
//     its two neighbours holds no other remaining vertex.
#include "meshing/triangulate_polygon.h"

#include <algorithm>
#include <cmath>

#include "meshing/plane_equation.h"

namespace sightline::meshing {

namespace {

double cross(const glm::dvec2& o, const glm::dvec2& a, const glm::dvec2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

void fan(int n, std::vector<std::array<int, 3>>& out) {
  for (int i = 1; i + 1 < n; ++i) out.push_back({0, i, i + 1});
}

}  // namespace

void triangulate_polygon(std::span<const glm::dvec3> polygon,
                         std::vector<std::array<int, 3>>& out) {
  out.clear();
  const int n = static_cast<int>(polygon.size());
  if (n < 3) return;
  if (n == 3) {
    out.push_back({0, 1, 2});
    return;
  }
  // 1. The plane of projection, oriented so that the polygon runs counter-clockwise.
  const glm::dvec3 normal = newell_plane(polygon).normal();
  const glm::dvec3 a = glm::abs(normal);
  const int drop = a.x >= a.y && a.x >= a.z ? 0 : a.y >= a.z ? 1 : 2;
  const int u = drop == 0 ? 1 : 0, v = drop == 2 ? 1 : 2;
  const double flip = normal[drop] < 0.0 ? -1.0 : 1.0;
  std::vector<glm::dvec2> p(n);
  for (int i = 0; i < n; ++i) p[i] = {polygon[i][u], flip * polygon[i][v]};
  // 2. Convex: the fan.
  double scale = 0.0;
  for (const auto& q : p) scale = std::max({scale, std::abs(q.x), std::abs(q.y)});
  const double tol = 1e-14 * scale * scale;
  bool convex = true;
  for (int i = 0; i < n && convex; ++i)
    convex = cross(p[i], p[(i + 1) % n], p[(i + 2) % n]) >= -tol;
  if (convex) {
    fan(n, out);
    return;
  }
  // 3. Ear clipping.
  std::vector<int> left(n);
  for (int i = 0; i < n; ++i) left[i] = i;
  int guard = 0;
  while (left.size() > 3 && guard < 2 * n * n) {
    const int m = static_cast<int>(left.size());
    bool cut = false;
    for (int k = 0; k < m && !cut; ++k, ++guard) {
      const int i0 = left[(k + m - 1) % m], i1 = left[k], i2 = left[(k + 1) % m];
      if (cross(p[i0], p[i1], p[i2]) <= tol) continue;  // reflex or flat: not an ear
      bool empty = true;
      for (int j : left) {
        if (j == i0 || j == i1 || j == i2) continue;
        if (cross(p[i0], p[i1], p[j]) >= -tol && cross(p[i1], p[i2], p[j]) >= -tol &&
            cross(p[i2], p[i0], p[j]) >= -tol) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out.push_back({i0, i1, i2});
      left.erase(left.begin() + k);
      cut = true;
    }
    if (!cut) {  // no ear: the outline crosses itself
      out.clear();
      fan(n, out);
      return;
    }
  }
  if (left.size() == 3) out.push_back({left[0], left[1], left[2]});
}

}  // namespace sightline::meshing
