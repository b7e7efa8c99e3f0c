#pragma once

// The brute-force reference for the visible-line algorithms, written apart
// from them: sample points along each edge in world coordinates, and test each
// sample against every face by casting the viewing ray in world space (no
// normalized space, no grid, no events).
#include <vector>

#include <glm/glm.hpp>

#include "meshing/polyhedron.h"
#include "visibility/camera.h"

namespace sightline::test {

// Whether the world point p, seen in `view`, is hidden by a face of the mesh
// other than `skip0` and `skip1`: the viewing ray from the point toward the
// eye meets the face strictly nearer than the point and beyond the near plane
// (Moller-Trumbore, in world coordinates). `margin` shrinks (> 0) or grows
// (< 0) every triangle by that much of its barycentric range, so that callers
// can tell clear cases from ties on an outline. Faces are fanned into
// triangles from the face's first vertex (the scenes' faces are convex);
// edge-on ones hide nothing.
inline bool reference_hidden(const meshing::Polyhedron& mesh, const visibility::View& view,
                             const glm::dvec3& p, int skip0, int skip1, double margin = 0.0) {
  const glm::dvec3 eye = view.camera.eye;
  const bool ortho = view.camera.projection == visibility::Projection::orthographic;
  const glm::dvec3 dir = ortho ? view.forward : glm::normalize(p - eye);
  const glm::dvec3 origin = ortho ? p - dir * glm::dot(p - eye, dir) : eye;
  const double s_point = glm::dot(p - origin, dir);
  for (auto f : mesh.faces()) {
    if (f.idx() == skip0 || f.idx() == skip1) continue;
    std::vector<glm::dvec3> poly;
    // The fan from the face's first vertex, as the algorithms triangulate a
    // convex polygon (a non-planar polygon's coverage depends on the diagonal).
    for (auto v : f.vertices()) poly.push_back(meshing::to_glm(mesh.point(v)));
    for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
      const glm::dvec3 a = poly[0], e1 = poly[i] - a, e2 = poly[i + 1] - a;
      const glm::dvec3 n = glm::cross(e1, e2);
      if (std::abs(glm::dot(n, dir)) <= 1e-12 * glm::length(n)) continue;  // edge-on
      const glm::dvec3 pv = glm::cross(dir, e2);
      const double det = glm::dot(e1, pv);
      const glm::dvec3 tv = origin - a;
      const double u = glm::dot(tv, pv) / det;
      const glm::dvec3 qv = glm::cross(tv, e1);
      const double v = glm::dot(dir, qv) / det;
      const double s = glm::dot(e2, qv) / det;
      if (u < margin || v < margin || u + v > 1.0 - margin) continue;
      if (!(s < s_point - 1e-9 * std::abs(s_point))) continue;  // not strictly nearer
      const glm::dvec3 hit = origin + s * dir;
      if (glm::dot(hit - eye, view.forward) < view.near) continue;  // clipped away
      return true;
    }
  }
  return false;
}

}  // namespace sightline::test
