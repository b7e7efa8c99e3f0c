#pragma once

#include <filesystem>
#include <string_view>

#include <glm/glm.hpp>

#include "meshing/polyhedron.h"
#include "meshing/raster.h"

namespace sightline::meshing {

// Where a heightfield lies in the world: sample (i, j) of a W x H raster is
// the point (x_i, y_j, scale.z * h(i, j)) with x from center.x - scale.x to
// center.x + scale.x left to right and y from center.y + scale.y down to
// center.y - scale.y top row to bottom (the raster seen from above, north up,
// z up). The default is x, y in [-1, 1].
struct HeightfieldMeshOptions {
  glm::dvec2 center{0.0, 0.0};
  glm::dvec3 scale{1.0, 1.0, 1.0};
  bool quads = false;  // one quad per cell instead of two triangles
};

// The terrain mesh of a one-channel raster of heights (at least 2 x 2
// samples): a grid of W x H vertices, each cell two triangles (or a quad),
// counter-clockwise seen from above so that every face normal points up; vertex
// normals from the height gradient (central differences, one-sided at the
// border). The mesh is a manifold disc. Throws core::InputError when the
// raster is smaller than 2 x 2, has more than one channel, holds a height that
// is not finite, or the scale is not finite and positive.
Polyhedron heightfield_mesh(const Raster& heights, const HeightfieldMeshOptions& options = {});

// Writes heights as an image: 16-bit PNG or TIFF with the heights mapped
// linearly from [min, max] onto [0, 65535] and the range recorded in the
// file's description, so that read_heightfield restores them (to within
// (max - min) / 65535); EXR with the heights as float samples, exactly.
// Throws core::InputError as write_raster does, or when a height is not finite.
void write_heightfield(const Raster& heights, const std::filesystem::path& path);

// The heights of an image file: EXR (and float TIFF) samples as they are; 8-
// and 16-bit images as the sample in [0, 1], or mapped back onto the range that
// write_heightfield recorded. A multi-channel image gives the mean of its
// colour channels (alpha ignored). Throws core::InputError naming the file:
// unreadable, smaller than 2 x 2, a height that is not finite.
Raster heightfield_from_raster(const RasterFile& file, std::string_view source);
Raster read_heightfield(const std::filesystem::path& path);

}  // namespace sightline::meshing
