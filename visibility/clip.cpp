#include "visibility/clip.h"

namespace sightline::visibility {

namespace {

// The point where the segment a-b meets the near plane, computed from the end
// with the smaller index first so that both faces of a shared edge get the
// same bits.
glm::dvec3 near_crossing(const glm::dvec3& a, const glm::dvec3& b, double near) {
  const double t = (-a.z - near) / (b.z - a.z);
  glm::dvec3 p = a + t * (b - a);
  p.z = -near;
  return p;
}

}  // namespace

std::optional<std::pair<double, double>> clip_segment_near(const glm::dvec3& a, const glm::dvec3& b,
                                                           double near) {
  const double wa = -a.z - near, wb = -b.z - near;  // >= 0 where kept
  if (wa < 0.0 && wb < 0.0) return std::nullopt;
  if (wa >= 0.0 && wb >= 0.0) return std::pair{0.0, 1.0};
  const double t = wa / (wa - wb);
  return wa >= 0.0 ? std::pair{0.0, t} : std::pair{t, 1.0};
}

void clip_polygon_near(std::span<const glm::dvec3> polygon, double near,
                       std::vector<ClippedVertex>& out) {
  out.clear();
  const int n = static_cast<int>(polygon.size());
  for (int i = 0; i < n; ++i) {
    const glm::dvec3& a = polygon[i];
    const glm::dvec3& b = polygon[(i + 1) % n];
    const bool a_in = -a.z >= near, b_in = -b.z >= near;
    if (a_in) out.push_back({a, i, i});
    if (a_in != b_in) {
      // The crossing of a shared edge is computed in one fixed direction
      // (from the kept end) so that neighbouring faces agree exactly.
      const glm::dvec3 p = a_in ? near_crossing(a, b, near) : near_crossing(b, a, near);
      out.push_back({p, a_in ? -1 : i, -1});
    }
  }
}

}  // namespace sightline::visibility
