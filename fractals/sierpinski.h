#pragma once

#include <array>
#include <vector>

#include <glm/glm.hpp>

#include "meshing/polyhedron.h"

namespace sightline::fractals {

using Triangle2 = std::array<glm::dvec2, 3>;

// The largest depths: 3^13 = 1.6M triangles, 4^10 = 1M tetrahedra.
constexpr int kMaxGasketDepth = 13;
constexpr int kMaxTetrahedronDepth = 10;

// The Sierpinski gasket at `depth`: the unit equilateral triangle (0, 0), (1, 0),
// (1/2, sqrt(3)/2) with the middle quarter removed, recursively; 3^depth
// counter-clockwise triangles of side 2^-depth. Throws core::InputError for a
// depth outside 0..kMaxGasketDepth.
std::vector<Triangle2> sierpinski_gasket(int depth);

// The gasket as a flat mesh in z = 0, normals +z; each triangle has its own
// corners (neighbouring triangles touch at a single point, which a manifold
// mesh cannot share).
meshing::Polyhedron sierpinski_gasket_mesh(int depth);

// The Sierpinski tetrahedron at `depth`: the regular tetrahedron of edge 1
// (base in z = 0, centred on the z axis) replaced by its four corner
// tetrahedra of half the size, recursively; 4^depth closed tetrahedra with
// outward normals, each with its own corners. Euler characteristic 2 * 4^depth.
// Throws core::InputError for a depth outside 0..kMaxTetrahedronDepth.
meshing::Polyhedron sierpinski_tetrahedron(int depth);

}  // namespace sightline::fractals
