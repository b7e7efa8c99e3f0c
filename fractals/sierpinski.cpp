// The Sierpinski gasket and tetrahedron (Sierpinski 1915): P_{k+1} = F(P_k)
// with F replacing each simplex by its corner simplices of half the size
// (three triangles, four tetrahedra), through iterate().
#include "fractals/sierpinski.h"

#include <cmath>
#include <string>

#include "core/input_error.h"
#include "fractals/iterate.h"

namespace sightline::fractals {

namespace {

void check_depth(int depth, int most, const char* what) {
  if (depth < 0 || depth > most) {
    throw core::InputError(std::string(what) + " depth " + std::to_string(depth) +
                           " must be within 0.." + std::to_string(most));
  }
}

using Tetrahedron = std::array<glm::dvec3, 4>;

}  // namespace

std::vector<Triangle2> sierpinski_gasket(int depth) {
  check_depth(depth, kMaxGasketDepth, "Sierpinski gasket");
  const Triangle2 unit{{{0.0, 0.0}, {1.0, 0.0}, {0.5, std::sqrt(3.0) / 2.0}}};
  return iterate(std::vector<Triangle2>{unit}, depth, [](std::vector<Triangle2> level, int) {
    std::vector<Triangle2> next;
    next.reserve(level.size() * 3);
    for (const Triangle2& t : level) {
      const glm::dvec2 ab = 0.5 * (t[0] + t[1]), bc = 0.5 * (t[1] + t[2]), ca = 0.5 * (t[2] + t[0]);
      next.push_back({t[0], ab, ca});
      next.push_back({ab, t[1], bc});
      next.push_back({ca, bc, t[2]});
    }
    return next;
  });
}

meshing::Polyhedron sierpinski_gasket_mesh(int depth) {
  const auto triangles = sierpinski_gasket(depth);
  meshing::Polyhedron mesh;
  mesh.reserve(3 * triangles.size(), 3 * triangles.size(), triangles.size());
  for (const Triangle2& t : triangles) {
    std::array<meshing::Polyhedron::VertexHandle, 3> v;
    for (int k = 0; k < 3; ++k) {
      v[k] = mesh.add_vertex({t[k].x, t[k].y, 0.0});
      mesh.set_normal(v[k], {0.0, 0.0, 1.0});
    }
    mesh.add_face(v[0], v[1], v[2]);
  }
  mesh.update_face_normals();
  return mesh;
}

meshing::Polyhedron sierpinski_tetrahedron(int depth) {
  check_depth(depth, kMaxTetrahedronDepth, "Sierpinski tetrahedron");
  const double r = 1.0 / std::sqrt(3.0), height = std::sqrt(2.0 / 3.0);
  const Tetrahedron unit{
      {{r, 0.0, 0.0}, {-0.5 * r, 0.5, 0.0}, {-0.5 * r, -0.5, 0.0}, {0.0, 0.0, height}}};
  const auto tetrahedra =
      iterate(std::vector<Tetrahedron>{unit}, depth, [](std::vector<Tetrahedron> level, int) {
        std::vector<Tetrahedron> next;
        next.reserve(level.size() * 4);
        for (const Tetrahedron& t : level) {
          for (int corner = 0; corner < 4; ++corner) {
            Tetrahedron half;
            for (int k = 0; k < 4; ++k) half[k] = 0.5 * (t[corner] + t[k]);
            next.push_back(half);
          }
        }
        return next;
      });
  meshing::Polyhedron mesh;
  mesh.reserve(4 * tetrahedra.size(), 6 * tetrahedra.size(), 4 * tetrahedra.size());
  for (const Tetrahedron& t : tetrahedra) {
    std::array<meshing::Polyhedron::VertexHandle, 4> v;
    for (int k = 0; k < 4; ++k) v[k] = mesh.add_vertex(meshing::to_openmesh(t[k]));
    // Base seen from below (clockwise from above), then the sides counter-clockwise from outside.
    mesh.add_face(v[0], v[2], v[1]);
    mesh.add_face(v[0], v[1], v[3]);
    mesh.add_face(v[1], v[2], v[3]);
    mesh.add_face(v[2], v[0], v[3]);
  }
  mesh.update_face_normals();
  mesh.update_vertex_normals();
  return mesh;
}

}  // namespace sightline::fractals
