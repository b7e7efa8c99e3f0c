#pragma once

// Small scenes for the visibility tests: boxes, planes, tetrahedra, random
// convex solids, joined into one mesh.
#include <array>
#include <random>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "meshing/polyhedron.h"

namespace sightline::test {

using meshing::Polyhedron;

// A new vertex at p, its normal not set (meshing::kNoNormal).
inline Polyhedron::VertexHandle add_point(Polyhedron& mesh, const glm::dvec3& p) {
  const auto v = mesh.add_vertex(meshing::to_openmesh(p));
  mesh.set_normal(v, meshing::kNoNormal);
  return v;
}

// Adds a polygon over the given points (new vertices), counter-clockwise.
inline void add_polygon(Polyhedron& mesh, const std::vector<glm::dvec3>& points) {
  std::vector<Polyhedron::VertexHandle> vs;
  for (const auto& p : points) vs.push_back(add_point(mesh, p));
  mesh.add_face(vs);
}

// An axis-aligned box [lo, hi] as six quads, outward, transformed by `m`.
inline void add_box(Polyhedron& mesh, const glm::dvec3& lo, const glm::dvec3& hi,
                    const glm::dmat4& m = glm::dmat4(1.0)) {
  std::array<Polyhedron::VertexHandle, 8> v;
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 p(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
    v[i] = add_point(mesh, glm::dvec3(m * glm::dvec4(p, 1.0)));
  }
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) mesh.add_face({v[f[0]], v[f[1]], v[f[2]], v[f[3]]});
}

// The square [-s, s]^2 at height z, facing +z.
inline void add_floor(Polyhedron& mesh, double s, double z = 0.0) {
  add_polygon(mesh, {{-s, -s, z}, {s, -s, z}, {s, s, z}, {-s, s, z}});
}

// A floor of cells x cells unit squares centred on the origin at height z,
// facing +z, its grid lines the edges of the squares (one welded mesh).
inline void add_floor_grid(Polyhedron& mesh, int cells, double z = 0.0) {
  std::vector<Polyhedron::VertexHandle> v;
  const double half = 0.5 * cells;
  for (int j = 0; j <= cells; ++j)
    for (int i = 0; i <= cells; ++i)
      v.push_back(add_point(mesh, glm::dvec3(i - half, j - half, z)));
  const auto at = [&](int i, int j) { return v[std::size_t(j) * (cells + 1) + i]; };
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i)
      mesh.add_face({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
}

// A tetrahedron over four points (reoriented so that its faces point out).
inline void add_tetrahedron(Polyhedron& mesh, std::array<glm::dvec3, 4> p) {
  if (glm::dot(glm::cross(p[1] - p[0], p[2] - p[0]), p[3] - p[0]) > 0.0) std::swap(p[1], p[2]);
  std::array<Polyhedron::VertexHandle, 4> v;
  for (int i = 0; i < 4; ++i) v[i] = add_point(mesh, p[i]);
  mesh.add_face({v[0], v[1], v[2]});
  mesh.add_face({v[0], v[3], v[1]});
  mesh.add_face({v[1], v[3], v[2]});
  mesh.add_face({v[2], v[3], v[0]});
}

// `count` randomly placed, sized and rotated boxes in [-2, 2]^3.
inline Polyhedron random_boxes(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Polyhedron mesh;
  for (int i = 0; i < count; ++i) {
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), 1.5 * glm::dvec3(u(rng), u(rng), u(rng)));
    m = glm::rotate(m, 3.0 * u(rng), glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)) + 1e-3));
    const glm::dvec3 half(0.2 + 0.4 * std::abs(u(rng)), 0.2 + 0.4 * std::abs(u(rng)),
                          0.2 + 0.4 * std::abs(u(rng)));
    add_box(mesh, -half, half, m);
  }
  return mesh;
}

}  // namespace sightline::test
