#pragma once

#include <cstdint>
#include <vector>

#include "meshing/polyhedron.h"
#include "visibility/edge_selection.h"

namespace sightline::visibility {

// Contour lines: the level sets z = base + k * interval of the height z.
struct ContourOptions {
  double interval = 1.0;  // world units, > 0
  double base = 0.0;
};

// The most levels that contour_lines draws across one set of faces, and the
// most pieces (10 million: more than any drawing shows).
constexpr double kMaxContourLevels = 100000;
constexpr double kMaxContourPieces = 1e7;

// The contour lines of the faces [first_face, end_face) of the mesh (in world
// coordinates), as segments of EdgeKind::contour, one straight piece for each
// level and fan triangle it crosses, on the face it lies on (face0; face1 is
// -1), so that the face never hides it. A vertex at a level counts as above
// it, so a level through a vertex, or along an edge, gives one line, not two;
// the point where a level crosses an edge is computed from the edge's lower
// end, so both faces of the edge give the same point. Throws
// core::InputError when the interval is not positive and finite, when the
// faces' height range holds more than kMaxContourLevels levels, or when the
// levels would cross the faces more than kMaxContourPieces times.
std::vector<WorldSegment> contour_lines(const meshing::Polyhedron& mesh, std::uint32_t first_face,
                                        std::uint32_t end_face, const ContourOptions& options);

}  // namespace sightline::visibility
