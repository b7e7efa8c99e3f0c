#pragma once

#include "visibility/projected_scene.h"
#include "visibility/visibility_buffer.h"

namespace sightline::visibility {

// Watkins' scan-line algorithm: an edge table by first scan line, an active
// edge table kept in x order, and a polygon table whose in/out flags flip at
// each crossing; along each span between crossings the depths of the
// polygons that are in are compared at the span's ends, and a span whose ends
// disagree (penetrating polygons) is cut where the two planes cross. Work:
// rows, active_edges, spans, span_splits, depth_evaluations.
VisibilityBuffer solve_watkins_scanline(const ProjectedScene& scene, SolverStats& stats);

}  // namespace sightline::visibility
