#pragma once

#include "meshing/polyhedron.h"
#include "meshing/raster.h"
#include "visibility/projected_scene.h"
#include "visibility/shading.h"
#include "visibility/solvers.h"
#include "visibility/visibility_buffer.h"
#include "visibility/world.h"

namespace sightline::visibility {

// A shaded image and how it was made.
struct Rendering {
  ProjectedScene scene;
  VisibilityBuffer
      buffer;  // the A-buffer's only at S = 1 (else subsample_buffer(scene, fragments))
  FragmentBuffer fragments;  // the A-buffer's resolved fragments (its solver only)
  SolverStats stats;
  ShadeReport shading;
  meshing::Raster image;  // RGB, linear light
  double project_ms = 0.0;
  double solve_ms = 0.0;  // visibility alone: the solver's time less stats.build_ms
  double shade_ms = 0.0;
};

// The pipeline of `sightline render`: the world's mesh projected for the view
// (back faces of closed parts culled, faces cut at the near plane), the
// solver's visibility buffer, then the shading of every pixel, each face with
// its object's material (the options' where it has none). Where the options
// have no lights, default_lights(view) are used. With antialias S > 1
// (supersampling, at most kMaxAntialias), the view is rendered at S times its
// size, so that each pixel holds S x S subsamples centred at ((i + 0.5) / S,
// (j + 0.5) / S) of it, and each pixel of the image is the mean of its
// subsamples in linear light; the scene and buffer are the supersampled ones.
// A solver with fragments (the A-buffer) takes the same subsamples itself:
// its fragments from the scene projected at S times the size, shaded once
// each (shade_fragments). With shadows, the world's shadow_hierarchy is
// used (built by the first such image, kept for the next).
Rendering render(const World& world, const View& view, const HiddenSurfaceSolver& solver,
                 const ShadingOptions& shading = {}, int antialias = 1);

// The most subsamples along each side of a pixel.
constexpr int kMaxAntialias = 8;

// The same for a world of one mesh.
Rendering render(const meshing::Polyhedron& mesh, const View& view,
                 const HiddenSurfaceSolver& solver, const ShadingOptions& shading = {},
                 int antialias = 1);

// The pixels where something is seen: of the buffer (the supersampled one's
// subsamples), or of the A-buffer's pixels those with a fragment.
std::size_t covered_pixels(const Rendering& rendering);

// The visibility buffer as an image for people: each mesh face in a colour
// of its own (a hash of its index), the background white.
meshing::Raster face_id_image(const ProjectedScene& scene, const VisibilityBuffer& buffer);

// Bytes a rendering of width x height pixels takes (buffers and image),
// for core::check_memory before the work.
inline double rendering_bytes(int width, int height) {
  return 36.0 * width * height;
}

// The visibility buffer as a two-channel float image: the mesh face seen at
// each pixel (-1 for none) and its distance from the eye along the view axis
// (infinite for none), for `render --ids`.
meshing::Raster face_depth_image(const ProjectedScene& scene, const VisibilityBuffer& buffer);

// One white directional light from over the viewer's left shoulder.
std::vector<Light> default_lights(const View& view);

}  // namespace sightline::visibility
