#pragma once

#include "visibility/projected_scene.h"
#include "visibility/visibility_buffer.h"

namespace sightline::visibility {

// The depth-buffer algorithm (Catmull 1974): every triangle is scan-converted
// with the shared fill rule and, at each pixel centre it covers, kept when it
// is nearer than what the pixel holds. Ties keep the earlier triangle.
// Work: triangles, depth_tests, writes.
VisibilityBuffer solve_z_buffer(const ProjectedScene& scene, SolverStats& stats);

}  // namespace sightline::visibility
