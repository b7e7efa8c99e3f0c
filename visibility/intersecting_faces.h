#pragma once

#include <cstdint>
#include <vector>

#include "meshing/polyhedron.h"

namespace sightline::visibility {

// Two faces by index, a < b.
struct FacePair {
  std::uint32_t a = 0, b = 0;
};

// The pairs of faces that share a point but no vertex (faces joined at a
// vertex or an edge are never a pair), sorted. Candidate pairs come from a
// uniform grid over the faces' boxes in the plane of the two longest axes of
// the mesh's box, are screened by box overlap and plane sides, and are
// decided exactly on the faces' fan triangles (triangulate_polygon).
std::vector<FacePair> intersecting_face_pairs(const meshing::Polyhedron& mesh);

// Per face: whether it shares a point with a face to which it is not joined
// (no common vertex), as where the teapot's handle and spout pierce its body.
// Only such faces can be pierced by an edge of the mesh, so Appel's algorithm
// tests piercings against them alone. It depends on the mesh, not the view:
// the faces of intersecting_face_pairs.
std::vector<char> intersecting_faces(const meshing::Polyhedron& mesh);

}  // namespace sightline::visibility
