#pragma once

#include <vector>

#include "meshing/polyhedron.h"
#include "visibility/edge_selection.h"

namespace sightline::visibility {

// The most intersection pieces intersection_lines makes (far more than any
// drawing shows); more throws core::InputError.
constexpr std::size_t kMaxIntersectionPieces = 10'000'000;

// The lines where faces of the mesh cross (of one object or two), as
// segments of EdgeKind::intersection on both faces they lie on (face0 <
// face1), so that neither hides them: for every pair of intersecting_face_pairs,
// the segment where each fan triangle of one crosses each fan triangle of the
// other (triangle_crossing: exact constructions, rounded, so that pieces of
// neighbouring triangles meet bit for bit and chain into polylines). Faces
// joined at a vertex or an edge, coplanar faces, and faces that only touch
// along an edge of either (a box standing on a floor) give none. Throws
// core::InputError past kMaxIntersectionPieces.
std::vector<WorldSegment> intersection_lines(const meshing::Polyhedron& mesh);

}  // namespace sightline::visibility
