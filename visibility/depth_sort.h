#pragma once

#include "visibility/projected_scene.h"
#include "visibility/visibility_buffer.h"

namespace sightline::visibility {

// The depth-sort algorithm of Newell, Newell and Sancha: polygons sorted by
// their farthest depth are painted back to front, after the tests in order
// (x extents, y extents, P wholly behind Q's plane, Q wholly in front of P's
// plane, disjoint projections) show that the next one, P, hides none of the
// polygons it overlaps in depth; otherwise Q is moved ahead of P, and a cyclic
// or penetrating pair is split by one's plane. Work: polygons, comparisons,
// test1..test5 (passes of each test), moves, splits, painted_px, unresolved
// (pairs no split could order, painted as they stood; 0 on proper input).
// Throws core::InputError when the comparisons or splits pass the limits of
// check_solver_work.
VisibilityBuffer solve_depth_sort(const ProjectedScene& scene, SolverStats& stats);

}  // namespace sightline::visibility
