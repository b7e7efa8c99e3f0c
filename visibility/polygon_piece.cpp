#include "visibility/polygon_piece.h"

#include <algorithm>

namespace sightline::visibility {

void PolygonPiece::update() {
  box = Box2{};
  z_min = 1e300;
  z_max = -1e300;
  for (const auto& q : p) {
    box.add({q.x, q.y});
    z_min = std::min(z_min, q.z);
    z_max = std::max(z_max, q.z);
  }
}

PolygonPiece whole_triangle(const ProjectedScene& scene, std::uint32_t k) {
  PolygonPiece piece;
  const ProjectedTriangle& t = scene.triangles[k];
  piece.p.assign(t.p.begin(), t.p.end());
  piece.triangle = k;
  piece.update();
  return piece;
}

PlaneSide plane_side(const PolygonPiece& piece, const glm::dvec3& plane) {
  bool front = false, back = false;
  for (const auto& q : piece.p) {
    const double f = depth_offset(plane, q), tol = depth_tolerance(plane, q);
    front = front || f < -tol;
    back = back || f > tol;
  }
  return front && back ? PlaneSide::both
         : front       ? PlaneSide::front
         : back        ? PlaneSide::back
                       : PlaneSide::on;
}

void split_by_plane(const PolygonPiece& piece, const glm::dvec3& plane, PolygonPiece& front,
                    PolygonPiece& back) {
  front.p.clear();
  back.p.clear();
  front.triangle = back.triangle = piece.triangle;
  const std::size_t n = piece.p.size();
  auto offset = [&](const glm::dvec3& q) {
    const double f = depth_offset(plane, q);
    return std::abs(f) <= depth_tolerance(plane, q) ? 0.0 : f;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3 &a = piece.p[i], &b = piece.p[(i + 1) % n];
    const double fa = offset(a), fb = offset(b);
    if (fa <= 0.0) front.p.push_back(a);
    if (fa >= 0.0) back.p.push_back(a);
    if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0)) {
      const glm::dvec3 m = a + (fa / (fa - fb)) * (b - a);
      front.p.push_back(m);
      back.p.push_back(m);
    }
  }
  front.update();
  back.update();
}

bool projections_disjoint(const PolygonPiece& a, const PolygonPiece& b) {
  auto separates = [](const PolygonPiece& s, const PolygonPiece& o) {
    const std::size_t n = s.p.size();
    // The orientation of s: the sign of its doubled area.
    double area = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto &p = s.p[i], &q = s.p[(i + 1) % n];
      area += p.x * q.y - p.y * q.x;
    }
    const double sign = area > 0.0 ? 1.0 : -1.0;
    for (std::size_t i = 0; i < n; ++i) {
      const glm::dvec2 p(s.p[i]), q(s.p[(i + 1) % n]);
      const glm::dvec2 e = q - p;
      const double tol =
          1e-9 * (std::abs(e.x) + std::abs(e.y)) * (std::abs(p.x) + std::abs(p.y) + 1.0);
      bool all_out = true;
      for (const auto& r : o.p) {
        const double f = sign * (e.x * (r.y - p.y) - e.y * (r.x - p.x));  // > 0: inside
        if (f > tol) {
          all_out = false;
          break;
        }
      }
      if (all_out) return true;
    }
    return false;
  };
  return separates(a, b) || separates(b, a);
}

std::uint64_t paint_piece(const ProjectedScene& scene, const PolygonPiece& piece,
                          VisibilityBuffer& buffer) {
  thread_local std::vector<glm::dvec2> points;
  points.clear();
  for (const auto& q : piece.p) points.emplace_back(q.x, q.y);
  const ProjectedTriangle& t = scene.triangles[piece.triangle];
  std::uint64_t written = 0;
  scan_convert_polygon(points, {0, 0, buffer.width, buffer.height}, [&](int row, int x0, int x1) {
    for (int x = x0; x < x1; ++x) {
      buffer.triangle[buffer.index(x, row)] = static_cast<std::int32_t>(piece.triangle);
      buffer.depth[buffer.index(x, row)] = t.depth_at({x + 0.5, row + 0.5});
    }
    written += static_cast<std::uint64_t>(x1 - x0);
  });
  return written;
}

}  // namespace sightline::visibility
