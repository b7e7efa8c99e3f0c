#pragma once

#include "visibility/bvh.h"
#include "visibility/camera.h"
#include "visibility/projected_scene.h"
#include "visibility/visibility_buffer.h"

namespace sightline::visibility {

// The ray from the near plane through the centre of pixel (px, py) (image
// coordinates, e.g. x + 0.5): from the eye's direction in perspective, along
// the view direction in orthographic views. World coordinates; t >= 0 stays
// at or beyond the near plane.
Ray pixel_ray(const View& view, double px, double py);

// Ray casting (Appel 1968): a ray through every pixel centre, met with the
// nearest triangle of the hierarchy. Buffer ids are the hierarchy's triangle
// indices and depths those of the hit points (as View::to_image gives them).
// Built once, the hierarchy serves any view. Work: rays, hits, nodes,
// triangle_tests.
VisibilityBuffer cast_rays(const Bvh& bvh, const View& view, SolverStats& stats);

// The solver: a hierarchy over the scene's triangles in world space (its time
// is build_ms), then cast_rays, depths taken from the triangles' planes.
VisibilityBuffer solve_ray_casting(const ProjectedScene& scene, SolverStats& stats);

}  // namespace sightline::visibility
