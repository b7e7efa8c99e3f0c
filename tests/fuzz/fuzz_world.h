#pragma once

// What the scene fuzz targets do with a placed scene: compose it for a small
// view framed on it (culling included), draw it with hidden lines,
// intersection lines and hatching, and render it with the A-buffer, shadows,
// a sky and haze (its materials' ramps included).
// Instancing may multiply small meshes into many faces, which the memory
// budget allows; the fuzzers keep to small worlds to stay fast.

#include <cstddef>

#include "scene/compose.h"
#include "visibility/appel.h"
#include "visibility/render.h"

namespace sightline::fuzz {

inline void draw_small_world(const scene::PlacedScene& placed) {
  std::size_t faces = 0;
  for (const auto& o : placed.objects) faces += o.mesh ? o.mesh->n_faces() : 0;
  if (faces > 200000) return;
  visibility::Camera camera;
  camera.width = 64;
  camera.height = 48;
  camera.target = placed.box.empty() ? glm::dvec3(0.0) : placed.box.center();
  const double reach = placed.box.empty() ? 1.0 : 1.0 + glm::length(placed.box.extent());
  camera.eye = camera.target + reach * glm::dvec3(4.0, -6.0, 3.0);
  if (!(glm::length(camera.eye - camera.target) < 1e200)) return;
  const visibility::View view = visibility::make_view(camera);
  // Contour lines within a thousand levels an object: the fuzzers look for
  // crashes, not for drawings of ten million pieces.
  scene::PlacedScene small = placed;
  for (auto& o : small.objects)
    if (o.contours && !(o.box.extent().z <= 1000.0 * o.contours->interval)) o.contours.reset();
  const scene::Composition composed = scene::compose(small, &view);
  visibility::HlrOptions options;
  options.edges.intersections = true;
  options.hatch = visibility::HatchOptions{};
  options.hatch->spacing = 8.0;
  (void)visibility::draw_appel(composed.world, view, options);
  visibility::ShadingOptions shading;
  shading.shadows = true;
  shading.sky = visibility::Sky{};
  shading.haze = reach;
  (void)visibility::render(composed.world, view, *visibility::find_solver("abuffer"), shading, 2);
}

}  // namespace sightline::fuzz
