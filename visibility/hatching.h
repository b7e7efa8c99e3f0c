#pragma once

#include <string>
#include <vector>

#include "visibility/edge_selection.h"
#include "visibility/projected_scene.h"
#include "visibility/shading.h"
#include "visibility/world.h"

namespace sightline::visibility {

// Tone drawn with lines, for pen plotters. The tone is the render pipeline's
// Gouraud intensity (shading.h: ambient and diffuse light at the vertices,
// interpolated across each triangle in the world, that is perspective-
// correctly) as a luminance (Rec. 709 weights of its linear RGB). Family k
// is a set of parallel lines in the image, `spacing` pixels apart at
// angles[k] degrees (counter-clockwise from the image's x axis as seen), on
// one lattice for the whole image (offsets that are multiples of the
// spacing), drawn where the tone is below levels[k]: so darker regions get
// more families, crossing each other.
struct HatchOptions {
  double spacing = 4.0;  // pixels, > 0
  std::vector<double> angles{45.0, -45.0, 90.0};
  std::vector<double> levels{0.7, 0.45, 0.2};  // one per angle
  ShadingOptions shading;                      // its lights empty: default_lights(view)
};

// The most hatch pieces hatch_lines makes; more throws core::InputError.
constexpr double kMaxHatchPieces = 2e7;

// The hatch strokes of the triangles of the projected scene (of the world's
// mesh), as segments of EdgeKind::hatch on the face each lies on (face0),
// family k on layer first_layer + k: within each triangle the tone is
// linear in the world, so the region below a level is the triangle cut by one
// line, and each stroke is the lattice line clipped exactly to that region.
// Strokes of one line in neighbouring triangles meet end to end, for the
// output's chaining to join. Faces take their object's material (the
// options' where they have none). Throws core::InputError when the spacing
// is not positive and finite, when angles and levels differ in number, and
// past kMaxHatchPieces.
std::vector<WorldSegment> hatch_lines(const World& world, const ProjectedScene& scene,
                                      const HatchOptions& options, int first_layer);

// hatch_lines for a drawing: the strokes appended to `lines` on new layers
// "hatch-1", "hatch-2", ... appended to `layers` (so that each family has a
// pen of its own).
void add_hatching(const World& world, const ProjectedScene& scene, const HatchOptions& options,
                  std::vector<WorldSegment>& lines, std::vector<std::string>& layers);

}  // namespace sightline::visibility
