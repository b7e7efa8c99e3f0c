#pragma once

#include <span>

#include <glm/glm.hpp>

#include "fractals/plane_view.h"
#include "meshing/raster.h"

namespace sightline::fractals {

// Point sets (IFS attractors, Julia sets by inverse iteration) as images: the
// number of points per pixel of `view`, mapped to ink by log(1 + count) /
// log(1 + max count), 0 where no point fell. One channel. Points outside the
// view are ignored. Throws core::InputError for a bad view.
meshing::Raster point_density(std::span<const glm::dvec2> points, const PlaneView& view);

// Ink on paper: density 0 is the paper colour, 1 the ink colour (linear RGB).
meshing::Raster ink_image(const meshing::Raster& density, glm::dvec3 ink = {0.02, 0.18, 0.05},
                          glm::dvec3 paper = {1.0, 1.0, 1.0});

}  // namespace sightline::fractals
