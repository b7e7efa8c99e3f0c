#pragma once

#include <optional>
#include <string>

#include "meshing/tessellate_surface.h"
#include "scene/scene.h"

namespace sightline::scene {

// The scene of a command's INPUT: a scene file (.json with "objects") as it
// is, a glTF model (.gltf .glb) as scene/gltf_file.h reads it; any other
// input a scene of one object: a curve file (.json) as curves,
// a surface file (.json) or Bezier patch file (.bpt) as surfaces, an
// elevation image (.png .exr .tif .tiff) as a heightfield, a mesh file (.obj
// .off .ply .stl) as a mesh, and no input at all as the teapot. Throws
// core::InputError as the readers do, and naming the extension when it is
// none of these.
struct InputScene {
  Scene scene;
  std::string source;  // the scene file, to locate errors in it; empty for other inputs
};
InputScene input_scene(const std::string& input);

// Every teapot and surface object of the scene tessellated with `options`
// (a command's --grid over the scene file's own), each keeping its own
// iso-parameter lines.
void set_tessellation(Scene& scene, const meshing::TessellationOptions& options);

// Iso-parameter lines, iso_u x iso_v cells per patch, on every teapot and
// surface object of the scene (a command's --iso over the scene file's own).
void set_iso_lines(Scene& scene, int iso_u, int iso_v);

// Every teapot and surface object of the scene tessellated to a chordal
// tolerance of `pixels` pixels in the view's image (a command's --tol-px).
void set_image_tolerance(Scene& scene, double pixels);

// Contour lines with `options` on every object of the scene (a command's
// --contours over the scene file's own).
void set_contours(Scene& scene, const visibility::ContourOptions& options);

}  // namespace sightline::scene
