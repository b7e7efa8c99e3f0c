#pragma once

#include "visibility/projected_scene.h"
#include "visibility/visibility_buffer.h"

namespace sightline::visibility {

// The depth-buffer algorithm (Catmull 1974): every triangle is scan-converted
// with the shared fill rule and, at each pixel centre it covers, kept when it
// is nearer than what the pixel holds. Ties keep the earlier triangle. The
// triangles are split into runs done in parallel, each into a buffer of its
// own, merged so that the answer is the one loop's. Work: depth_tests,
// writes (into the runs' buffers).
VisibilityBuffer solve_z_buffer(const ProjectedScene& scene, SolverStats& stats);

}  // namespace sightline::visibility
