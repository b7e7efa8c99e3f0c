#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/big_vector.h"
#include "meshing/polyhedron.h"
#include "visibility/camera.h"
#include "visibility/edge_selection.h"

namespace sightline::visibility {

// What every view of a mesh asks of each of its faces and what is the same
// from every eye, gathered once in arrays indexed by face: so that a frame
// reads it in order instead of walking the faces' halfedges again (a world
// keeps one for its frames: face_table(world)).
struct FaceTable {
  core::BigBuffer<glm::dvec3> normal;    // face_normal's: Newell's sums, not unit
  core::BigBuffer<glm::dvec3> centroid;  // of the face's vertices
  // A triangle's vertices from the face's first (the target of its
  // halfedge) around; {-1, -1, -1} for a face of more sides.
  core::BigBuffer<std::array<int, 3>> triangle;
  // Whether an edge of the face has no face on its other side.
  core::BigBuffer<std::uint8_t> on_boundary;

  std::size_t size() const { return normal.size(); }
};

// The table of the mesh's faces (in parallel).
FaceTable face_table(const meshing::Polyhedron& mesh);

// The facing of every face as seen from the view: face_facing's, from the
// table.
std::vector<Facing> face_facing(const FaceTable& faces, const View& view);

}  // namespace sightline::visibility
