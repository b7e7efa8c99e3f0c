#pragma once

#include "visibility/projected_scene.h"
#include "visibility/visibility_buffer.h"

namespace sightline::visibility {

// Warnock's area subdivision: a window of pixels is drawn at once when it is
// simple (nothing in it; one triangle in it; a triangle that surrounds it in
// front of all others there) and is otherwise cut into four, down to single
// pixels, which take the nearest triangle covering their centre. Work:
// windows, subdivisions, pixel_windows, classifications.
VisibilityBuffer solve_warnock(const ProjectedScene& scene, SolverStats& stats);

}  // namespace sightline::visibility
