#pragma once

#include <limits>

#include <glm/glm.hpp>

namespace sightline::core {

// An axis-aligned box, closed: the points p with lo <= p <= hi. A new box is
// empty (lo above hi) until a point is added.
struct Box3 {
  glm::dvec3 lo{std::numeric_limits<double>::infinity()};
  glm::dvec3 hi{-std::numeric_limits<double>::infinity()};

  bool empty() const { return !(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z); }
  void add(const glm::dvec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  void add(const Box3& b) {
    if (b.empty()) return;
    add(b.lo);
    add(b.hi);
  }
  glm::dvec3 center() const { return 0.5 * (lo + hi); }
  glm::dvec3 extent() const { return hi - lo; }
};

// The box around the eight corners of `box` moved by the affine `transform`
// (it holds every point of the box moved). Empty stays empty.
inline Box3 transformed(const Box3& box, const glm::dmat4& transform) {
  Box3 out;
  if (box.empty()) return out;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 p((corner & 1) ? box.hi.x : box.lo.x, (corner & 2) ? box.hi.y : box.lo.y,
                       (corner & 4) ? box.hi.z : box.lo.z);
    out.add(glm::dvec3(transform * glm::dvec4(p, 1.0)));
  }
  return out;
}

}  // namespace sightline::core
