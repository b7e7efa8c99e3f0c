#pragma once

#include "visibility/projected_scene.h"
#include "visibility/visibility_buffer.h"

namespace sightline::visibility {

// The Weiler-Atherton hidden-surface algorithm: the polygon nearest the eye
// clips all others into the parts inside and outside its projection; inside,
// what lies behind it is removed, and a piece in front of it (after splitting
// penetrating ones by its plane) becomes the clip polygon for that region,
// recursively; the outside list is treated the same way. The visible pieces
// are disjoint and are painted with the shared fill rule. Throws
// core::InputError when the work passes the limits of check_solver_work.
// Work: tests (polygon pairs looked at), clips,
// inside_pieces, outside_pieces, recursions, splits, visible_pieces,
// unresolved (0 on proper input).
VisibilityBuffer solve_weiler_atherton(const ProjectedScene& scene, SolverStats& stats);

}  // namespace sightline::visibility
