#pragma once

#include <string>

#include "meshing/raster.h"

namespace sightline::meshing {

// A window of a raster: columns [x, x + width), rows [y, y + height).
struct RasterWindow {
  int x = 0, y = 0, width = 0, height = 0;
};

// Empty when the window is non-empty and lies inside a `width` x `height`
// image, else what is wrong ("the window must be ...").
std::string window_problem(const RasterWindow& window, int width, int height);

// The window of `raster`, each of its pixels repeated `zoom` x `zoom` times
// (pixel replication, so that the pixels themselves can be seen: a zoom of
// 1 is the plain crop). Throws core::InputError, naming the window, when the
// window is empty or does not lie inside the raster, or when zoom is outside
// 1..kMaxZoom or the result would pass kMaxRasterPixels.
Raster crop(const Raster& raster, const RasterWindow& window, int zoom = 1);

// The largest zoom of crop().
constexpr int kMaxZoom = 64;

}  // namespace sightline::meshing
